#include "sim/drive_emulator/emulated_drive.hpp"

#include <algorithm>
#include <cmath>

#include "onboard/canopen/cia402.hpp"
#include "onboard/canopen/cob_id.hpp"
#include "onboard/canopen/pdo.hpp"

namespace nbvscout::drive_emulator {

namespace co = canopen;
namespace cia402 = canopen::cia402;

EmulatedDrive::EmulatedDrive(const EmulatedDriveOptions& options)
    : rng_(options.seed), noise_sigma_(options.encoder_noise_counts), node_(options.node_id) {}

void EmulatedDrive::emit(const core::CanFrame& f, Frames& out) const {
  if (!silent_) out.push_back(f);
}

void EmulatedDrive::reset_communication(std::int64_t now_ns, Frames& out) {
  heartbeat_ms_ = 0;
  consumer_heartbeat_ = 0;
  master_heartbeat_ns_ = -1;
  tpdo1_type_ = 255;
  tpdo2_type_ = 255;
  nmt_ = co::NmtState::kPreOperational;
  next_heartbeat_ns_ = now_ns;
  emit(co::encode_heartbeat(node_, co::NmtState::kBootUp), out);
}

void EmulatedDrive::power_on(std::int64_t now_ns, Frames& out) {
  device_.power_on();
  mode_ = 0;
  target_velocity_ = 0;
  velocity_ = 0.0;
  reset_communication(now_ns, out);
}

std::int32_t EmulatedDrive::reported_position() {
  const double noisy = position_ + (noise_sigma_ > 0.0 ? noise_sigma_ * noise_(rng_) : 0.0);
  const auto wide = static_cast<std::int64_t>(std::llround(noisy));
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(static_cast<std::uint64_t>(wide)));
}

void EmulatedDrive::inject_fault(std::uint16_t error_code, Frames& out) {
  error_code_ = error_code;
  device_.raise_fault();
  core::CanFrame emcy;
  emcy.id = co::cob_id(co::kEmcyBase, node_);
  emcy.len = 8;
  emcy.data[0] = static_cast<std::uint8_t>(error_code & 0xFFU);
  emcy.data[1] = static_cast<std::uint8_t>(error_code >> 8U);
  emcy.data[2] = 0x01;  // error register: generic error
  emit(emcy, out);
}

void EmulatedDrive::advance(double dt) {
  const cia402::State s = device_.state();
  const double v0 = velocity_;
  const auto ramp = [&](double target, double rate) {
    const double step = rate * dt;
    velocity_ += std::clamp(target - velocity_, -step, step);
  };
  if (s == cia402::State::kOperationEnabled) {
    const bool driving = mode_ == cia402::kProfileVelocityMode && nmt_ == co::NmtState::kOperational;
    const double target = driving ? static_cast<double>(target_velocity_) : 0.0;
    const bool speeding_up = std::fabs(target) > std::fabs(velocity_) && target * velocity_ >= 0.0;
    ramp(target, speeding_up ? profile_accel_ : profile_decel_);
  } else if (s == cia402::State::kQuickStopActive || s == cia402::State::kFaultReactionActive) {
    ramp(0.0, quick_stop_decel_);
    if (velocity_ == 0.0) device_.fault_reaction_done();
  } else {
    velocity_ = 0.0;  // power stage off
  }
  position_ += 0.5 * (v0 + velocity_) * dt;
}

void EmulatedDrive::poll(std::int64_t now_ns, Frames& out) {
  const std::int64_t consumer_ns = static_cast<std::int64_t>(consumer_heartbeat_ & 0xFFFFU) * 1'000'000;
  if (consumer_ns > 0 && master_heartbeat_ns_ >= 0 && now_ns - master_heartbeat_ns_ > consumer_ns) {
    master_heartbeat_ns_ = -1;  // re-armed by the next heartbeat
    ++master_heartbeat_losses_;
    if (device_.state() == cia402::State::kOperationEnabled || device_.state() == cia402::State::kQuickStopActive) {
      inject_fault(0x8130, out);  // heartbeat error
    }
  }
  if (heartbeat_ms_ == 0 || nmt_ == co::NmtState::kBootUp) return;
  if (now_ns < next_heartbeat_ns_) return;
  emit(co::encode_heartbeat(node_, nmt_), out);
  const std::int64_t period = static_cast<std::int64_t>(heartbeat_ms_) * 1'000'000;
  next_heartbeat_ns_ += period;
  if (next_heartbeat_ns_ <= now_ns) next_heartbeat_ns_ = now_ns + period;
}

