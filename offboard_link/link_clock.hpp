// Time in the link's state machines: they never read a clock themselves;
// the driver passes the monotonic time of each event (PX4 style), so tests
// can run a 10 s link drop in milliseconds of wall time.
#pragma once

#include <chrono>

namespace nbvscout::link {

using LinkClock = std::chrono::steady_clock;
using TimePoint = LinkClock::time_point;
using Duration = LinkClock::duration;

[[nodiscard]] constexpr Duration seconds(double s) noexcept {
  return std::chrono::duration_cast<Duration>(std::chrono::duration<double>(s));
}

[[nodiscard]] constexpr double to_seconds(Duration d) noexcept {
  return std::chrono::duration<double>(d).count();
}

}  // namespace nbvscout::link
