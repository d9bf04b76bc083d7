// LinkServer: the base's end of the radio link, for the offboard NBV
// process (not real-time: it may allocate). A pure state machine like the
// client: offboard_link/driver/link_server_driver.hpp owns the sockets and feeds it.
//
// Each accepted TCP connection is a session: it must open with a robot Hello
// whose tag verifies, is answered with the base Hello (fresh nonce), and
// becomes the active session with its first authenticated data frame; the
// previous active session is then closed (after a radio drop the robot
// reconnects while the old TCP connection may still look alive here).
// Frames with a bad tag or an old sequence number are counted and dropped.
// How each connection's handshake ended (authenticated, or refused and why)
// is queued for the process to log (take_session_events).
//
// Duplicates: the robot resends every unacknowledged model after a
// reconnect, so the base may see a model twice. Models are delivered in
// model_seq order; one whose model_seq is not above the last delivered for
// this robot boot (Hello boot_id) is a duplicate: counted, dropped and acked
// again. Every batch of received models is acked cumulatively; every Status
// is acked (the heartbeat).
//
// Durable acks (defer_model_acks): an ack tells the robot it may forget a
// model, so a base that journals models must not ack one before it is on
// disk. With defer_model_acks a model is not acked on receipt; the base
// journals what pop_model returned and calls commit_models(seq), and the
// server then acks cumulatively up to seq on the active session. A resent
// model at or below the committed seq is a duplicate and acked again; one
// above it that was already delivered is dropped and waits for the commit.
// After a base restart, restore() seeds the duplicate detection with the
// journal's last model, so the robot's resends of journaled models whose
// ack was lost are dropped and acked, not delivered twice.
//
// Memory: per session a frame parser (6.2 KiB) and an outbox vector;
// received messages queue in deques until popped. O(bytes) per call.
#pragma once

#include <cstddef>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "offboard_link/ack.hpp"
#include "offboard_link/command.hpp"
#include "offboard_link/frame_codec.hpp"
#include "offboard_link/frame_parser.hpp"
#include "offboard_link/link_clock.hpp"
#include "offboard_link/local_model.hpp"
#include "offboard_link/raw_scan.hpp"
#include "offboard_link/status.hpp"

namespace nbvscout::link {

struct LinkServerConfig {
  Duration handshake_timeout = seconds(2.0);
  Duration rx_timeout = seconds(3.0);
  bool defer_model_acks = false;  // true: models are acked only up to commit_models()
};

class LinkServer {
 public:
  using ConnectionId = std::uint64_t;

  struct Counters {
    std::uint64_t sessions_accepted = 0;
    std::uint64_t sessions_activated = 0;
    std::uint64_t handshake_failures = 0;
    std::uint64_t frames_received = 0;
    std::uint64_t rejected_bad_tag = 0;
    std::uint64_t rejected_old_sequence = 0;
    std::uint64_t rejected_bad_header = 0;
    std::uint64_t rejected_unknown_version = 0;
    std::uint64_t rejected_unknown_type = 0;
    std::uint64_t rejected_wrong_direction = 0;
    std::uint64_t rejected_bad_payload = 0;
    std::uint64_t protocol_errors = 0;
    std::uint64_t models_delivered = 0;
    std::uint64_t models_duplicate = 0;
    std::uint64_t model_gaps = 0;  // model_seq jumped: the robot dropped models (ring full) or the base restarted
    std::uint64_t statuses = 0;
    std::uint64_t raw_scans = 0;
    std::uint64_t command_acks = 0;
    std::uint64_t commands_sent = 0;
    std::uint64_t timeouts = 0;
  };

  LinkServer(const LinkKey& key, const LinkServerConfig& config, std::uint64_t boot_id);

  // --- the driver ---
  void on_accepted(ConnectionId id, TimePoint now);
  void on_bytes(ConnectionId id, std::span<const std::uint8_t> bytes, TimePoint now);
  void on_closed(ConnectionId id);  // the socket is gone (either side closed it)
  void tick(TimePoint now);
  // Connections the server wants closed; the driver closes them and calls on_closed().
  [[nodiscard]] std::vector<ConnectionId> take_closes();
  [[nodiscard]] std::span<const std::uint8_t> pending_tx(ConnectionId id) const;
  void consume_tx(ConnectionId id, std::size_t n);

