#include "offboard_link/link_client.hpp"

#include <sodium.h>

#include <cstring>

namespace nbvscout::link {

namespace {

constexpr std::uint32_t kLastSequence = UINT32_MAX - 1;
constexpr std::size_t kMaxAckPayload = 12;  // u8 + varint (<= 10) + u8

std::span<const std::uint8_t> payload_of(std::span<const std::uint8_t> frame, const FrameHeader& h) noexcept {
  return frame.subspan(kHeaderBytes, h.payload_length);
}

AckResult ack_result(ClampOutcome o) noexcept {
  switch (o) {
    case ClampOutcome::kAccepted:
      return AckResult::kAccepted;
    case ClampOutcome::kClamped:
      return AckResult::kClamped;
    case ClampOutcome::kRejected:
      break;
  }
  return AckResult::kRejected;
}

}  // namespace

std::string_view describe(ClientConfigError e) noexcept {
  switch (e) {
    case ClientConfigError::kOk:
      return "ok";
    case ClientConfigError::kTimeouts:
      return "link timeouts (connect, handshake, rx, motion) must be positive";
    case ClientConfigError::kStatusPeriod:
      return "link.status_period_s must be positive and shorter than link.rx_timeout_s";
    case ClientConfigError::kBackoff:
      return "link backoff must satisfy 0 < backoff_initial_s <= backoff_max_s";
    case ClientConfigError::kLimits:
      return "command limits are invalid";
    case ClientConfigError::kCrypto:
      return "libsodium failed to initialise";
    case ClientConfigError::kAlreadyConfigured:
      return "the link client is configured once, before it runs";
  }
  return "unknown";
}

LinkClient::LinkClient(const LinkKey& key, ResendRing& ring, std::uint64_t boot_id) noexcept
    : codec_(key), ring_(ring), boot_id_(boot_id) {}

ClientConfigError LinkClient::configure(const LinkClientConfig& c) noexcept {
  if (state_ != State::kUnconfigured) return ClientConfigError::kAlreadyConfigured;
  const Duration zero{};
  if (c.connect_timeout <= zero || c.handshake_timeout <= zero || c.rx_timeout <= zero ||
      c.motion_timeout <= zero) {
    return ClientConfigError::kTimeouts;
  }
  if (c.status_period <= zero || c.status_period >= c.rx_timeout) return ClientConfigError::kStatusPeriod;
  if (c.backoff_initial <= zero || c.backoff_initial > c.backoff_max) return ClientConfigError::kBackoff;
  if (validate(c.limits) != LimitsError::kOk) return ClientConfigError::kLimits;
  if (sodium_init() < 0) return ClientConfigError::kCrypto;
  config_ = c;
  backoff_ = Backoff(c.backoff_initial, c.backoff_max);
  state_ = State::kDisconnected;
  return ClientConfigError::kOk;
}

LinkClient::Submit LinkClient::submit_local_model(LocalModel& model) noexcept {
  model.model_seq = next_model_seq_;
  const EncodeResult e = encode_local_model(model, scratch_);
  if (e.status != CodecStatus::kOk) {
    ++counters_.models_rejected;
    return Submit::kRejected;
  }
  switch (ring_.push(next_model_seq_, std::span<const std::uint8_t>(scratch_.data(), e.size))) {
    case ResendRing::Push::kStored:
      break;
    case ResendRing::Push::kFull:
      ++counters_.models_dropped_ring_full;
      ring_full_ = true;
      return Submit::kDroppedRingFull;
    case ResendRing::Push::kBadRecord:
      ++counters_.models_rejected;
      return Submit::kRejected;
  }
  ring_full_ = false;
  ++next_model_seq_;
  ++counters_.models_queued;
  return Submit::kQueued;
}

bool LinkClient::submit_raw_scan(const RawScan& scan) noexcept {
  const std::span<std::uint8_t> slot = state_ == State::kConnected ? frame_slot() : std::span<std::uint8_t>{};
  if (slot.empty()) {
    ++counters_.raw_scans_dropped;
    return false;
  }
  const EncodeResult e = encode_raw_scan(scan, payload_area(slot));
  if (e.status != CodecStatus::kOk) {
    ++counters_.raw_scans_dropped;
    return false;
  }
  commit_frame(MessageType::kRawScan, e.size);
  ++counters_.raw_scans_sent;
  return true;
}

void LinkClient::set_status(const Status& status) noexcept { status_ = status; }

bool LinkClient::pop_command(ReceivedCommand& out) noexcept {
  if (command_count_ == 0) return false;
  out = commands_[command_head_];
  command_head_ = (command_head_ + 1) % kCommandQueue;
  --command_count_;
  return true;
}

bool LinkClient::motion_timed_out(TimePoint now) const noexcept {
  return !last_motion_ || now - *last_motion_ > config_.motion_timeout;
}

bool LinkClient::wants_connect(TimePoint now) const noexcept {
  if (close_pending_) return false;
  return state_ == State::kDisconnected || (state_ == State::kReconnecting && now >= retry_at_);
}

void LinkClient::on_connect_started(TimePoint now) noexcept {
  if (state_ != State::kDisconnected && state_ != State::kReconnecting) return;
  reset_session();
  state_ = State::kConnecting;
  deadline_ = now + config_.connect_timeout;
}

void LinkClient::on_connected(TimePoint now) noexcept {
  if (state_ != State::kConnecting) return;
  state_ = State::kHandshaking;
  deadline_ = now + config_.handshake_timeout;
  randombytes_buf(context_.robot_nonce.data(), context_.robot_nonce.size());
  const std::span<std::uint8_t> slot = frame_slot();
  const EncodeResult e = encode_hello(Hello{context_.robot_nonce, boot_id_}, payload_area(slot));
  if (e.status != CodecStatus::kOk) return;
  const std::size_t n = codec_.seal(Direction::kRobotToBase, SessionContext{context_.robot_nonce, {}},
                                    MessageType::kHello, 0, e.size, slot);
  out_end_ += n;
}

void LinkClient::on_connection_lost(TimePoint now) noexcept {
  if (state_ == State::kUnconfigured || state_ == State::kReconnecting || state_ == State::kDisconnected) return;
  drop(now);
  close_pending_ = false;  // the driver already closed the socket
}

void LinkClient::rejected(std::uint64_t& counter, std::string_view why) noexcept {
  ++counter;
  last_rejection_ = why;
}

void LinkClient::drop(TimePoint now) noexcept {
  if (state_ == State::kConnected) ++counters_.connection_losses;
  state_ = State::kReconnecting;
  close_pending_ = true;
  retry_at_ = now + backoff_.next();
  reset_session();
}

void LinkClient::reset_session() noexcept {
  parser_.reset();
  out_begin_ = out_end_ = 0;
  ring_.rewind();
  context_ = SessionContext{};
  tx_seq_ = 1;
  rx_seq_ = 0;
  ack_count_ = 0;
  status_due_ = false;
}

void LinkClient::on_bytes(std::span<const std::uint8_t> bytes, TimePoint now) noexcept {
  if (state_ != State::kHandshaking && state_ != State::kConnected) return;
  const HeaderStatus h = parser_.feed(
      bytes, [&](const FrameHeader& header, std::span<const std::uint8_t> frame) { handle_frame(header, frame, now); });
  if (close_pending_) return;
  if (h != HeaderStatus::kOk) {
    rejected(counters_.rejected_bad_header, describe(h));
    if (h == HeaderStatus::kUnknownVersion) ++counters_.rejected_unknown_version;
    drop(now);
  }
}

void LinkClient::handle_frame(const FrameHeader& header, std::span<const std::uint8_t> frame,
                              TimePoint now) noexcept {
  if (close_pending_) return;
  ++counters_.frames_received;
  if (state_ == State::kHandshaking) {
    handle_hello(header, frame, now);
    return;
  }
  if (!codec_.verify(Direction::kBaseToRobot, context_, frame)) {
    rejected(counters_.rejected_bad_tag, "frame tag does not verify (forged, corrupted or from another session)");
    return;
  }
  if (header.sequence <= rx_seq_) {
    rejected(counters_.rejected_old_sequence, "frame sequence number is not above the last accepted (replay)");
    return;
  }
  rx_seq_ = header.sequence;
  last_rx_ = now;
  if (!known_type(header.type)) {
    rejected(counters_.rejected_unknown_type, "frame has an unknown message type");
    return;
  }
  const auto type = static_cast<MessageType>(header.type);
  if (!allowed(Direction::kBaseToRobot, type) || type == MessageType::kHello) {
    rejected(counters_.rejected_wrong_direction, "message type the base may not send");
    return;
  }
  if (type == MessageType::kCommand) {
    handle_command(payload_of(frame, header), now);
  } else {
    handle_ack(payload_of(frame, header));
  }
}

void LinkClient::handle_hello(const FrameHeader& header, std::span<const std::uint8_t> frame,
                              TimePoint now) noexcept {
  Hello hello;
  if (header.type != static_cast<std::uint8_t>(MessageType::kHello) || header.sequence != 0) {
    rejected(counters_.protocol_errors, "expected the base's Hello first");
    drop(now);
    return;
  }
  if (const CodecStatus s = decode_hello(payload_of(frame, header), hello); s != CodecStatus::kOk) {
    rejected(counters_.rejected_bad_payload, describe(s));
    drop(now);
    return;
  }
  const SessionContext candidate{context_.robot_nonce, hello.nonce};
  if (!codec_.verify(Direction::kBaseToRobot, candidate, frame)) {
    rejected(counters_.rejected_bad_tag, "base Hello tag does not verify (wrong key?)");
    ++counters_.handshake_failures;
    drop(now);
    return;
  }
  context_ = candidate;
  state_ = State::kConnected;
  last_rx_ = now;
  backoff_.reset();
  ++counters_.connects;
  status_due_ = true;
  next_status_ = now + config_.status_period;
}

void LinkClient::handle_command(std::span<const std::uint8_t> payload, TimePoint now) noexcept {
  ReceivedCommand rc;
  if (const CodecStatus s = decode_command(payload, rc.command); s != CodecStatus::kOk) {
    rejected(counters_.rejected_bad_payload, describe(s));
    return;
  }
  rc.clamp = clamp_command(rc.command, config_.limits, MotionState{status_.odometry, status_.speed_m_s});
  rc.received = now;
  AckResult result = ack_result(rc.clamp.outcome);
  if (rc.clamp.outcome == ClampOutcome::kRejected) {
    rejected(counters_.commands_rejected, describe(rc.clamp.reason));
  } else if (command_count_ == kCommandQueue) {
    ++counters_.commands_dropped_queue_full;
    result = AckResult::kRejected;
  } else {
    commands_[(command_head_ + command_count_) % kCommandQueue] = rc;
    ++command_count_;
    if (rc.clamp.outcome == ClampOutcome::kClamped) {
      ++counters_.commands_clamped;
    } else {
      ++counters_.commands_accepted;
    }
    if (is_motion(rc.command.kind)) last_motion_ = now;
  }
  send_ack(Ack{MessageType::kCommand, rc.command.command_id, result});
}

void LinkClient::send_ack(const Ack& ack) noexcept {
  const std::span<std::uint8_t> slot = ack_count_ == 0 ? frame_slot(kMaxAckPayload) : std::span<std::uint8_t>{};
  if (!slot.empty()) {
    const EncodeResult e = encode_ack(ack, payload_area(slot));
    if (e.status == CodecStatus::kOk) commit_frame(MessageType::kAck, e.size);
  } else if (ack_count_ < acks_.size()) {
    acks_[ack_count_++] = ack;  // the outbox is full: sent by the next pump
  } else {
    ++counters_.acks_dropped;
  }
}

void LinkClient::handle_ack(std::span<const std::uint8_t> payload) noexcept {
  Ack ack;
  if (const CodecStatus s = decode_ack(payload, ack); s != CodecStatus::kOk) {
    rejected(counters_.rejected_bad_payload, describe(s));
    return;
  }
  if (ack.acked_type == MessageType::kLocalModel) {
    const std::uint32_t id = ack.id > UINT32_MAX ? UINT32_MAX : static_cast<std::uint32_t>(ack.id);
    counters_.models_acked += ring_.ack_through(id);
  }
}

void LinkClient::tick(TimePoint now) noexcept {
  switch (state_) {
    case State::kConnecting:
    case State::kHandshaking:
      if (now >= deadline_) {
        ++counters_.connect_timeouts;
        drop(now);
      }
      return;
    case State::kConnected:
      if (now - last_rx_ >= config_.rx_timeout) {
        ++counters_.rx_timeouts;
        drop(now);
        return;
      }
      if (tx_seq_ >= kLastSequence) {  // renew the session before the sequence wraps
        drop(now);
        return;
      }
      if (now >= next_status_) {
        status_due_ = true;
        next_status_ = now + config_.status_period;
      }
      pump();
      return;
    case State::kUnconfigured:
    case State::kDisconnected:
    case State::kReconnecting:
      return;
  }
}

void LinkClient::pump() noexcept {
  while (true) {
    if (ack_count_ > 0) {
      const std::span<std::uint8_t> slot = frame_slot(kMaxAckPayload);
      if (slot.empty()) return;
      const EncodeResult e = encode_ack(acks_[0], payload_area(slot));
      for (std::size_t i = 1; i < ack_count_; ++i) acks_[i - 1] = acks_[i];
      --ack_count_;
      if (e.status == CodecStatus::kOk) commit_frame(MessageType::kAck, e.size);
      continue;
    }
    if (status_due_) {
      if (!queue_status()) return;
      status_due_ = false;
      continue;
    }
    if (!ring_.has_unsent() || !queue_model()) return;
  }
}

bool LinkClient::queue_status() noexcept {
  const std::span<std::uint8_t> slot = frame_slot();
  if (slot.empty()) return false;
  Status s = status_;
  const Counters& c = counters_;
  s.set(StatusCounter::kModelsQueued, c.models_queued);
  s.set(StatusCounter::kModelsDroppedRingFull, c.models_dropped_ring_full);
  s.set(StatusCounter::kModelsAcked, c.models_acked);
  s.set(StatusCounter::kModelsResent, c.models_resent);
  s.set(StatusCounter::kFramesRejectedBadTag, c.rejected_bad_tag);
  s.set(StatusCounter::kFramesRejectedOldSequence, c.rejected_old_sequence);
  s.set(StatusCounter::kFramesRejectedBadHeader, c.rejected_bad_header);
  s.set(StatusCounter::kFramesRejectedUnknownType, c.rejected_unknown_type + c.rejected_wrong_direction);
  s.set(StatusCounter::kFramesRejectedBadPayload, c.rejected_bad_payload);
  s.set(StatusCounter::kCommandsAccepted, c.commands_accepted);
  s.set(StatusCounter::kCommandsClamped, c.commands_clamped);
  s.set(StatusCounter::kCommandsRejected, c.commands_rejected + c.commands_dropped_queue_full);
  s.set(StatusCounter::kConnects, c.connects);
  s.set(StatusCounter::kConnectionLosses, c.connection_losses);
  if (ring_full_) s.faults |= fault::kResendRingFull;
  const EncodeResult e = encode_status(s, payload_area(slot));
  if (e.status == CodecStatus::kOk) {
    commit_frame(MessageType::kStatus, e.size);
    ++counters_.statuses_sent;
  }
  return true;
}

bool LinkClient::queue_model() noexcept {
  const std::span<const std::uint8_t> payload = ring_.payload(ring_.sent());
  const std::span<std::uint8_t> slot = frame_slot(payload.size());
  if (slot.empty()) return false;
  std::memcpy(slot.data() + kHeaderBytes, payload.data(), payload.size());
  if (ring_.record(ring_.sent()).sends > 0) ++counters_.models_resent;
  ring_.mark_sent();
  commit_frame(MessageType::kLocalModel, payload.size());
  ++counters_.models_sent;
  return true;
}

std::span<std::uint8_t> LinkClient::frame_slot(std::size_t max_payload) noexcept {
  const std::size_t need = kHeaderBytes + max_payload + kTagBytes;
  if (outbox_.size() - out_end_ < need && out_begin_ > 0) {
    std::memmove(outbox_.data(), outbox_.data() + out_begin_, out_end_ - out_begin_);
    out_end_ -= out_begin_;
    out_begin_ = 0;
  }
  if (outbox_.size() - out_end_ < need) return {};
  return std::span<std::uint8_t>(outbox_.data() + out_end_, need);
}

void LinkClient::commit_frame(MessageType type, std::size_t payload_length) noexcept {
  const std::size_t n = codec_.seal(Direction::kRobotToBase, context_, type, tx_seq_, payload_length,
                                    std::span<std::uint8_t>(outbox_.data() + out_end_, outbox_.size() - out_end_));
  if (n == 0) return;
  ++tx_seq_;
  out_end_ += n;
}

std::span<const std::uint8_t> LinkClient::pending_tx() const noexcept {
  return std::span<const std::uint8_t>(outbox_.data() + out_begin_, out_end_ - out_begin_);
}

void LinkClient::consume_tx(std::size_t n) noexcept {
  out_begin_ += n < out_end_ - out_begin_ ? n : out_end_ - out_begin_;
  if (out_begin_ == out_end_) out_begin_ = out_end_ = 0;
}

}  // namespace nbvscout::link
