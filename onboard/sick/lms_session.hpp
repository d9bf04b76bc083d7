// LmsSession: the LMS 2xx start-up sequence, streaming watchdog and output
// mode changes as a pure state machine (no descriptor, no clock of its own).
//
// Inputs are the framer's events (telegram / ACK / NAK), the port's fate
// (opened, open failed, lost) and the time, in seconds of a monotonic clock.
// Outputs are actions the thin driver carries out: open the port at baud B,
// set the open port to baud B, send these bytes; and, per telegram, whether
// it is a scan to hand out. The sequence follows the sensor's real start-up:
//
//   probe 0x31 at 9600 (power-on), else 500000, else 38400 (the LMS may
//   still be switched from an earlier run) -> 0x32 errors: the sensor's
//   error list is kept (the start-up log, errors()); a status block whose
//   device status is not 0 is refused (Fault, Refusal::kDeviceError) -> 0x3A
//   type -> 0x20 0x25 stop (the LMS stops streaming if the variant changes
//   mid-stream) -> 0x3B variant -> 0x74 read configuration; if the units
//   are not mm: 0x20 0x00 "SICK_LMS" installation mode, 0x77 the same block
//   with mm -> 0x31 again: device status, scan angle, resolution and units
//   must be what was set (else Fault, Refusal::kStatusMismatch), and the
//   operating mode the one this sequence set (0x25, or 0x00 after a
//   configuration write, which leaves the LMS in installation mode as
//   sicktoolbox assumes; else Refusal::kOperatingModeMismatch); a variant
//   byte other than the standard type 6 is refused at the probe and here
//   (Refusal::kUnsupportedVariant) -> 0x20 0x48
//   (reply 0xA0 0x00 at the old rate), wait baud_settle_s, set the port to
//   500000 -> 0x20 0x24 continuous (or 0x20 0x26 n mean values, 0x20 0x27
//   a subrange, 0x20 0x28 n a mean subrange) -> Streaming.
// The status byte ending every telegram (lms_status.hpp) is the sensor's
// health: health() keeps the last one and counts those that are not
// healthy (warning or worse, implausible values, pollution).
//
// Each request waits for its reply for reply_timeout_s plus twice the wire
// time of request and reply at the current rate; a NAK or time-out resends
// it up to max_retries times, then the sequence restarts (during probing:
// the next rate). In Streaming, no valid scan telegram for nodata_periods
// scan periods enters NoData; a valid one there returns to Streaming, and
// after nodata_restart_s more the sequence restarts at the current rate. A
// lost port enters Reconnecting: reopen every reopen_interval_s, first at
// the last rate that worked. A refusal by the sensor (variant, password,
// configuration) enters Fault, which restarts after fault_retry_s.
//
// Memory: one pending request (kMaxRequestBytes), a queue of kMaxActions
// actions, the last status block and kMaxLoggedErrors errors, inline; about
// 500 bytes. Every call is O(1) (O(data) to copy a
// configuration block); nothing allocates, nothing throws.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "onboard/common/static_vector.hpp"
#include "onboard/sick/lms_commands.hpp"
#include "onboard/sick/lms_configuration.hpp"
#include "onboard/sick/lms_status.hpp"
#include "onboard/sick/telegram.hpp"
#include "onboard/sick/telegram_framer.hpp"

