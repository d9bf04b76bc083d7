#include "onboard/base/drive_channel.hpp"

namespace nbvscout::base {

namespace cia402 = canopen::cia402;

void DriveChannel::configure(const DriveSetup& setup) noexcept {
  setup_ = setup;
  sdo_.configure(setup.node_id, setup.sdo_timeout_ns);
  heartbeat_.configure(static_cast<std::int64_t>(setup.heartbeat_ms) * 1'000'000, setup.heartbeat_loss_periods);
  writes_ = {{
      {{cia402::object::kModesOfOperation, 0}, static_cast<std::uint8_t>(cia402::kProfileVelocityMode), 1},
      {{cia402::object::kConsumerHeartbeat, 1},
       (static_cast<std::uint32_t>(setup.master_node_id) << 16U) | setup.master_heartbeat_timeout_ms, 4},
      {{cia402::object::kProducerHeartbeat, 0}, setup.heartbeat_ms, 2},
      {{cia402::object::kTpdo1Communication, 2}, 1, 1},
      {{cia402::object::kTpdo2Communication, 2}, 1, 1},
      {{cia402::object::kProfileAcceleration, 0}, setup.profile_accel_counts, 4},
      {{cia402::object::kProfileDeceleration, 0}, setup.profile_accel_counts, 4},
      {{cia402::object::kQuickStopDeceleration, 0}, setup.quick_stop_decel_counts, 4},
  }};
  write_count_ = setup.master_heartbeat_timeout_ms > 0 ? writes_.size() : writes_.size() - 1;
  if (setup.master_heartbeat_timeout_ms == 0) {
    for (std::size_t i = 1; i + 1 < writes_.size(); ++i) writes_[i] = writes_[i + 1];
  }
  phase_ = Phase::kOff;
  counters_ = {};
}

void DriveChannel::send_nmt(canopen::NmtCommand c, std::int64_t now_ns, TxQueue& out) noexcept {
  if (!out.push_back(canopen::encode_nmt(c, setup_.node_id))) ++counters_.bad_frames;
  phase_started_ns_ = now_ns;
}

void DriveChannel::send_sdo(std::int64_t now_ns, TxQueue& out) noexcept {
  sdo_.reset();
  const SdoWrite& w = writes_[next_write_];
  const auto frame = sdo_.start_download(w.address, w.value, w.size, now_ns);
  if (frame && !out.push_back(*frame)) ++counters_.bad_frames;
}

void DriveChannel::start(std::int64_t now_ns, TxQueue& out) noexcept {
  attempts_ = 0;
  booted_ = false;
  operational_heartbeat_ = false;
  heartbeat_.disarm();
  phase_ = Phase::kResetting;
  send_nmt(canopen::NmtCommand::kResetCommunication, now_ns, out);
}

bool DriveChannel::on_frame(const core::CanFrame& f, std::int64_t now_ns) noexcept {
  if (!f.is_standard_data() || canopen::node_of(f.id) != setup_.node_id) return false;
  const std::uint32_t function = canopen::function_of(f.id);
  switch (function) {
    case canopen::kHeartbeatBase: {
      const auto state = canopen::decode_heartbeat(f, setup_.node_id);
      if (!state) {
        ++counters_.bad_frames;
        return true;
      }
      if (*state == canopen::NmtState::kBootUp) {
        // A boot-up read in the same period as the reset command predates it.
        if (phase_ == Phase::kResetting && now_ns > phase_started_ns_) {
          booted_ = true;
        } else if (phase_ == Phase::kConfiguring || phase_ == Phase::kStarting || phase_ == Phase::kOperational) {
          // A boot-up during bring-up is a late answer to our reset (or a
          // power-on); while operational it means the drive reset itself.
          if (phase_ == Phase::kOperational) ++counters_.unexpected_boots;
          heartbeat_.disarm();
          sdo_.reset();
          next_write_ = 0;
          attempts_ = 0;
          phase_ = Phase::kConfiguring;
        }
        return true;
      }
      operational_heartbeat_ = *state == canopen::NmtState::kOperational;
      heartbeat_.on_heartbeat(*state, now_ns);
      return true;
    }
    case canopen::kTpdo1Base:
      if (const auto p = canopen::decode_tpdo1(f, setup_.node_id)) {
        statusword_ = p->statusword;
        position_ = p->position;
        last_tpdo_ns_ = now_ns;
        ++counters_.tpdo1;
      } else {
        ++counters_.bad_frames;
      }
      return true;
    case canopen::kTpdo2Base:
      if (const auto p = canopen::decode_tpdo2(f, setup_.node_id)) {
        velocity_ = p->velocity;
        ++counters_.tpdo2;
      } else {
        ++counters_.bad_frames;
      }
      return true;
    case canopen::kSdoTxBase:
      (void)sdo_.on_frame(f);
      return true;
    case canopen::kEmcyBase:
      ++counters_.emergencies;
      if (f.len >= 2) emergency_code_ = static_cast<std::uint16_t>(f.data[0] | (f.data[1] << 8U));
      return true;
    default:
      return false;  // RPDOs / SDO requests of this node are the master's own traffic
  }
}

void DriveChannel::update(std::int64_t now_ns, TxQueue& out) noexcept {
  switch (phase_) {
    case Phase::kOff:
    case Phase::kFailed:
    case Phase::kOperational:
      return;
    case Phase::kResetting:
      if (booted_) {
        phase_ = Phase::kConfiguring;
        next_write_ = 0;
        attempts_ = 0;
        send_sdo(now_ns, out);
        return;
      }
      if (now_ns - phase_started_ns_ > setup_.boot_timeout_ns) {
        ++counters_.boot_retries;
        if (++attempts_ > setup_.boot_retries) {
          phase_ = Phase::kFailed;
          return;
        }
        send_nmt(canopen::NmtCommand::kResetCommunication, now_ns, out);
      }
      return;
    case Phase::kConfiguring:
      switch (sdo_.poll(now_ns)) {
        case canopen::SdoClient::State::kIdle:
          send_sdo(now_ns, out);
          return;
        case canopen::SdoClient::State::kPending:
          return;
        case canopen::SdoClient::State::kDone:
          attempts_ = 0;
          if (++next_write_ < write_count_) {
            send_sdo(now_ns, out);
          } else {
            phase_ = Phase::kStarting;
            operational_heartbeat_ = false;
            send_nmt(canopen::NmtCommand::kStart, now_ns, out);
          }
          return;
        case canopen::SdoClient::State::kAborted:
          ++counters_.sdo_aborts;
          abort_code_ = sdo_.value();
          phase_ = Phase::kFailed;
          return;
        case canopen::SdoClient::State::kTimedOut:
          ++counters_.sdo_timeouts;
          if (++attempts_ > setup_.sdo_retries) {
            phase_ = Phase::kFailed;
            return;
          }
          send_sdo(now_ns, out);
          return;
      }
      return;
    case Phase::kStarting:
      if (operational_heartbeat_) {
        phase_ = Phase::kOperational;
        return;
      }
      if (now_ns - phase_started_ns_ > setup_.boot_timeout_ns) {
        ++counters_.boot_retries;
        if (++attempts_ > setup_.boot_retries) {
          phase_ = Phase::kFailed;
          return;
        }
        send_nmt(canopen::NmtCommand::kStart, now_ns, out);
      }
      return;
  }
}

}  // namespace nbvscout::base
