// LmsEmulator: an LMS 200 on a pseudo-terminal, with the wire's timing.
//
// It joins a PtyDevice (hal/serial), an LmsDevice (the command state
// machine) and a ScanSource. Every sensor period (scan_period_s of the
// current variant) it takes a scan from the source; the device's segments
// are put on the wire byte by byte, each written when its last bit would
// have arrived: 10 bits per byte at the device's baud rate, so a 361-value
// telegram (732 bytes) takes 14.6 ms at 500 kbaud. Bytes sent at a rate the
// driver's end is not set to (PtyDevice::slave_baud) arrive as garbage, and
// so do bytes the driver sends at the wrong rate, as on a real line. The
// FaultOptions add bit errors, dropped bytes, stalls, garbage bursts and
// unplugs (the pty is closed and a new one linked at the same path).
//
// Memory: the device's queue and a write buffer (heap; simulator). step() is
// O(bytes due); the program calls run_once() in a loop.
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "hal/serial/pty_device.hpp"
#include "sim/lms_emulator/fault_options.hpp"
#include "sim/lms_emulator/lms_device.hpp"
#include "sim/lms_emulator/scan_source.hpp"

namespace nbvscout::lms_emulator {

class LmsEmulator {
 public:
  LmsEmulator(hal::serial::PtyDevice& pty, LmsDevice& device, ScanSource& source, const FaultOptions& faults);

  // One pass at time now_s (seconds since start): receive, scan, transmit,
  // faults. Returns the time of the next thing to do.
  double step(double now_s);
  // One step, then a wait of at most 10 ms for the driver's bytes or the
  // next thing due (the program checks its signals between two calls).
  void run_once();
  // Closes the pty now and reopens it after replug_after_s.
  void unplug(double now_s);

  [[nodiscard]] const WireCounters& counters() const noexcept { return counters_; }
  // When on, records for every scan telegram put on the wire its number
  // (1, 2, ...) and the CLOCK_MONOTONIC time its last byte was written.
  void record_trace(bool on) { trace_on_ = on; }
  struct TraceEntry {
    std::uint64_t telegram = 0;
    std::int64_t last_byte_ns = 0;
  };
  [[nodiscard]] const std::vector<TraceEntry>& trace() const noexcept { return trace_; }
  [[nodiscard]] double now_s() const noexcept;
  [[nodiscard]] bool plugged() const noexcept { return pty_.is_open(); }
  [[nodiscard]] const std::string& error() const noexcept { return error_; }

 private:
  void receive(double now_s);
  void transmit(double now_s);
  std::uint8_t corrupt(std::uint8_t byte, bool& damaged);

  hal::serial::PtyDevice& pty_;
  LmsDevice& device_;
  ScanSource& source_;
  FaultOptions faults_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  std::int64_t start_ns_ = 0;
  double next_scan_s_ = 0.0;
  double wire_free_s_ = 0.0;      // when the last byte put on the wire completes
  std::size_t segment_offset_ = 0;
  bool segment_started_ = false;
  bool segment_damaged_ = false;
  double last_garbage_check_s_ = 0.0;
  double next_unplug_s_ = -1.0;
  double replug_at_s_ = -1.0;
  std::vector<float> ranges_;
  std::vector<std::uint8_t> out_;
  std::vector<std::uint8_t> in_;
  WireCounters counters_{};
  std::string error_;
  bool trace_on_ = false;
  std::size_t completed_scans_ = 0;  // scan telegrams finished in this transmit()
  std::vector<TraceEntry> trace_;
};

}  // namespace nbvscout::lms_emulator