void EmulatedDrive::on_frame(const core::CanFrame& f, std::int64_t now_ns, Frames& out) {
  if (const auto nmt = co::decode_nmt(f)) {
    if (nmt->node != 0 && nmt->node != node_) return;
    switch (nmt->command) {
      case co::NmtCommand::kStart:
        nmt_ = co::NmtState::kOperational;
        return;
      case co::NmtCommand::kStop:
        nmt_ = co::NmtState::kStopped;
        return;
      case co::NmtCommand::kEnterPreOperational:
        nmt_ = co::NmtState::kPreOperational;
        return;
      case co::NmtCommand::kResetNode:
        power_on(now_ns, out);
        return;
      case co::NmtCommand::kResetCommunication:
        reset_communication(now_ns, out);
        return;
    }
    return;
  }
  if (consumer_heartbeat_ != 0 && co::decode_heartbeat(f, static_cast<std::uint8_t>(consumer_heartbeat_ >> 16U))) {
    master_heartbeat_ns_ = now_ns;
    return;
  }
  if (co::is_sync(f)) {
    if (nmt_ != co::NmtState::kOperational) return;
    if (tpdo1_type_ >= 1 && tpdo1_type_ <= 240) {
      emit(co::encode_tpdo1(node_, {device_.statusword(), reported_position()}), out);
    }
    if (tpdo2_type_ >= 1 && tpdo2_type_ <= 240) {
      emit(co::encode_tpdo2(node_, {static_cast<std::int32_t>(std::lround(velocity_))}), out);
    }
    return;
  }
  if (const auto rpdo = co::decode_rpdo1(f, node_)) {
    if (nmt_ != co::NmtState::kOperational) return;
    if ((rpdo->controlword & 0x86U) == 0x02U && quick_stop_ns_ < 0) quick_stop_ns_ = now_ns;
    device_.on_controlword(rpdo->controlword);
    target_velocity_ = rpdo->target_velocity;
    return;
  }
  if (const auto sdo = co::decode_sdo_request(f, node_)) {
    if (nmt_ == co::NmtState::kStopped || nmt_ == co::NmtState::kBootUp) return;
    handle_sdo(*sdo, out);
  }
}

