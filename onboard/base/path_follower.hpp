// PathFollower: follows the offboard planner's waypoint paths as straight
// segments joined by rotations in place, and rotates in place by a given
// angle (the 4 x 90 deg turns of a 360 deg view).
//
// Straight segments with rotate-in-place suit the NBV planner: its paths are
// polylines through free space computed for a point robot, and a
// differential drive can follow them exactly only by stopping at each
// vertex. For each waypoint: rotate until the heading error to the segment's
// bearing is below heading_tolerance, then drive along the segment from the
// previous waypoint with
//   v = min(cruise, sqrt(2 * a * d)),   w = k_h * heading_error - k_c * cross_track
// (cruise the waypoint's speed, capped by the configured cruise speed, or
// that speed when the waypoint gives none; d the distance left along the
// segment; a 80 % of the limiter's acceleration, so the stop needs no more
// braking than the limiter allows).
// A heading error above realign_threshold interrupts the segment for a new
// rotation. A rotation commands w = sign(e) * min(rotate_speed,
// sqrt(alpha * |e|)) on the continuous (unwrapped) heading error e, so
// rotations beyond half a turn work. An optional final heading is a last
// rotation. The output goes through VelocityLimiter.
//
// Memory: kMaxWaypoints waypoints inline (~1 KiB). Complexity: O(1) per
// update, O(n) to load a path.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>

#include "core/pose2.hpp"
#include "onboard/base/base_config.hpp"
#include "onboard/base/twist2d.hpp"
#include "onboard/common/static_vector.hpp"

namespace nbvscout::base {

struct Waypoint {
  double x = 0.0;  // m, odometry frame
  double y = 0.0;  // m
  // m/s: the planner's cruise speed on the segment ending here, capped by
  // the follower's cruise_speed_mps; 0 (or not finite): that cap.
  double speed_mps = 0.0;
};

class PathFollower {
 public:
  static constexpr std::size_t kMaxWaypoints = 64;
  enum class Phase : std::uint8_t { kIdle, kRotating, kDriving, kFinalRotation, kDone };
  enum class [[nodiscard]] LoadResult : std::uint8_t { kOk, kEmpty, kTooLong, kNotFinite };

  void configure(const BaseConfig& c) noexcept;

  LoadResult follow(std::span<const Waypoint> path, std::optional<double> final_heading_rad,
                    const core::Pose2& pose) noexcept;
  LoadResult rotate_by(double angle_rad, const core::Pose2& pose) noexcept;
  void cancel() noexcept { phase_ = Phase::kIdle; }

  // The twist toward the goal from `pose`; zero once done.
  [[nodiscard]] Twist2D update(const core::Pose2& pose) noexcept;

  [[nodiscard]] Phase phase() const noexcept { return phase_; }
  [[nodiscard]] bool active() const noexcept {
    return phase_ == Phase::kRotating || phase_ == Phase::kDriving || phase_ == Phase::kFinalRotation;
  }
  [[nodiscard]] std::size_t waypoint_index() const noexcept { return index_; }
  [[nodiscard]] std::size_t waypoint_count() const noexcept { return path_.size(); }

 private:
  [[nodiscard]] double rotation_rate(double error) const noexcept;
  void begin_waypoint(const core::Pose2& pose) noexcept;
  void finish_path(const core::Pose2& pose) noexcept;

  FollowerConfig config_{};
  double profile_accel_ = 0.8;
  double profile_alpha_ = 2.4;
  double max_w_ = 1.5;
  common::StaticVector<Waypoint, kMaxWaypoints> path_;
  std::size_t index_ = 0;
  Waypoint segment_start_{};
  double target_heading_ = 0.0;  // continuous (unwrapped) heading for a rotation
  std::optional<double> final_heading_;
  Phase phase_ = Phase::kIdle;
};

}  // namespace nbvscout::base
