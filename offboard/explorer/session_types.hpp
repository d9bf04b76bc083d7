// The events ExplorationSession is fed and what each call returns: plain
// values, so the session stays a pure state machine that tests drive with
// hand-made events and the process (offboard/nbv_app) drives from the link.
//
// Memory: O(commands + records) per output. Complexity: plain aggregates.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "core/vec2.hpp"
#include "offboard/explorer/session_record.hpp"
#include "offboard/layout/local_model.hpp"
#include "offboard_link/command.hpp"
#include "offboard_link/status.hpp"

namespace nbvscout::explorer {

enum class Phase : std::uint8_t {
  kWaitingForRobot,
  kSensing,
  kPlanning,
  kDriving,
  kRelocalising,  // a new robot boot: no motion until a 360 deg view is aligned to the layout
  kPaused,
  kComplete,
  kStopped,
};

[[nodiscard]] const char* describe(Phase p) noexcept;

// A LocalModel received from the robot, already turned into the layout's
// local model (LinkModelAdapter).
struct ModelEvent {
  std::uint32_t model_seq = 0;
  std::uint8_t view_stop = 0;  // 1..4: a stop of a 360 deg view; 0: streamed (display only)
  core::Pose2 odometry;      // the robot's pose at the scan, odometry frame
  const layout::LocalModel* local = nullptr;
  std::uint64_t robot_boot_id = 0;  // the robot boot that numbered it (Hello); 0: unknown
};

struct StatusEvent {
  core::Pose2 odometry;  // the robot's pose, odometry frame
  link::RobotState state = link::RobotState::kIdle;
  std::uint32_t faults = 0;
};

enum class RequestKind : std::uint8_t { kPlanNext, kGoTo, kPause, kResume, kContinuous };

struct Request {
  std::uint64_t id = 0;
  RequestKind kind = RequestKind::kPlanNext;
  core::Vec2 goal;  // kGoTo, F's frame
  bool on = false;    // kContinuous
};

struct Answer {
  std::uint64_t id = 0;
  bool accepted = false;
  std::string message;
};

// One finished 360 deg view (for the process's progress line).
struct ViewDone {
  std::uint32_t views = 0;
  core::Vec2 position;  // robot centre, F's frame
  double path_m = 0.0;    // odometry path length so far
  std::size_t free_edges_over = 0;  // free edges longer than the termination threshold
  double longest_free_edge_m = 0.0;
};

struct Output {
  std::vector<link::Command> commands;  // to send now, in order (command_id is set by the LinkServer)
  std::vector<SessionRecord> records;   // to journal (after the model they follow)
  std::vector<Answer> answers;
  std::vector<ViewDone> views_done;

  void clear() {
    commands.clear();
    records.clear();
    answers.clear();
    views_done.clear();
  }
};

}  // namespace nbvscout::explorer
