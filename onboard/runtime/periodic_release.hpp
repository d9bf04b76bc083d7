// PeriodicRelease: the release grid of one timer-released task, start +
// k * period (CLOCK_MONOTONIC ns). due(now) says whether a release has come;
// take(now) returns it and moves to the next one. If the loop was so late
// that later releases have passed as well, they are skipped (a control cycle
// is never run twice in a row to catch up) and counted.
//
// Memory: three integers. O(1) per call.
#pragma once

#include <cstdint>

namespace nbvscout::runtime {

class PeriodicRelease {
 public:
  void configure(std::int64_t first_ns, std::int64_t period_ns) noexcept {
    next_ns_ = first_ns;
    period_ns_ = period_ns;
  }
  [[nodiscard]] bool due(std::int64_t now_ns) const noexcept { return period_ns_ > 0 && now_ns >= next_ns_; }
  [[nodiscard]] std::int64_t next_ns() const noexcept { return next_ns_; }

  // The release being served; `skipped` gets the releases passed over.
  [[nodiscard]] std::int64_t take(std::int64_t now_ns, std::uint64_t& skipped) noexcept {
    const std::int64_t release = next_ns_;
    next_ns_ += period_ns_;
    skipped = 0;
    if (next_ns_ <= now_ns) {
      const std::int64_t behind = (now_ns - next_ns_) / period_ns_ + 1;
      skipped = static_cast<std::uint64_t>(behind);
      next_ns_ += behind * period_ns_;
    }
    return release;
  }

 private:
  std::int64_t next_ns_ = 0;
  std::int64_t period_ns_ = 0;
};

}  // namespace nbvscout::runtime
