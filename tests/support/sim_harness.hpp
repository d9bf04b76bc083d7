// The base controller against the drive emulator in simulated time, with no
// bus in between: the controller's frames reach the drives at once, the
// drives' frames reach the controller at its next period (as they would wait
// in a socket). Bus-off is simulated by dropping every frame both ways.
#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include "onboard/base/base_controller.hpp"
#include "sim/drive_emulator/drive_emulator.hpp"

namespace nbvscout::test {

class SimHarness {
 public:
  static constexpr std::int64_t kMs = 1'000'000;

  explicit SimHarness(const base::BaseConfig& config, drive_emulator::DriveEmulatorOptions options = {})
      : config_(config), emulator_((options.base = config, options)) {}

  void start() {
    emulator_.power_on(now_, to_master_);
    ASSERT_EQ(controller_.configure(config_), base::ConfigError::kOk);
    controller_.start(now_);
  }

  // Runs until `seconds` of simulated time have passed or `stop()` says so;
  // `each_tick` runs before every controller period. Returns the time run.
  double run(double seconds, const std::function<void()>& each_tick = {},
             const std::function<bool()>& stop = {}) {
    const std::int64_t end = now_ + static_cast<std::int64_t>(seconds * 1e9);
    const std::int64_t t0 = now_;
    while (now_ < end) {
      if (now_ >= next_tick_) {
        if (each_tick) each_tick();
        tick();
        next_tick_ += controller_.period_ns();
        if (stop && stop()) break;
      }
      now_ += kMs;
      emulator_.advance(now_, to_master_);
    }
    return static_cast<double>(now_ - t0) * 1e-9;
  }

  void set_bus_off(bool off) { bus_off_ = off; }
  [[nodiscard]] std::int64_t now() const { return now_; }
  base::BaseController& controller() { return controller_; }
  drive_emulator::DriveEmulator& emulator() { return emulator_; }
  [[nodiscard]] std::uint64_t frames() const { return frames_; }
  [[nodiscard]] const base::BaseStatus& status() const { return controller_.status(); }
  void inject(const core::CanFrame& f) { to_master_.push_back(f); }

 private:
  void tick() {
    if (bus_off_) to_master_.clear();
    for (const core::CanFrame& f : to_master_) controller_.read(f, now_);
    frames_ += to_master_.size();
    to_master_.clear();
    controller_.set_bus_health(bus_off_ ? base::BusHealth::kBusOff : base::BusHealth::kOk);
    controller_.update(now_);
    base::TxQueue out;
    controller_.write(out);
    if (bus_off_) return;
    frames_ += out.size();
    for (const core::CanFrame& f : out) emulator_.on_frame(f, now_, to_master_);
  }

  base::BaseConfig config_;
  drive_emulator::DriveEmulator emulator_;
  base::BaseController controller_;
  std::vector<core::CanFrame> to_master_;
  std::int64_t now_ = 0;
  std::int64_t next_tick_ = 0;
  std::uint64_t frames_ = 0;
  bool bus_off_ = false;
};

}  // namespace nbvscout::test
