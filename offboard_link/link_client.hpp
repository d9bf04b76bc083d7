// LinkClient: the robot's end of the radio link, a pure state machine that a
// thin driver (offboard_link/driver/link_client_driver.hpp) feeds with socket events,
// bytes and the time; it owns no file descriptor and never blocks.
//
//   Unconfigured --configure--> Disconnected --connect--> Connecting
//     --TCP up--> Handshaking --base Hello verified--> Connected
//   any failure or timeout --> Reconnecting --backoff--> Connecting
//
// Handshake: Hello frames carry fresh nonces (hello.hpp); every later frame
// is tagged under both (frame_codec.hpp). A received frame is acted on only
// if its tag verifies and its sequence number exceeds the last one accepted
// on this connection; failures are counted and dropped. A header that
// breaks framing, a handshake failure or a timeout drops the connection.
//
// Models: submit_local_model() numbers the model (model_seq, from 1 per
// boot), encodes it and stores it in the resend ring (resend_ring.hpp)
// until the base acks it; after every reconnect the ring is sent again from
// the oldest record, and the base drops what it already has by model_seq.
// A full ring drops the new model and counts it.
//
// Commands: only from authenticated frames; each is clamped to the limits
// (command_clamp.hpp) before it is queued for the robot, acked with the
// outcome, and a valid motion command refreshes last_motion_command(), the
// time the base controller's watchdog uses. Status is sent every
// status_period and acked by the base: the link's heartbeat.
//
// Memory: 38 KiB inline (outbox of 3 frames, parser, payload scratch,
// command queue), plus the caller's ring; no heap. on_bytes is O(bytes +
// frame), tick O(frames queued), the rest O(1).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

#include "offboard_link/ack.hpp"
#include "offboard_link/backoff.hpp"
#include "offboard_link/command.hpp"
#include "offboard_link/command_clamp.hpp"
#include "offboard_link/frame_codec.hpp"
#include "offboard_link/frame_parser.hpp"
#include "offboard_link/link_clock.hpp"
#include "offboard_link/local_model.hpp"
#include "offboard_link/raw_scan.hpp"
#include "offboard_link/resend_ring.hpp"
#include "offboard_link/status.hpp"

namespace nbvscout::link {

struct LinkClientConfig {
  Duration connect_timeout = seconds(2.0);
  Duration handshake_timeout = seconds(2.0);
  Duration rx_timeout = seconds(3.0);  // no authenticated frame for this long: reconnect
  Duration status_period = seconds(0.5);
  Duration backoff_initial = seconds(0.1);
  Duration backoff_max = seconds(2.0);
  Duration motion_timeout = seconds(1.0);
  CommandLimits limits;
};

enum class [[nodiscard]] ClientConfigError : std::uint8_t {
  kOk, kTimeouts, kStatusPeriod, kBackoff, kLimits, kCrypto, kAlreadyConfigured,
};
[[nodiscard]] std::string_view describe(ClientConfigError e) noexcept;

class LinkClient {
 public:
  enum class State : std::uint8_t {
    kUnconfigured, kDisconnected, kConnecting, kHandshaking, kConnected, kReconnecting,
  };
  enum class [[nodiscard]] Submit : std::uint8_t { kQueued, kDroppedRingFull, kRejected };

  struct Counters {
    std::uint64_t models_queued = 0;
    std::uint64_t models_dropped_ring_full = 0;
    std::uint64_t models_rejected = 0;  // could not be encoded
    std::uint64_t models_sent = 0;      // frames, first sends and resends
    std::uint64_t models_resent = 0;
    std::uint64_t models_acked = 0;
    std::uint64_t raw_scans_sent = 0;
    std::uint64_t raw_scans_dropped = 0;  // not connected or outbox full
    std::uint64_t statuses_sent = 0;
    std::uint64_t frames_received = 0;
    std::uint64_t rejected_bad_tag = 0;
    std::uint64_t rejected_old_sequence = 0;
    std::uint64_t rejected_bad_header = 0;   // magic, version, length: connection dropped
    std::uint64_t rejected_unknown_version = 0;
    std::uint64_t rejected_unknown_type = 0;
    std::uint64_t rejected_wrong_direction = 0;
    std::uint64_t rejected_bad_payload = 0;
    std::uint64_t protocol_errors = 0;  // e.g. a data frame before the handshake
    std::uint64_t handshake_failures = 0;
    std::uint64_t commands_accepted = 0;
    std::uint64_t commands_clamped = 0;
    std::uint64_t commands_rejected = 0;
    std::uint64_t commands_dropped_queue_full = 0;
    std::uint64_t acks_dropped = 0;  // outbox and ack queue both full
    std::uint64_t connects = 0;  // sessions established
    std::uint64_t connection_losses = 0;
    std::uint64_t connect_timeouts = 0;
    std::uint64_t rx_timeouts = 0;
  };

  struct ReceivedCommand {
    Command command;     // already clamped
    ClampResult clamp;   // kAccepted or kClamped (rejected ones are not queued)
    TimePoint received;
  };

