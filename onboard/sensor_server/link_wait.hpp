// wait_for_link: how the onboard loop waits for the LMS between two
// LmsDriver::update() calls: poll the port for at most max_wait_ms (the
// driver's wake threshold makes the poll return once the telegram under way
// is complete), or sleep that long while the device is away. It is the
// loop's only wait; the state machines never block. O(1), no memory.
#pragma once

#include <time.h>

#include "hal/serial/serial_port.hpp"

namespace nbvscout::sensor_server {

inline void wait_for_link(hal::serial::SerialPort& port, int max_wait_ms) noexcept {
  if (port.is_open()) {
    (void)port.wait_readable(max_wait_ms);
    return;
  }
  const timespec ts{0, static_cast<long>(max_wait_ms) * 1'000'000L};
  ::nanosleep(&ts, nullptr);
}

}  // namespace nbvscout::sensor_server
