// HeartbeatConsumer: CiA 301's heartbeat consumer for one producer node.
//
// The producer sends its NMT state every `period`; the consumer declares it
// lost when no heartbeat has come for `loss_periods` periods. It starts
// unarmed (kWaiting: a node that has not spoken yet is not lost) and arms on
// the first heartbeat. A loss is latched as an event, counted once per loss,
// and cleared by the next heartbeat (kAlive again). Time is an argument
// (nanoseconds, monotonic).
//
// Memory: 40 bytes. Complexity: O(1) per call.
#pragma once

#include <cstdint>

#include "onboard/canopen/nmt.hpp"

namespace nbvscout::canopen {

class HeartbeatConsumer {
 public:
  enum class State : std::uint8_t { kWaiting, kAlive, kLost };

  void configure(std::int64_t period_ns, std::uint32_t loss_periods) noexcept {
    timeout_ns_ = period_ns * static_cast<std::int64_t>(loss_periods);
    state_ = State::kWaiting;
  }
  void disarm() noexcept { state_ = State::kWaiting; }

  void on_heartbeat(NmtState s, std::int64_t now_ns) noexcept {
    last_ns_ = now_ns;
    nmt_ = s;
    ++received_;
    state_ = State::kAlive;
  }

  // Returns true exactly once per loss, on the call that detects it.
  [[nodiscard]] bool check(std::int64_t now_ns) noexcept {
    if (state_ != State::kAlive || now_ns - last_ns_ <= timeout_ns_) return false;
    state_ = State::kLost;
    ++losses_;
    return true;
  }

  [[nodiscard]] State state() const noexcept { return state_; }
  [[nodiscard]] NmtState nmt_state() const noexcept { return nmt_; }
  [[nodiscard]] std::uint64_t losses() const noexcept { return losses_; }
  [[nodiscard]] std::uint64_t received() const noexcept { return received_; }
  [[nodiscard]] std::int64_t last_ns() const noexcept { return last_ns_; }

 private:
  std::int64_t timeout_ns_ = 0;
  std::int64_t last_ns_ = 0;
  std::uint64_t losses_ = 0;
  std::uint64_t received_ = 0;
  NmtState nmt_ = NmtState::kBootUp;
  State state_ = State::kWaiting;
};

}  // namespace nbvscout::canopen
