// PoseHistory: the last kCapacity odometry poses with their times, so that a
// scan can be given the robot's pose at the moment it was taken rather than
// when the loop gets to it (a scan waits up to one control period, and the
// robot turns at up to 1.5 rad/s: 30 mrad, 15 cm at 5 m).
//
// at(t) interpolates linearly between the two poses around t (theta is
// continuous, as odometry keeps it), holds the newest pose for a later t and
// the oldest for an earlier one. Times are CLOCK_MONOTONIC ns, increasing.
//
// Memory: kCapacity poses and times inline (1 KiB). add() O(1), at() O(kCapacity).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "core/pose2.hpp"

namespace nbvscout::runtime {

class PoseHistory {
 public:
  static constexpr std::size_t kCapacity = 32;  // 640 ms at 50 Hz

  void add(std::int64_t t_ns, const core::Pose2& pose) noexcept {
    if (size_ > 0 && t_ns <= entries_[newest()].t_ns) return;
    entries_[(head_ + size_) % kCapacity] = Entry{t_ns, pose};
    if (size_ < kCapacity) {
      ++size_;
    } else {
      head_ = (head_ + 1) % kCapacity;
    }
  }

  [[nodiscard]] core::Pose2 at(std::int64_t t_ns) const noexcept {
    if (size_ == 0) return {};
    if (t_ns >= entries_[newest()].t_ns) return entries_[newest()].pose;
    if (t_ns <= entries_[head_].t_ns) return entries_[head_].pose;
    for (std::size_t i = size_ - 1; i > 0; --i) {
      const Entry& a = entries_[(head_ + i - 1) % kCapacity];
      const Entry& b = entries_[(head_ + i) % kCapacity];
      if (t_ns >= a.t_ns) {
        const double f = static_cast<double>(t_ns - a.t_ns) / static_cast<double>(b.t_ns - a.t_ns);
        return {a.pose.x + f * (b.pose.x - a.pose.x), a.pose.y + f * (b.pose.y - a.pose.y),
                a.pose.theta + f * (b.pose.theta - a.pose.theta)};
      }
    }
    return entries_[head_].pose;
  }

  [[nodiscard]] std::size_t size() const noexcept { return size_; }

 private:
  struct Entry {
    std::int64_t t_ns = 0;
    core::Pose2 pose;
  };
  [[nodiscard]] std::size_t newest() const noexcept { return (head_ + size_ - 1) % kCapacity; }

  std::array<Entry, kCapacity> entries_{};
  std::size_t head_ = 0;
  std::size_t size_ = 0;
};

}  // namespace nbvscout::runtime