void EmulatedDrive::handle_sdo(const co::SdoRequest& r, Frames& out) {
  const co::SdoAddress a = r.address;
  const auto abort = [&](std::uint32_t code) { emit(co::encode_sdo_abort(node_, a, code), out); };
  if (r.kind == co::SdoRequest::Kind::kUnsupported) {
    abort(co::sdo_abort::kCommandInvalid);
    return;
  }
  struct Object {
    std::uint8_t size;
    bool writable;
    std::uint32_t value;
  };
  const auto sw = static_cast<std::uint32_t>(device_.statusword());
  const auto pos = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::llround(position_)));
  const auto vel = static_cast<std::uint32_t>(static_cast<std::int32_t>(std::lround(velocity_)));
  Object o{};
  bool known = true;
  switch (a.index) {
    case cia402::object::kDeviceType: o = {4, false, 0x00020192}; break;  // CiA 402, servo
    case cia402::object::kErrorRegister: o = {1, false, error_code_ != 0 ? 1U : 0U}; break;
    case cia402::object::kProducerHeartbeat: o = {2, true, heartbeat_ms_}; break;
    case cia402::object::kConsumerHeartbeat: o = {4, true, consumer_heartbeat_}; break;
    case cia402::object::kTpdo1Communication: o = {1, true, tpdo1_type_}; break;
    case cia402::object::kTpdo2Communication: o = {1, true, tpdo2_type_}; break;
    case cia402::object::kControlword: o = {2, true, 0}; break;
    case cia402::object::kStatusword: o = {2, false, sw}; break;
    case cia402::object::kModesOfOperation: o = {1, true, static_cast<std::uint8_t>(mode_)}; break;
    case cia402::object::kModesOfOperationDisplay: o = {1, false, static_cast<std::uint8_t>(mode_)}; break;
    case cia402::object::kPositionActual: o = {4, false, pos}; break;
    case cia402::object::kVelocityActual: o = {4, false, vel}; break;
    case cia402::object::kProfileAcceleration: o = {4, true, profile_accel_}; break;
    case cia402::object::kProfileDeceleration: o = {4, true, profile_decel_}; break;
    case cia402::object::kQuickStopDeceleration: o = {4, true, quick_stop_decel_}; break;
    case cia402::object::kTargetVelocity: o = {4, true, static_cast<std::uint32_t>(target_velocity_)}; break;
    default: known = false; break;
  }
  if (!known) {
    abort(co::sdo_abort::kNoObject);
    return;
  }
  const std::uint8_t wanted_sub = (a.index == cia402::object::kTpdo1Communication ||
                                   a.index == cia402::object::kTpdo2Communication)
                                      ? 2
                                  : a.index == cia402::object::kConsumerHeartbeat ? 1
                                                                                  : 0;
  if (a.subindex != wanted_sub) {
    abort(co::sdo_abort::kNoSubindex);
    return;
  }
  if (r.kind == co::SdoRequest::Kind::kUpload) {
    emit(co::encode_sdo_upload_reply(node_, a, o.value, o.size), out);
    return;
  }
  if (!o.writable) {
    abort(co::sdo_abort::kReadOnly);
    return;
  }
  if (r.size != 0 && r.size != o.size) {
    abort(co::sdo_abort::kLengthMismatch);
    return;
  }
  const std::uint32_t v = r.value;
  switch (a.index) {
    case cia402::object::kProducerHeartbeat:
      heartbeat_ms_ = static_cast<std::uint16_t>(v);
      break;
    case cia402::object::kConsumerHeartbeat:
      consumer_heartbeat_ = v;
      master_heartbeat_ns_ = -1;
      break;
    case cia402::object::kTpdo1Communication:
    case cia402::object::kTpdo2Communication: {
      const auto type = static_cast<std::uint8_t>(v);
      if (type == 0 || (type > 240 && type < 254)) {
        abort(co::sdo_abort::kValueRange);
        return;
      }
      (a.index == cia402::object::kTpdo1Communication ? tpdo1_type_ : tpdo2_type_) = type;
      break;
    }
    case cia402::object::kControlword:
      device_.on_controlword(static_cast<std::uint16_t>(v));
      break;
    case cia402::object::kModesOfOperation: {
      const auto m = static_cast<std::int8_t>(static_cast<std::uint8_t>(v));
      if (m != 0 && m != cia402::kProfileVelocityMode) {
        abort(co::sdo_abort::kValueRange);  // this drive only has profile velocity mode
        return;
      }
      mode_ = m;
      break;
    }
    case cia402::object::kProfileAcceleration:
    case cia402::object::kProfileDeceleration:
    case cia402::object::kQuickStopDeceleration:
      if (v == 0) {
        abort(co::sdo_abort::kValueRange);
        return;
      }
      (a.index == cia402::object::kProfileAcceleration   ? profile_accel_
       : a.index == cia402::object::kProfileDeceleration ? profile_decel_
                                                         : quick_stop_decel_) = v;
      break;
    case cia402::object::kTargetVelocity:
      target_velocity_ = static_cast<std::int32_t>(v);
      break;
    default:
      break;
  }
  emit(co::encode_sdo_download_reply(node_, a), out);
}

}  // namespace nbvscout::drive_emulator
