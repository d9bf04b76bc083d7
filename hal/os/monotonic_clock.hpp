// The loop's one clock: CLOCK_MONOTONIC in nanoseconds, the clock the serial
// read stamps, SO_TIMESTAMP of the CAN sockets (converted by hal/can), the
// timerfd and std::chrono::steady_clock (libstdc++ on Linux) all use, so
// times from every device compare directly.
//
// Memory: none. now_ns() is one clock_gettime (vDSO, no system call).
#pragma once

#include <time.h>

#include <cstdint>

namespace nbvscout::hal::os {

[[nodiscard]] inline std::int64_t now_ns() noexcept {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace nbvscout::hal::os
