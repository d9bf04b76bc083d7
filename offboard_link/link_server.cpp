#include "offboard_link/link_server.hpp"

#include <sodium.h>

#include <algorithm>

namespace nbvscout::link {

namespace {
std::span<const std::uint8_t> payload_of(std::span<const std::uint8_t> frame, const FrameHeader& h) {
  return frame.subspan(kHeaderBytes, h.payload_length);
}

template <typename T>
std::optional<T> pop_front(std::deque<T>& q) {
  if (q.empty()) return std::nullopt;
  T v = std::move(q.front());
  q.pop_front();
  return v;
}
}  // namespace

LinkServer::LinkServer(const LinkKey& key, const LinkServerConfig& config, std::uint64_t boot_id)
    : codec_(key), config_(config), boot_id_(boot_id), crypto_ready_(sodium_init() >= 0), scratch_(kMaxFrameBytes) {}

void LinkServer::rejected(std::uint64_t& counter, std::string_view why) {
  ++counter;
  last_rejection_ = why;
}

void LinkServer::on_accepted(ConnectionId id, TimePoint now) {
  Session& s = sessions_[id];
  s.deadline = now + config_.handshake_timeout;
  ++counters_.sessions_accepted;
  if (!crypto_ready_) close(id, s);
}

void LinkServer::on_bytes(ConnectionId id, std::span<const std::uint8_t> bytes, TimePoint now) {
  const auto it = sessions_.find(id);
  if (it == sessions_.end() || it->second.closing) return;
  Session& s = it->second;
  const HeaderStatus h = s.parser->feed(bytes, [&](const FrameHeader& header, std::span<const std::uint8_t> frame) {
    if (!s.closing) handle_frame(id, s, header, frame, now);
  });
  if (s.closing) return;
  if (h != HeaderStatus::kOk) {
    rejected(counters_.rejected_bad_header, describe(h));
    if (h == HeaderStatus::kUnknownVersion) ++counters_.rejected_unknown_version;
    if (s.phase == Session::Phase::kAwaitHello) session_events_.push_back({id, false, std::string(describe(h)), 0});
    close(id, s);
    return;
  }
  if (s.ack_models) {
    s.ack_models = false;
    send_ack(s, Ack{MessageType::kLocalModel, model_ack_seq(), AckResult::kAccepted});
  }
}

std::uint32_t LinkServer::model_ack_seq() const noexcept {
  return config_.defer_model_acks ? committed_model_seq_ : last_model_seq_;
}

void LinkServer::handle_frame(ConnectionId id, Session& s, const FrameHeader& h,
                              std::span<const std::uint8_t> frame, TimePoint now) {
  ++counters_.frames_received;
  if (s.phase == Session::Phase::kAwaitHello) {
    if (handle_hello(s, h, frame)) {
      session_events_.push_back({id, true, {}, s.robot_boot_id});
    } else {
      session_events_.push_back({id, false, std::string(last_rejection_), 0});
      close(id, s);
    }
    return;
  }
  if (!codec_.verify(Direction::kRobotToBase, s.context, frame)) {
    rejected(counters_.rejected_bad_tag, "frame tag does not verify (forged, corrupted or from another session)");
    return;
  }
  if (h.sequence <= s.rx_seq) {
    rejected(counters_.rejected_old_sequence, "frame sequence number is not above the last accepted (replay)");
    return;
  }
  s.rx_seq = h.sequence;
  s.deadline = now + config_.rx_timeout;
  if (s.phase != Session::Phase::kActive) activate(id, s);
  if (!known_type(h.type)) {
    rejected(counters_.rejected_unknown_type, "frame has an unknown message type");
    return;
  }
  const auto type = static_cast<MessageType>(h.type);
  if (!allowed(Direction::kRobotToBase, type) || type == MessageType::kHello) {
    rejected(counters_.rejected_wrong_direction, "message type the robot may not send");
    return;
  }
  const std::span<const std::uint8_t> payload = payload_of(frame, h);
  switch (type) {
    case MessageType::kLocalModel:
      handle_model(s, payload);
      return;
    case MessageType::kStatus: {
      Status status;
      if (const CodecStatus c = decode_status(payload, status); c != CodecStatus::kOk) {
        rejected(counters_.rejected_bad_payload, describe(c));
        return;
      }
      ++counters_.statuses;
      statuses_.push_back(status);
      send_ack(s, Ack{MessageType::kStatus, h.sequence, AckResult::kAccepted});
      return;
    }
    case MessageType::kRawScan: {
      RawScan scan;
      if (const CodecStatus c = decode_raw_scan(payload, scan); c != CodecStatus::kOk) {
        rejected(counters_.rejected_bad_payload, describe(c));
        return;
      }
      ++counters_.raw_scans;
      raw_scans_.push_back(scan);
      return;
    }
    case MessageType::kAck: {
      Ack ack;
      if (decode_ack(payload, ack) != CodecStatus::kOk || ack.acked_type != MessageType::kCommand) {
        rejected(counters_.rejected_bad_payload, "robot Ack payload is malformed or not for a command");
        return;
      }
      ++counters_.command_acks;
      command_acks_.push_back(ack);
      return;
    }
    case MessageType::kHello:
    case MessageType::kCommand:
      return;
  }
}

bool LinkServer::handle_hello(Session& s, const FrameHeader& h, std::span<const std::uint8_t> frame) {
  Hello hello;
  if (h.type != static_cast<std::uint8_t>(MessageType::kHello) || h.sequence != 0) {
    rejected(counters_.protocol_errors, "expected the robot's Hello first");
    return false;
  }
  if (const CodecStatus c = decode_hello(payload_of(frame, h), hello); c != CodecStatus::kOk) {
    rejected(counters_.rejected_bad_payload, describe(c));
    return false;
  }
  if (!codec_.verify(Direction::kRobotToBase, SessionContext{hello.nonce, {}}, frame)) {
    rejected(counters_.rejected_bad_tag,
             "the tag check of the robot's Hello failed: most likely a wrong key (the two ends' link.key_file differ)");
    ++counters_.handshake_failures;
    return false;
  }
  s.context.robot_nonce = hello.nonce;
  randombytes_buf(s.context.base_nonce.data(), s.context.base_nonce.size());
  s.robot_boot_id = hello.boot_id;
  s.phase = Session::Phase::kEstablished;
  const EncodeResult e = encode_hello(Hello{s.context.base_nonce, boot_id_}, payload_area(scratch_));
  if (e.status != CodecStatus::kOk) return false;
  const std::size_t n = codec_.seal(Direction::kBaseToRobot, s.context, MessageType::kHello, 0, e.size, scratch_);
  s.outbox.insert(s.outbox.end(), scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(n));
  return true;
}

void LinkServer::activate(ConnectionId id, Session& s) {
  s.phase = Session::Phase::kActive;
  ++counters_.sessions_activated;
  if (active_ && *active_ != id) {
    const auto old = sessions_.find(*active_);
    if (old != sessions_.end()) close(old->first, old->second);
  }
  active_ = id;
  if (robot_boot_id_ != s.robot_boot_id) {
    robot_boot_id_ = s.robot_boot_id;  // a new robot process: its model numbering restarts
    last_model_seq_ = 0;
    committed_model_seq_ = 0;
  }
}

void LinkServer::handle_model(Session& s, std::span<const std::uint8_t> payload) {
  LocalModel model;
  if (const CodecStatus c = decode_local_model(payload, model); c != CodecStatus::kOk) {
    rejected(counters_.rejected_bad_payload, describe(c));
    return;
  }
  if (model.model_seq <= last_model_seq_) {
    ++counters_.models_duplicate;
    if (model.model_seq <= model_ack_seq()) s.ack_models = true;
    return;
  }
  if (!config_.defer_model_acks) s.ack_models = true;
  if (model.model_seq != last_model_seq_ + 1) ++counters_.model_gaps;
  last_model_seq_ = model.model_seq;
  ++counters_.models_delivered;
  models_.push_back(Delivered{robot_boot_id_.value_or(0), model});
}

void LinkServer::commit_models(std::uint32_t model_seq) {
  if (!robot_boot_id_ || popped_boot_id_ != *robot_boot_id_) return;
  const std::uint32_t seq = std::min(model_seq, last_model_seq_);
  if (seq <= committed_model_seq_) return;
  committed_model_seq_ = seq;
  if (!config_.defer_model_acks || !active_) return;
  const auto it = sessions_.find(*active_);
  if (it != sessions_.end() && !it->second.closing) {
    send_ack(it->second, Ack{MessageType::kLocalModel, committed_model_seq_, AckResult::kAccepted});
  }
}

void LinkServer::restore(std::uint64_t robot_boot_id, std::uint32_t last_model_seq) {
  robot_boot_id_ = robot_boot_id;
  popped_boot_id_ = robot_boot_id;
  last_model_seq_ = last_model_seq;
  committed_model_seq_ = last_model_seq;
}

void LinkServer::send(Session& s, MessageType type, std::span<const std::uint8_t> payload) {
  for (std::size_t i = 0; i < payload.size(); ++i) scratch_[kHeaderBytes + i] = payload[i];
  const std::size_t n = codec_.seal(Direction::kBaseToRobot, s.context, type, s.tx_seq, payload.size(), scratch_);
  if (n == 0) return;
  ++s.tx_seq;
  s.outbox.insert(s.outbox.end(), scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(n));
}

void LinkServer::send_ack(Session& s, const Ack& ack) {
  std::array<std::uint8_t, 16> payload{};
  const EncodeResult e = encode_ack(ack, payload);
  if (e.status == CodecStatus::kOk) send(s, MessageType::kAck, std::span<const std::uint8_t>(payload.data(), e.size));
}

bool LinkServer::send_command(Command& command) {
  if (!active_) return false;
  Session& s = sessions_.at(*active_);
  command.command_id = next_command_id_;
  std::vector<std::uint8_t> payload(kMaxPayloadBytes);
  const EncodeResult e = encode_command(command, payload);
  if (e.status != CodecStatus::kOk) return false;
  ++next_command_id_;
  ++counters_.commands_sent;
  send(s, MessageType::kCommand, std::span<const std::uint8_t>(payload.data(), e.size));
  return true;
}

void LinkServer::close(ConnectionId id, Session& s) {
  if (s.closing) return;
  s.closing = true;
  closes_.push_back(id);
  if (active_ == id) active_.reset();
}

void LinkServer::on_closed(ConnectionId id) {
  sessions_.erase(id);
  if (active_ == id) active_.reset();
}

void LinkServer::tick(TimePoint now) {
  for (auto& [id, s] : sessions_) {
    if (!s.closing && now >= s.deadline) {
      ++counters_.timeouts;
      if (s.phase == Session::Phase::kAwaitHello) {
        session_events_.push_back({id, false, "no Hello from the robot within handshake_timeout_s", 0});
      }
      close(id, s);
    }
  }
}

std::vector<LinkServer::SessionEvent> LinkServer::take_session_events() {
  std::vector<SessionEvent> out;
  out.swap(session_events_);
  return out;
}

std::vector<LinkServer::ConnectionId> LinkServer::take_closes() {
  std::vector<ConnectionId> out;
  out.swap(closes_);
  return out;
}

std::span<const std::uint8_t> LinkServer::pending_tx(ConnectionId id) const {
  const auto it = sessions_.find(id);
  if (it == sessions_.end() || it->second.closing) return {};
  const Session& s = it->second;
  return std::span<const std::uint8_t>(s.outbox.data() + s.out_begin, s.outbox.size() - s.out_begin);
}

void LinkServer::consume_tx(ConnectionId id, std::size_t n) {
  const auto it = sessions_.find(id);
  if (it == sessions_.end()) return;
  Session& s = it->second;
  s.out_begin += std::min(n, s.outbox.size() - s.out_begin);
  if (s.out_begin == s.outbox.size()) {
    s.outbox.clear();
    s.out_begin = 0;
  }
}

std::optional<LocalModel> LinkServer::pop_model() {
  std::optional<Delivered> d = pop_front(models_);
  if (!d) return std::nullopt;
  popped_boot_id_ = d->robot_boot_id;
  return d->model;
}
std::optional<Status> LinkServer::pop_status() { return pop_front(statuses_); }
std::optional<RawScan> LinkServer::pop_raw_scan() { return pop_front(raw_scans_); }
std::optional<Ack> LinkServer::pop_command_ack() { return pop_front(command_acks_); }

}  // namespace nbvscout::link
