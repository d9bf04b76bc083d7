// Odometry: dead reckoning from the two wheel encoders of a differential
// drive.
//
// Each update takes both drives' absolute position counts sampled at the same
// SYNC; the deltas since the last sample are taken modulo 2^32, so the 32-bit
// position counters may wrap. The wheel travels dl, dr give ds = (dl + dr)/2
// and dtheta = (dr - dl)/track, integrated at the midpoint heading
// (second-order Runge-Kutta; exact for straight lines and in-place turns).
// The first sample only sets the reference.
//
// Memory: 72 bytes. Complexity: O(1) per update.
#pragma once

#include <cmath>
#include <cstdint>

#include "core/pose2.hpp"
#include "onboard/base/diff_drive_kinematics.hpp"

namespace nbvscout::base {

class Odometry {
 public:
  void configure(const DiffDriveKinematics& k, bool left_inverted, bool right_inverted) noexcept {
    kinematics_ = k;
    left_inverted_ = left_inverted;
    right_inverted_ = right_inverted;
    have_reference_ = false;
  }
  void reset(core::Pose2 pose) noexcept {
    pose_ = pose;
    have_reference_ = false;
    distance_m_ = 0.0;
  }

  void update(std::int32_t left_counts, std::int32_t right_counts) noexcept {
    if (!have_reference_) {
      last_left_ = left_counts;
      last_right_ = right_counts;
      have_reference_ = true;
      return;
    }
    const auto dl_counts = static_cast<std::int32_t>(static_cast<std::uint32_t>(left_counts) -
                                                     static_cast<std::uint32_t>(last_left_));
    const auto dr_counts = static_cast<std::int32_t>(static_cast<std::uint32_t>(right_counts) -
                                                     static_cast<std::uint32_t>(last_right_));
    last_left_ = left_counts;
    last_right_ = right_counts;
    const double dl = kinematics_.to_wheel(dl_counts, left_inverted_);
    const double dr = kinematics_.to_wheel(dr_counts, right_inverted_);
    const double ds = (dl + dr) / 2.0;
    const double dtheta = (dr - dl) / kinematics_.track();
    const double mid = pose_.theta + dtheta / 2.0;
    pose_.x += ds * std::cos(mid);
    pose_.y += ds * std::sin(mid);
    pose_.theta += dtheta;
    distance_m_ += std::fabs(ds);
  }

  // Keeps the pose but takes the next sample as a new reference (a drive that
  // rebooted restarts its position counter).
  void rebase() noexcept { have_reference_ = false; }

  [[nodiscard]] const core::Pose2& pose() const noexcept { return pose_; }
  [[nodiscard]] bool has_reference() const noexcept { return have_reference_; }
  [[nodiscard]] double distance_m() const noexcept { return distance_m_; }

 private:
  DiffDriveKinematics kinematics_{};
  core::Pose2 pose_{};
  double distance_m_ = 0.0;
  std::int32_t last_left_ = 0;
  std::int32_t last_right_ = 0;
  bool left_inverted_ = false;
  bool right_inverted_ = false;
  bool have_reference_ = false;
};

}  // namespace nbvscout::base
