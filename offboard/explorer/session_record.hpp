// SessionRecord: what ExplorationSession asks to be journaled (as the
// journal's kSession records) so that a restarted process resumes exactly:
//   kModel       a view-stop LocalModel was processed: its model_seq, view
//                stop, the sensor pose estimate it was merged at (the
//                computed transform), whether it was merged, and the pose
//                graph edges its merge added (none in journals from before
//                the graph: they replay without);
//   kGoal        the next sensing position chosen (F's frame) and whether
//                the user chose it;
//   kGoalFailed  that goal was given up (timeout, or the robot stopped);
//   kArrived     the robot reached the goal; a 360 deg view follows;
//   kViewDone    the 360 deg view at `point` is finished (views = count,
//                path_m = the odometry path length so far);
//   kComplete    the exploration ended (`reason`);
//   kRobotBoot   the robot connected with a new boot identity
//                (`robot_boot_id`): its odometry frame starts again at its
//                pose at power-on; `relocalise` says the session must find
//                the robot in the layout again, `pose` the last known robot
//                pose in F's frame;
//   kRelocalised a 360 deg view of the new boot was aligned to the layout
//                (written after that view's kModel records): `count` so
//                far, `point` the robot centre, `quality` the matched
//                fraction;
//   kRelocalisationFailed  such a view did not align well enough (`count`
//                failures so far, `quality`, `reason`);
//   kGraph       the pose graph was optimised (LayoutBuilder::optimise):
//                `poses` of its nodes (the merged views, in merge order),
//                `count` loop-closure edges in it, `shift_m` the farthest a
//                view moved; replay puts the views there and re-merges;
//   kPath        the odometry path length so far (`path_m`), written every
//                ExplorerParams::path_record_m, with the robot's odometry
//                `pose` under `robot_boot_id`, so that a restarted process
//                reports the whole path.
// The payload is a small JSON object (nlohmann::json): the journal is
// append-only and read once at start-up, so a readable, extensible
// encoding costs nothing that matters.
//
// Memory: a plain value (one string). encode/decode are O(payload).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "core/vec2.hpp"
#include "offboard/posegraph/pose_graph.hpp"

namespace nbvscout::explorer {

enum class SessionRecordKind : std::uint8_t {
  kModel,
  kGoal,
  kGoalFailed,
  kArrived,
  kViewDone,
  kComplete,
  kRobotBoot,
  kRelocalised,
  kRelocalisationFailed,
  kPath,
  kGraph,
};

struct SessionRecord {
  SessionRecordKind kind = SessionRecordKind::kModel;
  std::uint32_t model_seq = 0;    // kModel
  std::uint8_t view_stop = 0;     // kModel
  core::Pose2 estimate;         // kModel: sensor pose in F's frame
  bool merged = false;            // kModel
  bool reliable = false;          // kModel: the alignment was reliable
  core::Vec2 point;             // kGoal, kGoalFailed, kArrived, kViewDone, kRelocalised (robot centre, F's frame)
  bool user = false;              // kGoal
  std::uint32_t views = 0;        // kViewDone
  double path_m = 0.0;            // kViewDone, kPath: odometry path length so far
  std::string reason;             // kGoalFailed, kComplete, kRelocalisationFailed
  std::uint64_t robot_boot_id = 0;  // kRobotBoot, kPath
  bool relocalise = false;        // kRobotBoot
  core::Pose2 pose;             // kRobotBoot: last known robot pose (F); kPath: robot pose (odometry frame)
  std::uint32_t count = 0;        // kRelocalised, kRelocalisationFailed, kGraph
  double quality = 0.0;           // kRelocalised, kRelocalisationFailed
  std::vector<posegraph::Edge> edges;  // kModel
  std::vector<core::Pose2> poses;      // kGraph
  double shift_m = 0.0;                // kGraph
};

[[nodiscard]] std::vector<std::uint8_t> encode_session_record(const SessionRecord& r);
// nullopt with `error` when the bytes are not a session record.
[[nodiscard]] std::optional<SessionRecord> decode_session_record(std::span<const std::uint8_t> bytes, std::string& error);

}  // namespace nbvscout::explorer
