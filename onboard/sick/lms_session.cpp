#include "onboard/sick/lms_session.hpp"

#include "onboard/sick/wire_timing.hpp"

namespace nbvscout::sick {

namespace {

constexpr std::size_t kTelegramOverhead = kHeaderBytes + 1 + kCrcBytes + 1;  // + command, status

}  // namespace

const char* describe(LinkState s) noexcept {
  switch (s) {
    case LinkState::kClosed:
      return "closed";
    case LinkState::kReconnecting:
      return "reconnecting";
    case LinkState::kProbing:
      return "probing";
    case LinkState::kIdentifying:
      return "identifying";
    case LinkState::kStopping:
      return "stopping";
    case LinkState::kSettingVariant:
      return "setting-variant";
    case LinkState::kReadingConfig:
      return "reading-config";
    case LinkState::kInstallation:
      return "installation";
    case LinkState::kWritingConfig:
      return "writing-config";
    case LinkState::kReadingErrors:
      return "reading-errors";
    case LinkState::kVerifying:
      return "verifying";
    case LinkState::kSwitchingBaud:
      return "switching-baud";
    case LinkState::kBaudSettle:
      return "baud-settle";
    case LinkState::kStartingStream:
      return "starting-stream";
    case LinkState::kStreaming:
      return "streaming";
    case LinkState::kNoData:
      return "no-data";
    case LinkState::kFault:
      return "fault";
  }
  return "unknown";
}

const char* describe(Refusal r) noexcept {
  switch (r) {
    case Refusal::kNone:
      return "none";
    case Refusal::kDeviceError:
      return "the LMS reports a device error in its status (0x31 reply, device status byte not 0); "
             "its 0x32 error list is in the start-up log";
    case Refusal::kStatusMismatch:
      return "after configuring, the LMS status disagrees with what was set "
             "(device status, scan angle, resolution or units)";
    case Refusal::kBadStatusBlock:
      return "the LMS status reply (0xB1) is not 152 bytes and a status byte";
    case Refusal::kModeRefused:
      return "the LMS refused an operating mode change (0x20)";
    case Refusal::kVariantRefused:
      return "the LMS refused the variant (0x3B scan angle and resolution)";
    case Refusal::kConfigRefused:
      return "the LMS refused the configuration write (0x77, units)";
    case Refusal::kOperatingModeMismatch:
      return "after configuring, the LMS status reports another operating mode than the one set (0x25, or 0x00 "
             "after a configuration write): another host may be driving it";
    case Refusal::kUnsupportedVariant:
      return "the LMS status reports a variant other than 0, the standard LMS 2xx type 6 (1: LMS211-/221-S19/-S20); "
             "this driver knows the standard device's telegrams only";
  }
  return "unknown";
}

SessionConfigError validate(const SessionConfig& c) noexcept {
  if (baud_mode_byte(c.target_baud) == 0) return SessionConfigError::kBaud;
  for (const std::uint32_t b : c.probe_bauds) {
    if (baud_mode_byte(b) == 0) return SessionConfigError::kBaud;
  }
  const bool variant_ok = (c.angle_deg == 180 && (c.resolution_cdeg == 50 || c.resolution_cdeg == 100)) ||
                          (c.angle_deg == 100 && (c.resolution_cdeg == 25 || c.resolution_cdeg == 50 ||
                                                  c.resolution_cdeg == 100));
  if (!variant_ok) return SessionConfigError::kVariant;
  if (!(c.reply_timeout_s > 0.0 && c.config_write_timeout_s > 0.0 && c.baud_settle_s >= 0.0 &&
        c.reopen_interval_s > 0.0 && c.nodata_periods >= 1.0 && c.nodata_restart_s >= 0.0 &&
        c.fault_retry_s > 0.0)) {
    return SessionConfigError::kTimes;
  }
  return SessionConfigError::kOk;
}

const char* describe(SessionConfigError e) noexcept {
  switch (e) {
    case SessionConfigError::kOk:
      return "ok";
    case SessionConfigError::kBaud:
      return "sick baud rates must be 9600, 38400 or 500000";
    case SessionConfigError::kVariant:
      return "sick variant must be 180 deg at 0.5 or 1 deg, or 100 deg at 0.25, 0.5 or 1 deg";
    case SessionConfigError::kTimes:
      return "sick time-outs must be positive seconds and nodata_periods at least 1";
  }
  return "unknown";
}

LmsSession::LmsSession(const SessionConfig& config) noexcept : config_(config) {
  build_probe_order(0);
}

double LmsSession::scan_period_s() const noexcept {
  // The mirror turns at 75 Hz; a 0.5 deg scan interlaces two turns, 0.25 deg four.
  double period = 1.0 / 75.0;
  if (config_.resolution_cdeg == 50) period *= 2.0;
  if (config_.resolution_cdeg == 25) period *= 4.0;
  if (active_mode_.mean_of > 1) period *= active_mode_.mean_of;
  return period;
}

std::size_t LmsSession::beams() const noexcept {
  return static_cast<std::size_t>(config_.angle_deg) * 100U / config_.resolution_cdeg + 1U;
}

OutputMode LmsSession::sanitised(OutputMode mode) const noexcept {
  if (mode.mean_of == 1) mode.mean_of = 0;
  if (mode.first_beam == 0 || mode.last_beam < mode.first_beam || mode.last_beam > beams()) {
    mode.first_beam = 0;
    mode.last_beam = 0;
  }
  return mode;
}

std::size_t LmsSession::encode_output(OutputMode m) noexcept {
  if (m.subrange()) {
    return m.mean_of > 1 ? encode_mean_subrange_mode(m.mean_of, m.first_beam, m.last_beam, scratch_)
                         : encode_subrange_mode(m.first_beam, m.last_beam, scratch_);
  }
  return m.mean_of > 1 ? encode_mean_values_mode(m.mean_of, scratch_) : encode_mode(mode::kContinuous, scratch_);
}

void LmsSession::build_probe_order(std::uint32_t first) noexcept {
  probe_count_ = 0;
  if (first != 0) probe_order_[probe_count_++] = first;
  for (const std::uint32_t b : config_.probe_bauds) {
    bool seen = false;
    for (std::size_t i = 0; i < probe_count_; ++i) seen = seen || probe_order_[i] == b;
    if (!seen && probe_count_ < 4) probe_order_[probe_count_++] = b;
  }
}

void LmsSession::push(Action::Kind kind, std::uint32_t baud, const std::uint8_t* bytes, std::size_t n) noexcept {
  if (action_count_ == kMaxActions) {
    ++counters_.dropped_actions;
    return;
  }
  Action& a = actions_[(action_head_ + action_count_) % kMaxActions];
  a.kind = kind;
  a.baud = baud;
  a.bytes.clear();
  for (std::size_t i = 0; i < n; ++i) (void)a.bytes.push_back(bytes[i]);
  ++action_count_;
}

bool LmsSession::next_action(Action& out) noexcept {
  if (action_count_ == 0) return false;
  out = actions_[action_head_];
  action_head_ = (action_head_ + 1) % kMaxActions;
  --action_count_;
  return true;
}

void LmsSession::start(double now) noexcept {
  last_good_baud_ = 0;
  build_probe_order(0);
  state_ = LinkState::kReconnecting;
  timer_ = now;
  pending_.active = false;
  push(Action::Kind::kOpenPort, probe_order_[0], nullptr, 0);
  probe_index_ = 0;
}

void LmsSession::on_port_opened(double now) noexcept {
  if (state_ != LinkState::kReconnecting) return;
  if (last_good_baud_ != 0) ++counters_.reconnects;
  build_probe_order(last_good_baud_);
  baud_ = probe_order_[0];
  begin_probe(0, now);
}

void LmsSession::on_port_open_failed(double now) noexcept {
  state_ = LinkState::kReconnecting;
  timer_ = now + config_.reopen_interval_s;
}

void LmsSession::on_port_lost(double now) noexcept {
  pending_.active = false;
  mode_change_pending_ = false;
  configured_ = false;
  action_count_ = 0;
  state_ = LinkState::kReconnecting;
  timer_ = now + config_.reopen_interval_s;
}

void LmsSession::send(LinkState next, std::size_t n, std::uint8_t expected_reply, std::size_t reply_bytes,
                      double base_timeout, double now) noexcept {
  state_ = next;
  pending_.active = n > 0;
  if (n == 0) return;
  pending_.expected_reply = expected_reply;
  pending_.bytes.clear();
  for (std::size_t i = 0; i < n; ++i) (void)pending_.bytes.push_back(scratch_[i]);
  pending_.timeout = base_timeout + 2.0 * wire_seconds(n + 1 + reply_bytes + kTelegramOverhead, baud_);
  pending_.deadline = now + pending_.timeout;
  pending_.retries_left = config_.max_retries;
  push(Action::Kind::kSend, 0, pending_.bytes.begin(), n);
}

void LmsSession::begin_probe(std::size_t index, double now) noexcept {
  probe_index_ = index;
  installation_ = false;
  const std::uint32_t b = probe_order_[index];
  if (b != baud_) {
    push(Action::Kind::kSetBaud, b, nullptr, 0);
    baud_ = b;
  }
  const std::size_t n = encode_status_request(scratch_);
  send(LinkState::kProbing, n, reply::kStatus, kStatusReplyData, config_.reply_timeout_s, now);
  pending_.retries_left = 0;  // an unanswered probe moves on to the next rate
}

void LmsSession::probe_next(double now) noexcept {
  if (probe_index_ + 1 < probe_count_) {
    begin_probe(probe_index_ + 1, now);
    return;
  }
  // Nothing answered at any rate: wait, then go round again.
  ++counters_.restarts;
  pending_.active = false;
  configured_ = false;
  state_ = LinkState::kNoData;
  timer_ = now + config_.nodata_restart_s;
}

void LmsSession::restart_sequence(double now) noexcept {
  ++counters_.restarts;
  mode_change_pending_ = false;
  configured_ = false;
  build_probe_order(baud_);
  begin_probe(0, now);
}

// What the status block itself refuses, at the probe and after configuring.
bool LmsSession::status_refused(double now) noexcept {
  if (status_.device_status != 0) {
    enter_fault(Refusal::kDeviceError, now);
    return true;
  }
  if (status_.variant != kVariantStandard) {
    enter_fault(Refusal::kUnsupportedVariant, now);
    return true;
  }
  return false;
}

void LmsSession::enter_fault(Refusal why, double now) noexcept {
  ++counters_.refusals;
  refusal_ = why;
  pending_.active = false;
  state_ = LinkState::kFault;
  timer_ = now + config_.fault_retry_s;
}

void LmsSession::request_failed(double now) noexcept {
  if (state_ == LinkState::kProbing) {
    probe_next(now);
  } else if (mode_change_pending_ && streaming()) {
    mode_change_pending_ = false;
    pending_.active = false;
  } else {
    restart_sequence(now);
  }
}

bool LmsSession::on_event(TelegramFramer::Event event, const TelegramView& telegram, double now) noexcept {
  switch (event) {
    case TelegramFramer::Event::kAckByte:
      return false;
    case TelegramFramer::Event::kNakByte:
      if (!pending_.active) return false;
      ++counters_.naks;
      if (pending_.retries_left == 0) {
        request_failed(now);
        return false;
      }
      --pending_.retries_left;
      ++counters_.resends;
      pending_.deadline = now + pending_.timeout;
      push(Action::Kind::kSend, 0, pending_.bytes.begin(), pending_.bytes.size());
      return false;
    case TelegramFramer::Event::kTelegram:
      break;
  }
  if ((telegram.address & kLmsToHost) == 0) return false;  // our own echo, if any
  if (!telegram.data.empty()) {
    health_.last_status_byte = telegram.data.back();
    if (!status_byte_healthy(health_.last_status_byte)) ++health_.unhealthy_telegrams;
  }
  const std::uint8_t c = telegram.command;
  const bool scan_telegram = c == reply::kMeasuredValues || c == reply::kMeanMeasuredValues ||
                             c == reply::kSubrangeValues || c == reply::kMeanSubrangeValues;
  if (scan_telegram) {
    if (!streaming()) return false;  // leftovers of an earlier stream during start-up
    const bool mean = c == reply::kMeanMeasuredValues || c == reply::kMeanSubrangeValues;
    const bool sub = c == reply::kSubrangeValues || c == reply::kMeanSubrangeValues;
    const bool expected_kind = (active_mode_.mean_of > 1) == mean && active_mode_.subrange() == sub;
    if (!expected_kind && !mode_change_pending_) {
      ++counters_.unexpected;
      return false;
    }
    last_scan_ = now;
    if (state_ == LinkState::kNoData) state_ = LinkState::kStreaming;
    ++counters_.scans;
    return true;
  }
  if (pending_.active && telegram.command == pending_.expected_reply) {
    on_reply(telegram, now);
  } else {
    ++counters_.unexpected;
  }
  return false;
}

void LmsSession::on_reply(const TelegramView& telegram, double now) noexcept {
  pending_.active = false;
  const auto data = telegram.data;
  switch (state_) {
    case LinkState::kProbing: {
      last_good_baud_ = baud_;
      have_status_ = decode_status_block(data, status_);
      if (!have_status_) {
        enter_fault(Refusal::kBadStatusBlock, now);
        return;
      }
      const std::size_t n = encode_error_request(scratch_);
      send(LinkState::kReadingErrors, n, reply::kErrors, 2 * kMaxLoggedErrors, config_.reply_timeout_s, now);
      return;
    }
    case LinkState::kReadingErrors: {
      const int listed = decode_errors(data, errors_);
      error_count_ = listed < 0 ? 0 : static_cast<std::size_t>(listed);
      ++counters_.error_lists;
      if (status_refused(now)) return;
      const std::size_t n = encode_type_request(scratch_);
      send(LinkState::kIdentifying, n, reply::kType, kTypeReplyData, config_.reply_timeout_s, now);
      return;
    }
    case LinkState::kVerifying: {
      have_status_ = decode_status_block(data, status_);
      if (!have_status_) {
        enter_fault(Refusal::kBadStatusBlock, now);
        return;
      }
      if (status_refused(now)) return;
      if (status_.angle_deg != config_.angle_deg || status_.resolution_cdeg != config_.resolution_cdeg ||
          status_.units != kConfigUnitsMillimetres) {
        enter_fault(Refusal::kStatusMismatch, now);
        return;
      }
      if (status_.operating_mode != mode::kStopStreaming &&
          !(installation_ && status_.operating_mode == mode::kInstallation)) {
        enter_fault(Refusal::kOperatingModeMismatch, now);
        return;
      }
      after_configuration(now);
      return;
    }
    case LinkState::kIdentifying: {
      const std::size_t n = encode_mode(mode::kStopStreaming, scratch_);
      send(LinkState::kStopping, n, reply::kModeChange, 1, config_.reply_timeout_s, now);
      return;
    }
    case LinkState::kStopping: {
      if (data.empty() || data[0] != kModeChangeDone) {
        enter_fault(Refusal::kModeRefused, now);
        return;
      }
      active_mode_ = OutputMode{};
      const std::size_t n = encode_variant(config_.angle_deg, config_.resolution_cdeg, scratch_);
      send(LinkState::kSettingVariant, n, reply::kVariant, 5, config_.reply_timeout_s, now);
      return;
    }
    case LinkState::kSettingVariant: {
      const bool ok = data.size() >= 5 && data[0] == 0x01 &&
                      (data[1] | (data[2] << 8U)) == config_.angle_deg &&
                      (data[3] | (data[4] << 8U)) == config_.resolution_cdeg;
      if (!ok) {
        enter_fault(Refusal::kVariantRefused, now);
        return;
      }
      const std::size_t n = encode_read_configuration(scratch_);
      send(LinkState::kReadingConfig, n, reply::kConfiguration, kConfigBytes, config_.reply_timeout_s, now);
      return;
    }
    case LinkState::kReadingConfig: {
      if (data.size() < kConfigBytes) {
        request_failed(now);
        return;
      }
      for (std::size_t i = 0; i < kConfigBytes; ++i) configuration_[i] = data[i];
      if (configuration_[kConfigUnitsOffset] == kConfigUnitsMillimetres) {
        verify(now);
        return;
      }
      const std::size_t n = encode_installation_mode(scratch_);
      send(LinkState::kInstallation, n, reply::kModeChange, 1, config_.reply_timeout_s, now);
      return;
    }
    case LinkState::kInstallation: {
      if (data.empty() || data[0] != kModeChangeDone) {
        enter_fault(Refusal::kModeRefused, now);
        return;
      }
      installation_ = true;
      configuration_[kConfigUnitsOffset] = kConfigUnitsMillimetres;
      const std::size_t n = encode_write_configuration(configuration_, scratch_);
      send(LinkState::kWritingConfig, n, reply::kConfigurationWritten, 1 + kConfigBytes,
           config_.config_write_timeout_s, now);
      return;
    }
    case LinkState::kWritingConfig: {
      if (data.size() < 1 + kConfigBytes || data[0] != 0x01 ||
          data[1 + kConfigUnitsOffset] != kConfigUnitsMillimetres) {
        enter_fault(Refusal::kConfigRefused, now);
        return;
      }
      verify(now);
      return;
    }
    case LinkState::kSwitchingBaud: {
      if (data.empty() || data[0] != kModeChangeDone) {
        enter_fault(Refusal::kModeRefused, now);
        return;
      }
      state_ = LinkState::kBaudSettle;
      timer_ = now + config_.baud_settle_s;
      return;
    }
    case LinkState::kStartingStream: {
      if (data.empty() || data[0] != kModeChangeDone) {
        enter_fault(Refusal::kModeRefused, now);
        return;
      }
      active_mode_ = switching_to_;
      state_ = LinkState::kStreaming;
      configured_ = true;
      refusal_ = Refusal::kNone;
      last_scan_ = now;
      return;
    }
    case LinkState::kStreaming:
    case LinkState::kNoData:
      if (mode_change_pending_) {
        mode_change_pending_ = false;
        if (!data.empty() && data[0] == kModeChangeDone) {
          active_mode_ = switching_to_;
          last_scan_ = now;
        } else {
          ++counters_.refusals;
        }
      }
      return;
    default:
      ++counters_.unexpected;
      return;
  }
}

void LmsSession::verify(double now) noexcept {
  const std::size_t n = encode_status_request(scratch_);
  send(LinkState::kVerifying, n, reply::kStatus, kStatusReplyData, config_.reply_timeout_s, now);
}

void LmsSession::after_configuration(double now) noexcept {
  if (baud_ == config_.target_baud) {
    start_stream(now);
    return;
  }
  const std::size_t n = encode_mode(baud_mode_byte(config_.target_baud), scratch_);
  send(LinkState::kSwitchingBaud, n, reply::kModeChange, 1, config_.reply_timeout_s, now);
}

void LmsSession::start_stream(double now) noexcept {
  switching_to_ = wanted_mode_;
  const std::size_t n = encode_output(wanted_mode_);
  send(LinkState::kStartingStream, n, reply::kModeChange, 1, config_.reply_timeout_s, now);
}

void LmsSession::send_mode_change(double now) noexcept {
  switching_to_ = wanted_mode_;
  mode_change_pending_ = true;
  const LinkState keep = state_;
  const std::size_t n = encode_output(wanted_mode_);
  send(keep, n, reply::kModeChange, 1, config_.reply_timeout_s, now);
}

void LmsSession::request_output(OutputMode mode) noexcept { wanted_mode_ = sanitised(mode); }

void LmsSession::tick(double now) noexcept {
  switch (state_) {
    case LinkState::kClosed:
      return;
    case LinkState::kReconnecting:
      if (now >= timer_ && action_count_ == 0) {
        timer_ = now + config_.reopen_interval_s;
        push(Action::Kind::kOpenPort, last_good_baud_ != 0 ? last_good_baud_ : probe_order_[0], nullptr, 0);
      }
      return;
    case LinkState::kBaudSettle:
      if (now >= timer_) {
        push(Action::Kind::kSetBaud, config_.target_baud, nullptr, 0);
        baud_ = config_.target_baud;
        last_good_baud_ = baud_;
        start_stream(now);
      }
      return;
    case LinkState::kFault:
      if (now >= timer_) restart_sequence(now);
      return;
    case LinkState::kStreaming:
    case LinkState::kNoData: {
      if (!configured_) {
        if (now >= timer_) restart_sequence(now);
        return;
      }
      if (pending_.active && now >= pending_.deadline) {
        ++counters_.timeouts;
        if (pending_.retries_left > 0) {
          --pending_.retries_left;
          ++counters_.resends;
          pending_.deadline = now + pending_.timeout;
          push(Action::Kind::kSend, 0, pending_.bytes.begin(), pending_.bytes.size());
        } else {
          request_failed(now);
        }
      }
      if (!pending_.active && !mode_change_pending_ && wanted_mode_ != active_mode_) send_mode_change(now);
      const double silent = now - last_scan_;
      if (state_ == LinkState::kStreaming && silent > config_.nodata_periods * scan_period_s()) {
        ++counters_.nodata;
        state_ = LinkState::kNoData;
        timer_ = now + config_.nodata_restart_s;
      } else if (state_ == LinkState::kNoData && !pending_.active && now >= timer_ &&
                 silent > config_.nodata_periods * scan_period_s()) {
        restart_sequence(now);
      }
      return;
    }
    default:
      if (pending_.active && now >= pending_.deadline) {
        ++counters_.timeouts;
        if (pending_.retries_left > 0) {
          --pending_.retries_left;
          ++counters_.resends;
          pending_.deadline = now + pending_.timeout;
          push(Action::Kind::kSend, 0, pending_.bytes.begin(), pending_.bytes.size());
        } else {
          request_failed(now);
        }
      }
      return;
  }
}

}  // namespace nbvscout::sick