namespace nbvscout::sick {

enum class LinkState : std::uint8_t {
  kClosed,          // start() not called yet
  kReconnecting,    // waiting to (re)open the port
  kProbing,         // 0x31 at one candidate rate after another
  kIdentifying,     // 0x3A
  kStopping,        // 0x20 0x25
  kSettingVariant,  // 0x3B
  kReadingConfig,   // 0x74
  kInstallation,    // 0x20 0x00 SICK_LMS
  kWritingConfig,   // 0x77
  kReadingErrors,   // 0x32 after the probe
  kVerifying,       // 0x31 after the configuration
  kSwitchingBaud,   // 0x20 0x48, waiting for 0xA0
  kBaudSettle,      // waiting for the new rate to take effect
  kStartingStream,  // 0x20 0x24 or 0x20 0x26 n
  kStreaming,
  kNoData,  // streaming, but no valid telegram for nodata_periods scan periods
  kFault,   // the sensor refused the configuration or reported an error
};

// Why the session entered Fault.
enum class Refusal : std::uint8_t {
  kNone,
  kDeviceError,     // the status block's device status is not 0
  kStatusMismatch,  // after configuring, the status block disagrees with what was set
  kBadStatusBlock,  // a 0xB1 reply that is not 152 bytes + status
  kModeRefused,     // a 0x20 mode change was refused
  kVariantRefused,  // 0x3B was refused or echoed another variant
  kConfigRefused,   // 0x77 was refused or did not take the units
  kOperatingModeMismatch,  // after configuring, the status reports a mode this sequence did not set
  kUnsupportedVariant,     // the status block's variant is not the standard LMS 2xx type 6
};
[[nodiscard]] const char* describe(Refusal r) noexcept;

[[nodiscard]] const char* describe(LinkState s) noexcept;

struct SessionConfig {
  std::uint32_t target_baud = 500000;
  std::uint32_t probe_bauds[3] = {9600, 500000, 38400};
  std::uint16_t angle_deg = 180;
  std::uint16_t resolution_cdeg = 50;  // 50 (0.5 deg, 361 values) or 100 (1 deg, 181)
  double reply_timeout_s = 0.15;
  double config_write_timeout_s = 3.0;  // the LMS writes its EEPROM
  std::uint8_t max_retries = 2;
  double baud_settle_s = 0.03;
  double reopen_interval_s = 0.25;
  double nodata_periods = 3.0;
  double nodata_restart_s = 0.5;
  double fault_retry_s = 5.0;
};

enum class [[nodiscard]] SessionConfigError : std::uint8_t { kOk, kBaud, kVariant, kTimes };
[[nodiscard]] SessionConfigError validate(const SessionConfig& c) noexcept;
[[nodiscard]] const char* describe(SessionConfigError e) noexcept;

// What the LMS streams: every scan (0xB0) or the mean of n scans (0xB6),
// of the whole scan or of the beams first_beam..last_beam (1-based; 0xB7,
// or 0xBF for a mean). A subrange outside the variant's beams asks for the
// whole scan.
struct OutputMode {
  std::uint8_t mean_of = 0;  // 0 = continuous, 2..250 = mean values
  std::uint16_t first_beam = 0;  // 0 = the whole scan
  std::uint16_t last_beam = 0;
  [[nodiscard]] bool operator==(const OutputMode&) const = default;
  [[nodiscard]] bool subrange() const noexcept { return first_beam != 0; }
};

// The sensor's health as its telegrams report it.
struct SensorHealth {
  std::uint8_t last_status_byte = kStatusByteOk;  // of the last telegram from the LMS
  std::uint64_t unhealthy_telegrams = 0;          // telegrams whose status byte was not healthy
  [[nodiscard]] bool healthy() const noexcept { return status_byte_healthy(last_status_byte); }
};

struct Action {
  enum class Kind : std::uint8_t { kOpenPort, kSetBaud, kSend };
  Kind kind = Kind::kSend;
  std::uint32_t baud = 0;
  common::StaticVector<std::uint8_t, kMaxRequestBytes> bytes;
};

class LmsSession {
 public:
  static constexpr std::size_t kMaxActions = 4;
  static constexpr std::size_t kMaxLoggedErrors = 8;

  struct Counters {
    std::uint64_t scans = 0;         // scan telegrams handed to the driver
    std::uint64_t naks = 0;          // NAKs to our requests
    std::uint64_t timeouts = 0;      // requests unanswered in time
    std::uint64_t resends = 0;
    std::uint64_t restarts = 0;      // the sequence started again
    std::uint64_t nodata = 0;        // entries into NoData
    std::uint64_t reconnects = 0;    // port reopened after a loss
    std::uint64_t refusals = 0;      // entries into Fault
    std::uint64_t unexpected = 0;    // valid telegrams nobody asked for
    std::uint64_t dropped_actions = 0;
    std::uint64_t error_lists = 0;   // 0xB2 replies read (errors() is the last one)
  };

  // `config` must have passed validate().
  explicit LmsSession(const SessionConfig& config) noexcept;

  // Begins: asks to open the port at the first probe rate.
  void start(double now) noexcept;
  void on_port_opened(double now) noexcept;
  void on_port_open_failed(double now) noexcept;
  void on_port_lost(double now) noexcept;

  // Feeds one framer event. True if the telegram is a scan (0xB0, or 0xB6
  // in mean-values mode) that the driver should decode and hand out.
  [[nodiscard]] bool on_event(TelegramFramer::Event event, const TelegramView& telegram,
                              double now) noexcept;
  // Time-outs, the watchdog, settling and reopen timers.
  void tick(double now) noexcept;

  // Asks for another output mode; applied at once while streaming, else at
  // the end of the start-up sequence.
  void request_output(OutputMode mode) noexcept;

