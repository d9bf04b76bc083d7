#include "onboard/app/health_log.hpp"

#include <cstdio>
#include <cstring>
#include <span>

namespace nbvscout::app {

namespace {

// A fixed description of errno `e` (no locale, no allocation).
const char* error_text(int e) noexcept {
  const char* d = e != 0 ? ::strerrordesc_np(e) : nullptr;
  return d != nullptr ? d : "unknown error";
}

const char* halt_text(base::HaltReason r) noexcept {
  switch (r) {
    case base::HaltReason::kHeartbeatLoss:
      return "a drive's heartbeat was lost";
    case base::HaltReason::kDriveFault:
      return "a drive reported a fault";
    case base::HaltReason::kBusOff:
      return "the CAN bus went bus-off";
    case base::HaltReason::kNoData:
      return "no process data from the drives";
    case base::HaltReason::kNone:
      break;
  }
  return "safety stop";
}

template <std::size_t N>
void copy_name(std::array<char, N>& out, std::string_view in) noexcept {
  const std::size_t n = in.size() < N - 1 ? in.size() : N - 1;
  std::memcpy(out.data(), in.data(), n);
  out[n] = '\0';
}

}  // namespace

void HealthLog::configure(std::string_view server, std::string_view device, const Settings& settings) noexcept {
  copy_name(server_, server);
  copy_name(device_, device);
  settings_ = settings;
}

// --- link --------------------------------------------------------------------

void HealthLog::on_link(const link::LinkClient& client, const link::LinkClientDriver& driver, EventLog& log) noexcept {
  using State = link::LinkClient::State;
  const link::LinkClient::Counters& c = client.counters();
  const link::LinkClientDriver::Counters& d = driver.counters();
  const link::LinkClient::Counters& was = link_seen_;
  const bool up = client.state() == State::kConnected;
  const bool was_up = link_reported_ == LinkReason::kUp;
  LinkReason r = LinkReason::kNone;
  if (up) {
    r = LinkReason::kUp;
  } else if (c.handshake_failures != was.handshake_failures) {
    r = LinkReason::kBadBaseTag;
  } else if (was_up && c.rx_timeouts != was.rx_timeouts) {
    r = LinkReason::kRxTimeout;
  } else if (c.connect_timeouts != was.connect_timeouts) {
    r = was_up || link_state_ == State::kHandshaking ? LinkReason::kHandshakeTimeout : LinkReason::kConnectTimeout;
  } else if (d.connect_failures != driver_seen_.connect_failures) {
    r = LinkReason::kConnectFailed;
  } else if (c.protocol_errors != was.protocol_errors || c.rejected_bad_header != was.rejected_bad_header ||
             c.rejected_bad_payload != was.rejected_bad_payload) {
    r = was_up ? LinkReason::kLost : LinkReason::kProtocol;
  } else if (d.read_errors != driver_seen_.read_errors || d.write_errors != driver_seen_.write_errors) {
    r = was_up ? LinkReason::kLost : LinkReason::kClosedInHandshake;
  } else if (was_up && c.connection_losses != was.connection_losses) {
    r = LinkReason::kLost;
  }
  if (r != LinkReason::kNone && r != link_reported_) log_link(r, client, driver, log);
  link_state_ = client.state();
  link_seen_ = c;
  driver_seen_ = d;
}

void HealthLog::log_link(LinkReason r, const link::LinkClient& client, const link::LinkClientDriver& driver,
                         EventLog& log) noexcept {
  link_reported_ = r;
  const char* base = server_.data();
  switch (r) {
    case LinkReason::kUp:
      log.add("nbvscout-onboard: link: authenticated with the base at %s (session %llu)", base,
              static_cast<unsigned long long>(client.counters().connects));
      return;
    case LinkReason::kConnectFailed:
      log.add("nbvscout-onboard: link: cannot connect to the base at %s: %s; retrying", base,
              error_text(driver.last_error()));
      return;
    case LinkReason::kConnectTimeout:
      log.add("nbvscout-onboard: link: cannot connect to the base at %s: no answer within %.1f s "
              "(link.connect_timeout_s); retrying",
              base, settings_.connect_timeout_s);
      return;
    case LinkReason::kHandshakeTimeout:
      log.add("nbvscout-onboard: link: refused: the base at %s sent no Hello within %.1f s "
              "(link.handshake_timeout_s); retrying",
              base, settings_.handshake_timeout_s);
      return;
    case LinkReason::kClosedInHandshake:
      log.add("nbvscout-onboard: link: refused: the base at %s closed the connection before authenticating: it "
              "did not accept this robot's Hello (most likely a wrong key: the two ends' link.key_file differ; the "
              "base logs why); retrying",
              base);
      return;
    case LinkReason::kBadBaseTag:
      log.add("nbvscout-onboard: link: refused: the tag check of the base's Hello failed: the two ends have "
              "different keys (link.key_file); retrying");
      return;
    case LinkReason::kProtocol: {
      const std::string_view why = client.last_rejection();
      log.add("nbvscout-onboard: link: refused by the protocol check: %.*s; retrying", static_cast<int>(why.size()),
              why.data());
      return;
    }
    case LinkReason::kRxTimeout:
      log.add("nbvscout-onboard: link: lost: no authenticated frame from the base for %.1f s "
              "(link.rx_timeout_s); reconnecting",
              settings_.rx_timeout_s);
      return;
    case LinkReason::kLost:
      log.add("nbvscout-onboard: link: lost: the connection to the base closed; reconnecting");
      return;
    case LinkReason::kNone:
      return;
  }
}

// --- LMS ---------------------------------------------------------------------

// The 0x32 list the last start-up read, when it is the first or differs
// from the one logged before; ahead of the refusal it may explain.
void HealthLog::log_errors(const sick::LmsSession& s, EventLog& log) noexcept {
  error_lists_seen_ = s.counters().error_lists;
  const std::span<const sick::LmsError> errors = s.errors();
  bool same = errors_logged_ && s.error_count() == error_count_;
  for (std::size_t i = 0; same && i < errors.size(); ++i) {
    same = errors[i].type == errors_[i].type && errors[i].number == errors_[i].number;
  }
  if (same) return;
  errors_logged_ = true;
  error_count_ = s.error_count();
  for (std::size_t i = 0; i < errors.size(); ++i) errors_[i] = errors[i];
  if (errors.empty()) {
    log.add("nbvscout-onboard: LMS: error list (0x32) of %s: none", device_.data());
    return;
  }
  // "0xTT/0xNN " per error: at most kMaxLoggedErrors * 10 characters.
  std::array<char, sick::LmsSession::kMaxLoggedErrors * 10 + 1> text{};
  std::size_t at = 0;
  for (const sick::LmsError& e : errors) {
    const int n = std::snprintf(text.data() + at, text.size() - at, " 0x%02X/0x%02X", static_cast<unsigned>(e.type),
                                static_cast<unsigned>(e.number));
    if (n <= 0 || static_cast<std::size_t>(n) >= text.size() - at) break;
    at += static_cast<std::size_t>(n);
  }
  const std::size_t more = s.error_count() - errors.size();
  log.add("nbvscout-onboard: LMS: error list (0x32) of %s: %zu error(s), type/number:%s%s", device_.data(),
          s.error_count(), text.data(), more > 0 ? " (and more, not kept)" : "");
}

void HealthLog::on_sensor(const sick::LmsDriver& driver, EventLog& log) noexcept {
  using sick::LinkState;
  const sick::LmsSession& s = driver.session();
  const sick::LmsDriver::Counters& c = driver.counters();
  if (s.counters().error_lists != error_lists_seen_) log_errors(s, log);
  SensorReason r = SensorReason::kNone;
  switch (s.state()) {
    case LinkState::kStreaming:
      r = SensorReason::kStreaming;
      break;
    case LinkState::kNoData:
      r = s.streaming() ? SensorReason::kNoData : SensorReason::kNoAnswer;
      break;
    case LinkState::kFault:
      r = SensorReason::kFault;
      break;
    case LinkState::kReconnecting:
      if (c.port_losses != sensor_seen_.port_losses) {
        r = SensorReason::kVanished;
      } else if (c.open_failures != sensor_seen_.open_failures && sensor_reported_ != SensorReason::kVanished) {
        r = SensorReason::kCannotOpen;
      }
      break;
    default:
      break;  // on the way through the start-up sequence
  }
  sensor_seen_ = c;
  if (r == SensorReason::kNone || r == sensor_reported_) return;
  sensor_reported_ = r;
  const char* dev = device_.data();
  switch (r) {
    case SensorReason::kStreaming:
      log.add("nbvscout-onboard: LMS: streaming on %s at %u baud", dev, static_cast<unsigned>(s.baud()));
      return;
    case SensorReason::kCannotOpen:
      log.add("nbvscout-onboard: LMS: cannot open %s (missing, or not a tty; sick.device); retrying every %.2f s",
              dev, settings_.reopen_interval_s);
      return;
    case SensorReason::kVanished:
      log.add("nbvscout-onboard: LMS: lost: %s vanished (hang-up: cable, power or emulator gone); reopening every "
              "%.2f s",
              dev, settings_.reopen_interval_s);
      return;
    case SensorReason::kNoAnswer:
      log.add("nbvscout-onboard: LMS: no answer on %s at any probed rate (sick.probe_bauds); retrying", dev);
      return;
    case SensorReason::kNoData:
      log.add("nbvscout-onboard: LMS: lost: no scan telegram for %.0f scan periods (sick.nodata_periods); "
              "restarting if it stays silent",
              settings_.nodata_periods);
      return;
    case SensorReason::kFault:
      log.add("nbvscout-onboard: LMS: fault: %s; retrying in %.0f s", sick::describe(s.refusal()),
              settings_.fault_retry_s);
      return;
    case SensorReason::kNone:
      return;
  }
}

// --- drives ------------------------------------------------------------------

void HealthLog::on_drives(const base::BaseStatus& b, EventLog& log) noexcept {
  using base::BaseState;
  DrivesReason r = DrivesReason::kNone;
  switch (b.state) {
    case BaseState::kReady:
    case BaseState::kEnabling:
    case BaseState::kMoving:
    case BaseState::kStopping:
      r = DrivesReason::kUp;
      break;
    case BaseState::kFault:
      r = DrivesReason::kBringUpFailed;
      break;
    case BaseState::kHalted:
      r = DrivesReason::kHalted;
      break;
    case BaseState::kBusOff:
      r = DrivesReason::kBusOff;
      break;
    case BaseState::kNoData:
      r = DrivesReason::kNoData;
      break;
    case BaseState::kReconnecting:
      r = DrivesReason::kReconnecting;
      break;
    case BaseState::kUnconfigured:
    case BaseState::kBringUp:
      break;
  }
  if (r == DrivesReason::kNone || (r == drives_reported_ && (r != DrivesReason::kHalted || b.halt_reason == halt_reported_))) {
    return;
  }
  drives_reported_ = r;
  halt_reported_ = b.halt_reason;
  switch (r) {
    case DrivesReason::kUp:
      log.add("nbvscout-onboard: drives: operational (nodes %u and %u)", static_cast<unsigned>(b.left.node_id),
              static_cast<unsigned>(b.right.node_id));
      return;
    case DrivesReason::kBringUpFailed:
      log.add("nbvscout-onboard: drives: fault: bring-up failed, node %u %s, node %u %s (SDO time-outs %llu, "
              "aborts %llu, boot retries %llu: a drive missing or unpowered, or the CAN bus down); restart the "
              "program",
              static_cast<unsigned>(b.left.node_id), b.left.operational ? "operational" : "not answering",
              static_cast<unsigned>(b.right.node_id), b.right.operational ? "operational" : "not answering",
              static_cast<unsigned long long>(b.protocol.sdo_timeouts),
              static_cast<unsigned long long>(b.protocol.sdo_aborts),
              static_cast<unsigned long long>(b.protocol.boot_retries));
      return;
    case DrivesReason::kHalted:
      log.add("nbvscout-onboard: drives: halted: %s; a new motion command re-enables them once the cause is gone",
              halt_text(b.halt_reason));
      return;
    case DrivesReason::kBusOff:
      log.add("nbvscout-onboard: drives: stopped: the CAN bus went bus-off");
      return;
    case DrivesReason::kNoData:
      log.add("nbvscout-onboard: drives: stopping: no process data from the drives");
      return;
    case DrivesReason::kReconnecting:
      log.add("nbvscout-onboard: drives: CAN bus back; waiting for both drives' heartbeats");
      return;
    case DrivesReason::kNone:
      return;
  }
}

}  // namespace nbvscout::app