  static constexpr std::size_t kCommandQueue = 8;
  static constexpr std::size_t kOutboxBytes = 3 * kMaxFrameBytes;

  LinkClient(const LinkKey& key, ResendRing& ring, std::uint64_t boot_id) noexcept;

  // Validates and applies the configuration, once; on success the client
  // is Disconnected and wants to connect.
  ClientConfigError configure(const LinkClientConfig& config) noexcept;

  // --- the onboard program ---
  Submit submit_local_model(LocalModel& model) noexcept;  // sets model.model_seq
  // Sends a raw scan now if connected and there is room; false (counted) otherwise.
  [[nodiscard]] bool submit_raw_scan(const RawScan& scan) noexcept;
  // The latest robot status: sent every status_period, and its pose and
  // speed are the starting state for clamping paths.
  void set_status(const Status& status) noexcept;
  [[nodiscard]] bool pop_command(ReceivedCommand& out) noexcept;
  [[nodiscard]] std::optional<TimePoint> last_motion_command() const noexcept { return last_motion_; }
  // True when no valid motion command arrived within motion_timeout (or ever).
  [[nodiscard]] bool motion_timed_out(TimePoint now) const noexcept;

  [[nodiscard]] State state() const noexcept { return state_; }
  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }
  // Why the most recent frame or command was rejected ("none" before any).
  [[nodiscard]] std::string_view last_rejection() const noexcept { return last_rejection_; }
  [[nodiscard]] const ResendRing& ring() const noexcept { return ring_; }
  [[nodiscard]] std::uint32_t next_model_seq() const noexcept { return next_model_seq_; }

  // --- the driver ---
  [[nodiscard]] bool wants_connect(TimePoint now) const noexcept;
  // The client dropped the connection itself: the driver closes the socket
  // and calls on_closed().
  [[nodiscard]] bool close_pending() const noexcept { return close_pending_; }
  void on_closed() noexcept { close_pending_ = false; }
  void on_connect_started(TimePoint now) noexcept;
  void on_connected(TimePoint now) noexcept;          // TCP established
  void on_connection_lost(TimePoint now) noexcept;    // connect failed, EOF, socket error
  void on_bytes(std::span<const std::uint8_t> bytes, TimePoint now) noexcept;
  void tick(TimePoint now) noexcept;                  // timers, then queues frames
  [[nodiscard]] std::span<const std::uint8_t> pending_tx() const noexcept;
  void consume_tx(std::size_t n) noexcept;

 private:
  void rejected(std::uint64_t& counter, std::string_view why) noexcept;
  void drop(TimePoint now) noexcept;
  void reset_session() noexcept;
  void handle_frame(const FrameHeader& header, std::span<const std::uint8_t> frame, TimePoint now) noexcept;
  void handle_hello(const FrameHeader& header, std::span<const std::uint8_t> frame, TimePoint now) noexcept;
  void handle_command(std::span<const std::uint8_t> payload, TimePoint now) noexcept;
  void handle_ack(std::span<const std::uint8_t> payload) noexcept;
  void pump() noexcept;
  // Room at the outbox's end for a frame of up to max_payload bytes (empty if none).
  [[nodiscard]] std::span<std::uint8_t> frame_slot(std::size_t max_payload = kMaxPayloadBytes) noexcept;
  void send_ack(const Ack& ack) noexcept;
  void commit_frame(MessageType type, std::size_t payload_length) noexcept;
  [[nodiscard]] bool queue_status() noexcept;
  [[nodiscard]] bool queue_model() noexcept;

  FrameCodec codec_;
  ResendRing& ring_;
  std::uint64_t boot_id_;
  LinkClientConfig config_{};
  State state_ = State::kUnconfigured;
  Backoff backoff_{seconds(0.1), seconds(2.0)};
  bool close_pending_ = false;
  TimePoint deadline_{};
  TimePoint retry_at_{};
  TimePoint last_rx_{};
  TimePoint next_status_{};
  bool status_due_ = false;

  SessionContext context_{};
  std::uint32_t tx_seq_ = 0;
  std::uint32_t rx_seq_ = 0;
  FrameParser parser_;
  std::array<std::uint8_t, kOutboxBytes> outbox_{};
  std::size_t out_begin_ = 0;
  std::size_t out_end_ = 0;
  std::array<std::uint8_t, kMaxPayloadBytes> scratch_{};

  std::uint32_t next_model_seq_ = 1;
  bool ring_full_ = false;
  Status status_{};
  std::array<ReceivedCommand, kCommandQueue> commands_{};
  std::size_t command_head_ = 0;
  std::size_t command_count_ = 0;
  std::array<Ack, 4 * kCommandQueue> acks_{};
  std::size_t ack_count_ = 0;
  std::optional<TimePoint> last_motion_;
  Counters counters_{};
  std::string_view last_rejection_ = "none";
};

}  // namespace nbvscout::link