  // --- the planner ---
  // Queues a command on the active session, giving it the next command_id.
  // False if no robot is connected (commands are never stored for later:
  // a stale motion command must not run after a reconnect).
  [[nodiscard]] bool send_command(Command& command);
  [[nodiscard]] std::optional<LocalModel> pop_model();
  // With defer_model_acks: every model pop_model returned up to model_seq is
  // durable; acks them cumulatively now on the active session (if any).
  // Seqs beyond the last delivered are clamped to it; a commit for a robot
  // boot that is no longer the current one is ignored (that robot process
  // is gone, and its numbering with it). O(1).
  void commit_models(std::uint32_t model_seq);
  // After a base restart, before any connection: the robot boot and the last
  // model_seq the journal holds, delivered and committed. O(1).
  void restore(std::uint64_t robot_boot_id, std::uint32_t last_model_seq);
  // The boot id of the robot whose models pop_model returns (of the model it
  // returned last, or the restored one); 0 before any.
  [[nodiscard]] std::uint64_t robot_boot_id() const noexcept { return popped_boot_id_; }
  // The boot id (Hello) of the robot on the active session; 0 when none is active.
  [[nodiscard]] std::uint64_t active_robot_boot_id() const noexcept {
    return active_ ? robot_boot_id_.value_or(0) : 0;
  }
  [[nodiscard]] std::uint32_t committed_model_seq() const noexcept { return committed_model_seq_; }
  [[nodiscard]] std::optional<Status> pop_status();
  [[nodiscard]] std::optional<RawScan> pop_raw_scan();
  [[nodiscard]] std::optional<Ack> pop_command_ack();
  [[nodiscard]] bool robot_connected() const noexcept { return active_.has_value(); }
  [[nodiscard]] std::uint32_t last_model_seq() const noexcept { return last_model_seq_; }
  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }
  // Why the most recent frame was rejected ("none" before any).
  [[nodiscard]] std::string_view last_rejection() const noexcept { return last_rejection_; }

  // How each connection's handshake ended, in order, each once: for the
  // NBV process to log (a refusal otherwise shows only in the counters).
  struct SessionEvent {
    ConnectionId id = 0;
    bool authenticated = false;
    std::string reason;              // why it was refused
    std::uint64_t robot_boot_id = 0; // the robot's boot, when authenticated
  };
  [[nodiscard]] std::vector<SessionEvent> take_session_events();
  [[nodiscard]] bool crypto_ready() const noexcept { return crypto_ready_; }

 private:
  struct Session {
    enum class Phase : std::uint8_t { kAwaitHello, kEstablished, kActive };
    Phase phase = Phase::kAwaitHello;
    SessionContext context{};
    std::uint64_t robot_boot_id = 0;
    std::uint32_t tx_seq = 1;
    std::uint32_t rx_seq = 0;
    TimePoint deadline{};  // handshake deadline, then rx deadline
    std::unique_ptr<FrameParser> parser = std::make_unique<FrameParser>();
    std::vector<std::uint8_t> outbox;
    std::size_t out_begin = 0;
    bool ack_models = false;
    bool closing = false;
  };

  void rejected(std::uint64_t& counter, std::string_view why);
  void handle_frame(ConnectionId id, Session& s, const FrameHeader& h, std::span<const std::uint8_t> frame,
                    TimePoint now);
  [[nodiscard]] bool handle_hello(Session& s, const FrameHeader& h, std::span<const std::uint8_t> frame);
  void activate(ConnectionId id, Session& s);
  void handle_model(Session& s, std::span<const std::uint8_t> payload);
  void send(Session& s, MessageType type, std::span<const std::uint8_t> payload);
  void send_ack(Session& s, const Ack& ack);
  [[nodiscard]] std::uint32_t model_ack_seq() const noexcept;
  void close(ConnectionId id, Session& s);

  FrameCodec codec_;
  LinkServerConfig config_;
  std::uint64_t boot_id_;
  bool crypto_ready_;  // sodium_init succeeded; otherwise every connection is refused
  std::map<ConnectionId, Session> sessions_;
  std::optional<ConnectionId> active_;
  std::vector<ConnectionId> closes_;
  std::optional<std::uint64_t> robot_boot_id_;
  std::uint32_t last_model_seq_ = 0;
  std::uint32_t committed_model_seq_ = 0;  // with defer_model_acks: acked up to here
  std::uint64_t popped_boot_id_ = 0;
  std::uint32_t next_command_id_ = 1;
  struct Delivered {
    std::uint64_t robot_boot_id;
    LocalModel model;
  };
  std::deque<Delivered> models_;
  std::deque<Status> statuses_;
  std::deque<RawScan> raw_scans_;
  std::deque<Ack> command_acks_;
  std::vector<std::uint8_t> scratch_;
  Counters counters_{};
  std::string_view last_rejection_ = "none";
  std::vector<SessionEvent> session_events_;
};

}  // namespace nbvscout::link
