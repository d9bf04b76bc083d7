// wait_for_link: how the onboard loop waits for the LMS between two
// LmsDriver::update() calls. While a telegram is under way it sleeps until
// its last byte is due (frame_wait_ns, less a margin), so a 732-byte
// telegram costs a few wake-ups instead of one per chunk the line delivers;
// otherwise it waits for input (poll) at most max_wait_ms. This is the
// loop's only wait; the state machines never block. O(1), no memory.
#pragma once

#include <time.h>
#include <unistd.h>

#include <cstdint>

#include "hal/serial/serial_port.hpp"
#include "onboard/sick/lms_driver.hpp"

namespace nbvscout::sensor_server {

inline void wait_for_link(hal::serial::SerialPort& port, const sick::LmsDriver& driver, int max_wait_ms) noexcept {
  constexpr std::int64_t kMarginNs = 150'000;
  if (!port.is_open()) {
    const timespec ts{0, static_cast<long>(max_wait_ms) * 1'000'000L};
    ::nanosleep(&ts, nullptr);
    return;
  }
  const std::int64_t wait = driver.frame_wait_ns() - kMarginNs;
  if (wait > 0) {
    const std::int64_t capped = wait < max_wait_ms * 1'000'000LL ? wait : max_wait_ms * 1'000'000LL;
    const timespec ts{static_cast<time_t>(capped / 1'000'000'000), static_cast<long>(capped % 1'000'000'000)};
    ::nanosleep(&ts, nullptr);
  }
  (void)port.wait_readable(max_wait_ms);
}

}  // namespace nbvscout::sensor_server