  // Pops the oldest pending action. False when none is pending.
  [[nodiscard]] bool next_action(Action& out) noexcept;

  [[nodiscard]] LinkState state() const noexcept { return state_; }
  // Configured and streaming (possibly in NoData, waiting for telegrams).
  [[nodiscard]] bool streaming() const noexcept {
    return configured_ && (state_ == LinkState::kStreaming || state_ == LinkState::kNoData);
  }
  [[nodiscard]] std::uint32_t baud() const noexcept { return baud_; }
  [[nodiscard]] OutputMode output_mode() const noexcept { return active_mode_; }
  [[nodiscard]] OutputMode requested_mode() const noexcept { return wanted_mode_; }
  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }
  [[nodiscard]] const LmsConfiguration& sensor_configuration() const noexcept { return configuration_; }
  // Seconds between two scan telegrams in the active output mode.
  [[nodiscard]] double scan_period_s() const noexcept;
  // Beams of a full scan of the configured variant.
  [[nodiscard]] std::size_t beams() const noexcept;
  // The last status block read (probe or verification) and whether one was.
  [[nodiscard]] const LmsStatus& sensor_status() const noexcept { return status_; }
  [[nodiscard]] bool have_sensor_status() const noexcept { return have_status_; }
  // The start-up error log: the errors the sensor listed in its last 0xB2
  // reply (error_count() of them; at most kMaxLoggedErrors are kept).
  [[nodiscard]] std::span<const LmsError> errors() const noexcept {
    return std::span<const LmsError>(errors_.data(), error_count_ < kMaxLoggedErrors ? error_count_ : kMaxLoggedErrors);
  }
  [[nodiscard]] std::size_t error_count() const noexcept { return error_count_; }
  // Why the session is (or last was) in Fault.
  [[nodiscard]] Refusal refusal() const noexcept { return refusal_; }
  [[nodiscard]] const SensorHealth& health() const noexcept { return health_; }

 private:
  struct Pending {
    bool active = false;
    std::uint8_t expected_reply = 0;
    double deadline = 0.0;
    double timeout = 0.0;
    std::uint8_t retries_left = 0;
    common::StaticVector<std::uint8_t, kMaxRequestBytes> bytes;
  };

  void push(Action::Kind kind, std::uint32_t baud, const std::uint8_t* bytes, std::size_t n) noexcept;
  void send(LinkState next, std::size_t n, std::uint8_t expected_reply, std::size_t reply_bytes,
            double base_timeout, double now) noexcept;
  void restart_sequence(double now) noexcept;
  void begin_probe(std::size_t index, double now) noexcept;
  void probe_next(double now) noexcept;
  void request_failed(double now) noexcept;
  void on_reply(const TelegramView& telegram, double now) noexcept;
  void after_configuration(double now) noexcept;
  void verify(double now) noexcept;
  void start_stream(double now) noexcept;
  void enter_fault(Refusal why, double now) noexcept;
  [[nodiscard]] OutputMode sanitised(OutputMode mode) const noexcept;
  [[nodiscard]] std::size_t encode_output(OutputMode mode) noexcept;
  void send_mode_change(double now) noexcept;
  void build_probe_order(std::uint32_t first) noexcept;
  [[nodiscard]] bool status_refused(double now) noexcept;

  SessionConfig config_;
  LinkState state_ = LinkState::kClosed;
  std::array<Action, kMaxActions> actions_{};
  std::size_t action_head_ = 0;
  std::size_t action_count_ = 0;
  Pending pending_;
  std::array<std::uint8_t, kMaxRequestBytes> scratch_{};
  LmsConfiguration configuration_{};
  std::uint32_t probe_order_[4] = {};
  std::size_t probe_count_ = 0;
  std::size_t probe_index_ = 0;
  std::uint32_t baud_ = 0;
  std::uint32_t last_good_baud_ = 0;
  OutputMode wanted_mode_{};
  OutputMode active_mode_{};
  OutputMode switching_to_{};
  bool mode_change_pending_ = false;
  bool configured_ = false;  // the sequence reached streaming since the last restart
  bool installation_ = false;  // this sequence put the LMS in installation mode (0x20 0x00)
  double timer_ = 0.0;       // settle / reopen / restart deadline
  double last_scan_ = 0.0;   // time of the last valid scan telegram
  Counters counters_{};
  LmsStatus status_{};
  bool have_status_ = false;
  std::array<LmsError, kMaxLoggedErrors> errors_{};
  std::size_t error_count_ = 0;
  Refusal refusal_ = Refusal::kNone;
  SensorHealth health_{};
};

}  // namespace nbvscout::sick
