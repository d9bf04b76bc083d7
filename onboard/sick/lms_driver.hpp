// LmsDriver: the thin half of the LMS 2xx driver (PX4 style). It owns the
// serial port (hal::serial::SerialPort, over LibSerial) and the time stamps,
// and binds three pure parts together: the TelegramFramer (bytes ->
// telegrams), the LmsSession (start-up, watchdog, modes) and the 0xB0/0xB6
// decoder. update() is the whole real-time step: carry out the session's
// actions (open, set baud, send), read what the port holds (non-blocking,
// clock sampled before each read), feed the framer, decode each scan
// telegram into one LmsScan and pass it to the sink, abandon a partial frame
// after frame_gap_s of silence, tick the session's timers. While a telegram
// is under way it sets the port's wake threshold (termios VMIN) to the bytes
// the frame still needs (at most 255), so the loop's poll wakes a few times
// per telegram, the last time when its last byte arrives, instead of once
// per chunk the line delivers (unless DriverConfig::wake_threshold is off,
// for a loop that reads the port on a timer).
//
// Memory: one LmsScan, the framer (about 2.5 KiB), the session and a read
// buffer of SerialPort::kReadChunk, all inline. update() is O(bytes read) plus
// O(values) per scan; it never allocates or throws, except that reopening a
// vanished device allocates inside LibSerial (the reconnect path only).
#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "hal/serial/serial_port.hpp"
#include "onboard/sick/lms_scan.hpp"
#include "onboard/sick/scan_sink.hpp"
#include "onboard/sick/lms_session.hpp"
#include "onboard/sick/telegram_framer.hpp"

namespace nbvscout::sick {

struct DriverConfig {
  std::string device;       // path of the serial device (from config/, never built in)
  SessionConfig session;
  double frame_gap_s = 0.02;  // silence that abandons a partial telegram
  int max_reads_per_update = 8;
  // Set the port's wake threshold (VMIN) for a caller that poll()s the port.
  // A caller that reads on a timer instead (nbvscout-onboard) turns it off,
  // so that update() never calls tcsetattr.
  bool wake_threshold = true;
};

class LmsDriver {
 public:
  struct Counters {
    std::uint64_t bytes = 0;
    std::uint64_t reads = 0;
    std::uint64_t decode_errors = 0;  // valid CRC, but not a decodable scan
    std::uint64_t write_errors = 0;
    std::uint64_t port_losses = 0;
    std::uint64_t open_failures = 0;
  };

  // `port` outlives the driver; `config.session` must have passed validate().
  LmsDriver(hal::serial::SerialPort& port, const DriverConfig& config, ScanSink& sink) noexcept;

  void start() noexcept;
  // One step; returns the number of scans handed to the sink.
  int update() noexcept;
  void request_output(OutputMode mode) noexcept { session_.request_output(mode); }

  [[nodiscard]] const LmsSession& session() const noexcept { return session_; }
  [[nodiscard]] const TelegramFramer::Counters& framer_counters() const noexcept { return framer_.counters(); }
  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }

  static double seconds(std::int64_t ns) noexcept { return static_cast<double>(ns) * 1e-9; }

 private:
  void run_actions(double now) noexcept;
  void port_lost(double now) noexcept;
  void handle(TelegramFramer::Event event, const TelegramView& view) noexcept;

  hal::serial::SerialPort& port_;
  DriverConfig config_;
  ScanSink& sink_;
  TelegramFramer framer_;
  LmsSession session_;
  LmsScan scan_{};
  std::array<std::uint8_t, hal::serial::SerialPort::kReadChunk> buffer_{};
  std::int64_t read_stamp_ns_ = 0;
  double last_rx_ = 0.0;
  int scans_this_update_ = 0;
  Counters counters_{};
};

}  // namespace nbvscout::sick
