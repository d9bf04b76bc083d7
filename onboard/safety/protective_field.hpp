// ProtectiveField: the onboard protective stop's geometry, as a SICK LMS's
// own protective fields do it, but swept along the base's commanded motion.
//
// The field is the set of points that the robot's disc (radius r) covers
// when its centre moves from where it is along the commanded arc for
//   L = v^2 / (2 a_stop) + v * latency + margin       (v >= 0, metres)
// where v is the larger of the current and the commanded speed (the base
// may still be accelerating toward the command), a_stop the controlled-stop
// deceleration (the velocity limiter's ramp), latency the time from a beam's
// measurement to the control cycle that starts the stop (one scan period,
// the telegram's wire time, one intake tick and one control cycle: the
// caller sums them) and margin the clearance kept at rest. The arc has the
// commanded curvature kappa = w / v (straight when |kappa| * L is tiny);
// reverse motion is the same sweep in the mirrored frame (x -> -x, for
// which the curvature is again w / v). With no translation (v = 0: rotation
// in place or standing still) the field is the disc alone: a rotation sweeps
// nothing beyond it. A return is inside the field when its distance to the
// centre's path (a segment, or an arc of radius 1/|kappa| about the turning
// centre, up to a whole circle) is below r. A return already inside the
// disc (nearer the centre than r: range noise beside a wall the robot was
// stopped at, or something that came up against it) is inside the field
// only if the motion brings the centre nearer it: its distance to the path
// is below its distance now. So a robot wedged by such a return may still
// turn in place and drive away from it, which is the only way out, and may
// not drive into it; without this a return inside the disc held the stop
// against every command, and the robot stood there until the run gave up.
// The nearest offending return (smallest distance to the robot's centre) is
// reported.
//
// Beam points come in the robot frame (REP-103: x forward, y left);
// to_robot_frame() turns a core::Scan taken at the sensor mount into them.
// Pure: no state besides the parameters, no allocation, no exceptions.
// Memory: 40 bytes. Complexity: O(n) per check (one atan2 per beam on an
// arc), O(1) memory beyond the caller's span.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "core/pose2.hpp"
#include "core/scan.hpp"
#include "core/vec2.hpp"
#include "onboard/base/path_follower.hpp"
#include "onboard/base/twist2d.hpp"

namespace nbvscout::safety {

struct ProtectiveFieldParams {
  double robot_radius_m = 0.25;   // the disc that collides (config/robot_geometry.yaml radius_m)
  double stop_decel_mps2 = 1.0;   // controlled-stop deceleration, > 0 (base.yaml max_linear_accel_mps2)
  double margin_m = 0.05;         // clearance kept at rest, >= 0 (config/protective_stop.yaml)
};

struct FieldCheck {
  bool blocked = false;
  std::size_t offending = 0;        // returns inside the field
  core::Vec2 nearest{};             // robot frame, m: the offending return nearest the centre
  double nearest_range_m = 0.0;     // its distance from the robot's centre
  double length_m = 0.0;            // L, the centre's sweep (0: the disc alone)
};

class ProtectiveField {
 public:
  enum class [[nodiscard]] ConfigResult : std::uint8_t { kOk, kBadRadius, kBadDeceleration, kBadMargin };

  ConfigResult configure(const ProtectiveFieldParams& p) noexcept;
  [[nodiscard]] const ProtectiveFieldParams& params() const noexcept { return params_; }

  // L for speed `speed_mps` (its magnitude) and `latency_s`; 0 at rest.
  [[nodiscard]] double sweep_length(double speed_mps, double latency_s) const noexcept;

  // The field for the commanded twist `commanded` (direction and curvature)
  // at the measured twist `measured` (speed; also the direction while the
  // command is zero and the base still rolls).
  [[nodiscard]] FieldCheck check(std::span<const core::Vec2> points, base::Twist2D commanded,
                                 base::Twist2D measured, double latency_s) const noexcept;

  // The field of a straight drive of length `length_m` (>= 0) along the
  // robot's heading rotated by `bearing_rad`: a command's first segment.
  [[nodiscard]] FieldCheck check_straight(std::span<const core::Vec2> points, double bearing_rad,
                                          double length_m) const noexcept;

  // The release test of a new motion command while the stop holds: for a
  // path (odometry frame, the robot at `pose`), the straight drive to the
  // first waypoint farther than `tolerance_m` (the follower skips nearer
  // ones), of length min(L at `cruise_speed_mps`, that distance + margin);
  // for a rotation in place or a path with no such waypoint, the disc.
  [[nodiscard]] FieldCheck check_release(std::span<const core::Vec2> points, std::span<const base::Waypoint> path,
                                         const core::Pose2& pose, double tolerance_m, double cruise_speed_mps,
                                         double latency_s) const noexcept;

 private:
  [[nodiscard]] FieldCheck sweep(std::span<const core::Vec2> points, double direction, double kappa,
                                 double length_m, double bearing_rad) const noexcept;

  ProtectiveFieldParams params_{};
};

// The valid beams of `scan` (sensor frame) as points in the robot frame,
// the sensor at `mount`; at most out.size() (core::kMaxBeams suffices).
// Returns how many were written.
[[nodiscard]] std::size_t to_robot_frame(const core::Scan& scan, const core::Pose2& mount,
                                         std::span<core::Vec2> out) noexcept;

}  // namespace nbvscout::safety
