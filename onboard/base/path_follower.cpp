#include "onboard/base/path_follower.hpp"

#include <algorithm>
#include <cmath>

namespace nbvscout::base {

void PathFollower::configure(const BaseConfig& c) noexcept {
  config_ = c.follower;
  profile_accel_ = 0.8 * c.max_linear_accel_mps2;
  profile_alpha_ = 0.8 * c.max_angular_accel_radps2;
  max_w_ = c.max_angular_speed_radps;
  phase_ = Phase::kIdle;
}

PathFollower::LoadResult PathFollower::follow(std::span<const Waypoint> path, std::optional<double> final_heading_rad,
                                              const core::Pose2& pose) noexcept {
  if (path.empty()) return LoadResult::kEmpty;
  if (path.size() > kMaxWaypoints) return LoadResult::kTooLong;
  for (const Waypoint& w : path) {
    if (!std::isfinite(w.x) || !std::isfinite(w.y)) return LoadResult::kNotFinite;
  }
  if (final_heading_rad && !std::isfinite(*final_heading_rad)) return LoadResult::kNotFinite;
  path_.clear();
  for (const Waypoint& w : path) (void)path_.push_back(w);
  final_heading_ = final_heading_rad;
  index_ = 0;
  segment_start_ = {pose.x, pose.y};
  begin_waypoint(pose);
  return LoadResult::kOk;
}

PathFollower::LoadResult PathFollower::rotate_by(double angle_rad, const core::Pose2& pose) noexcept {
  if (!std::isfinite(angle_rad)) return LoadResult::kNotFinite;
  path_.clear();
  index_ = 0;
  final_heading_.reset();
  target_heading_ = pose.theta + angle_rad;
  phase_ = Phase::kFinalRotation;
  return LoadResult::kOk;
}

double PathFollower::rotation_rate(double error) const noexcept {
  const double rate = std::min({config_.rotate_speed_radps, max_w_, std::sqrt(profile_alpha_ * std::fabs(error))});
  return std::copysign(rate, error);
}

void PathFollower::begin_waypoint(const core::Pose2& pose) noexcept {
  const Waypoint& goal = path_[index_];
  const double dx = goal.x - pose.x;
  const double dy = goal.y - pose.y;
  if (std::hypot(dx, dy) < config_.position_tolerance_m) {
    // Already there: this waypoint needs no motion.
    segment_start_ = goal;
    if (++index_ >= path_.size()) {
      finish_path(pose);
      return;
    }
    begin_waypoint(pose);
    return;
  }
  target_heading_ = pose.theta + core::wrap_angle(std::atan2(dy, dx) - pose.theta);
  phase_ = Phase::kRotating;
}

void PathFollower::finish_path(const core::Pose2& pose) noexcept {
  if (final_heading_) {
    target_heading_ = pose.theta + core::wrap_angle(*final_heading_ - pose.theta);
    final_heading_.reset();
    phase_ = Phase::kFinalRotation;
  } else {
    phase_ = Phase::kDone;
  }
}

Twist2D PathFollower::update(const core::Pose2& pose) noexcept {
  switch (phase_) {
    case Phase::kIdle:
    case Phase::kDone:
      return {};
    case Phase::kRotating:
    case Phase::kFinalRotation: {
      const double error = target_heading_ - pose.theta;
      if (std::fabs(error) < config_.heading_tolerance_rad) {
        if (phase_ == Phase::kFinalRotation) {
          phase_ = Phase::kDone;
        } else {
          phase_ = Phase::kDriving;
        }
        return {};
      }
      return {0.0, rotation_rate(error)};
    }
    case Phase::kDriving: {
      const Waypoint& goal = path_[index_];
      double ux = goal.x - segment_start_.x;
      double uy = goal.y - segment_start_.y;
      const double length = std::hypot(ux, uy);
      if (length < 1e-9) {
        ux = std::cos(pose.theta);
        uy = std::sin(pose.theta);
      } else {
        ux /= length;
        uy /= length;
      }
      const double along_left = (goal.x - pose.x) * ux + (goal.y - pose.y) * uy;
      if (along_left < config_.position_tolerance_m) {
        segment_start_ = goal;
        if (++index_ >= path_.size()) {
          finish_path(pose);
        } else {
          begin_waypoint(pose);
        }
        return {};
      }
      const double cross = (pose.x - segment_start_.x) * -uy + (pose.y - segment_start_.y) * ux;  // left of the line > 0
      const double heading_error = core::wrap_angle(std::atan2(uy, ux) - pose.theta);
      if (std::fabs(heading_error) > config_.realign_threshold_rad) {
        target_heading_ = pose.theta + heading_error;
        phase_ = Phase::kRotating;
        return {};
      }
      const double cruise = goal.speed_mps > 0.0 && std::isfinite(goal.speed_mps)
                                ? std::min(goal.speed_mps, config_.cruise_speed_mps)
                                : config_.cruise_speed_mps;
      const double v = std::min(cruise, std::sqrt(2.0 * profile_accel_ * along_left));
      const double w = config_.heading_gain_per_s * heading_error - config_.cross_track_gain_per_m2 * cross * v;
      return {v, w};
    }
  }
  return {};
}

}  // namespace nbvscout::base
