// LmsDevice: the command side of an LMS 200 as a pure state machine, for
// the emulator. Host bytes go in (through the same TelegramFramer the driver
// uses); ACK/NAK bytes and reply telegrams come out as wire segments, each
// tagged with the baud rate it is sent at and the earliest time it may go.
//
// It answers with the layouts onboard/sick writes down with their sources
// (lms_commands.hpp, lms_status.hpp, measured_values.hpp): 0x31 the full
// status block, consistent with the current operating mode, variant, units,
// measuring mode, baud rate and address; 0x32 the error list (empty unless
// DeviceOptions::device_error, which also sets the status block's device
// status); 0x3A type; 0x3B variant (and stops streaming when the variant
// changes mid-stream); 0x74/0x77 configuration (0x77 only in installation
// mode, answered after the EEPROM write delay); and the 0x20 modes:
// installation with the "SICK_LMS" password, continuous 0xB0 output, stop,
// mean values (0xB6, the mean of n scans), the subrange 0x27 (0xB7) and the
// mean subrange 0x28 (0xBF), and 9600/38400/500000 baud, which are answered
// at the old rate and take effect for everything after the reply. Every
// reply ends in the status byte a sound LMS 200 sends (0x10, or
// DeviceOptions::status_byte); with real-time indices configured
// (configuration byte 4 bit 1) scan telegrams carry a scan and a telegram
// index before it. A full 0.25 deg scan is sent once per four mirror turns
// (the sensor interlaces four 1 deg scans); its partial scans (mode 0x2A)
// are not emulated. A valid request is preceded by ACK; a request with a bad CRC or an
// unknown command gets NAK. Power-on state: 9600 baud, not streaming,
// 180 deg at 0.5 deg, cm units; DeviceOptions can start it "still switched"
// from an earlier run (another rate, already streaming).
//
// Scans come from the emulator's scan source through on_scan(); while the
// previous telegram is still on the wire the newest scan waits (replacing an
// older waiting one) and goes out as soon as the wire is idle (on_wire_idle),
// as the real sensor sends the newest scan when its interface is free.
//
// Memory: a queue of pending segments (heap; this is a simulator) and one
// configuration block. receive() is O(bytes), on_scan() O(beams).
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <span>
#include <vector>

#include "onboard/sick/lms_configuration.hpp"
#include "onboard/sick/telegram_framer.hpp"

namespace nbvscout::lms_emulator {

struct WireSegment {
  std::vector<std::uint8_t> bytes;
  std::uint32_t baud = 9600;
  double not_before_s = 0.0;
  bool scan = false;  // a measured-values telegram
};

struct DeviceOptions {
  std::uint32_t initial_baud = 9600;
  bool initially_streaming = false;
  std::uint16_t angle_deg = 180;
  std::uint16_t resolution_cdeg = 50;
  double eeprom_write_s = 0.1;
  bool device_error = false;        // a sensor that reports a device error (status block, 0x32 list)
  std::uint8_t status_byte = 0x10;  // the status byte ending every reply (0x10: sound)
  std::uint8_t address = 0;         // the sensor's address (status block byte 119)
};

class LmsDevice {
 public:
  struct Counters {
    std::uint64_t requests = 0;
    std::uint64_t naks = 0;
    std::uint64_t scan_telegrams = 0;
    std::uint64_t scans_not_sent = 0;  // replaced by a newer one while the wire was busy
    std::uint64_t baud_changes = 0;
    std::uint64_t config_writes = 0;
  };

  explicit LmsDevice(const DeviceOptions& options);

  // Bytes from the host (already through the wire model) at time now_s.
  void receive(std::span<const std::uint8_t> bytes, double now_s);
  // One new scan from the source, ranges in metres (NaN = no echo, +inf =
  // no object within range: sent as the sensor's own codes), one
  // value per beam of the current variant (see beams()).
  void on_scan(std::span<const float> ranges_m, double now_s);

  // The wire has sent everything queued: the waiting scan, if any, goes.
  void on_wire_idle(double now_s);
  // The segment queue the wire transmits from, oldest first.
  [[nodiscard]] std::deque<WireSegment>& queue() noexcept { return queue_; }
  // Drops everything not yet sent (cable pulled).
  void drop_queue() noexcept {
    queue_.clear();
    waiting_scan_.bytes.clear();
  }

  [[nodiscard]] std::uint32_t baud() const noexcept { return baud_; }
  [[nodiscard]] bool streaming() const noexcept { return streaming_; }
  [[nodiscard]] std::uint8_t mean_of() const noexcept { return mean_of_; }
  [[nodiscard]] std::uint16_t angle_deg() const noexcept { return angle_deg_; }
  [[nodiscard]] std::uint16_t resolution_cdeg() const noexcept { return resolution_cdeg_; }
  [[nodiscard]] std::size_t beams() const noexcept;
  [[nodiscard]] bool millimetres() const noexcept {
    return config_[sick::kConfigUnitsOffset] == sick::kConfigUnitsMillimetres;
  }
  [[nodiscard]] double scan_period_s() const noexcept;
  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }

 private:
  void handle(const sick::TelegramView& t, double now_s);
  void reply(std::uint8_t command, std::span<const std::uint8_t> data, double not_before_s);
  void ack(double now_s);
  void nak(double now_s);
  void mode_change(std::span<const std::uint8_t> data, double now_s);
  void send_scan(std::span<const float> ranges_m, std::uint8_t averaged, double now_s);
  void status_reply(std::uint8_t r, double now_s);
  [[nodiscard]] bool subrange_ok(std::uint16_t first, std::uint16_t last) const noexcept;

  DeviceOptions options_;
  sick::TelegramFramer framer_;
  std::deque<WireSegment> queue_;
  WireSegment waiting_scan_;  // empty bytes: none
  sick::LmsConfiguration config_{};
  std::uint32_t baud_;
  std::uint16_t angle_deg_;
  std::uint16_t resolution_cdeg_;
  bool streaming_;
  bool installation_ = false;
  std::uint8_t op_mode_ = 0x25;  // the 0x20 mode byte in force
  std::uint8_t mean_of_ = 0;
  std::uint16_t first_beam_ = 0;  // subrange (1-based), 0 = the whole scan
  std::uint16_t last_beam_ = 0;
  std::uint8_t scan_index_ = 0;
  std::uint8_t telegram_index_ = 0;
  std::vector<double> mean_sum_;
  std::vector<std::uint16_t> mean_valid_;
  std::vector<std::uint16_t> mean_beyond_;  // scans of the mean with no object within range
  std::uint8_t mean_count_ = 0;
  Counters counters_{};
};

}  // namespace nbvscout::lms_emulator
