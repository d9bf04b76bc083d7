// Wire faults the emulator injects, and what it counts about them. All rates
// are probabilities per bit, per byte or per telegram as named, or events
// per second; times are seconds. A negative unplug time disables it.
// Plain values (no heap); LmsEmulator applies them per byte, O(1) each.
#pragma once

#include <cstddef>
#include <cstdint>

namespace nbvscout::lms_emulator {

struct FaultOptions {
  double bit_error_rate = 0.0;       // per bit, both directions
  double drop_rate = 0.0;            // per byte sent to the host
  double stall_probability = 0.0;    // per scan telegram: the wire pauses first
  double stall_s = 0.05;
  double garbage_per_s = 0.0;        // bursts of random bytes between segments
  std::size_t garbage_bytes = 32;
  double unplug_at_s = -1.0;         // first unplug (close + reopen the pty)
  double unplug_every_s = 0.0;       // then again every this long (0: once)
  double replug_after_s = 0.3;       // the device is away this long
  std::uint64_t seed = 1;
};

struct WireCounters {
  std::uint64_t bytes_sent = 0;
  std::uint64_t scan_telegrams_sent = 0;
  std::uint64_t scan_telegrams_damaged = 0;  // any bit flipped, byte dropped or garbled
  std::uint64_t bit_errors = 0;
  std::uint64_t dropped_bytes = 0;
  std::uint64_t garbled_bytes = 0;  // sent or received at a baud rate the other end did not use
  std::uint64_t garbage_bursts = 0;
  std::uint64_t stalls = 0;
  std::uint64_t unplugs = 0;
  std::uint64_t bytes_received = 0;
  std::uint64_t lost_bytes = 0;  // nobody was reading: the pty was full
};

}  // namespace nbvscout::lms_emulator
