// Backoff: the reconnect delay, doubling from `initial` up to `max` after
// each failed attempt and back to `initial` once a session is up. There is
// one robot per base, so no jitter is needed to spread reconnect storms.
//
// Memory: three durations. O(1) per call.
#pragma once

#include "offboard_link/link_clock.hpp"

namespace nbvscout::link {

class Backoff {
 public:
  constexpr Backoff(Duration initial, Duration max) noexcept : initial_(initial), max_(max), next_(initial) {}

  // The delay before the next attempt; the one after is twice as long.
  [[nodiscard]] constexpr Duration next() noexcept {
    const Duration d = next_;
    next_ = next_ * 2 < max_ ? next_ * 2 : max_;
    return d;
  }
  constexpr void reset() noexcept { next_ = initial_; }

 private:
  Duration initial_;
  Duration max_;
  Duration next_;
};

}  // namespace nbvscout::link
