// Figures of the base control loop:
//   BM_ControllerCycle  CPU time of one period of the BaseController (read the
//                       drives' 6 frames, update, write), in simulated time.
//   BM_Loop50Hz         the real 50 Hz loop (clock_nanosleep to absolute
//                       deadlines) against the drive emulator on its own thread
//                       over the virtual CAN bus while driving: period
//                       jitter p50/p99/max (microseconds) and CAN frames per second.
// Run: build/release/bench/nbvscout_bench_base
#include <benchmark/benchmark.h>
#include <poll.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "hal/can/virtual_can_bus.hpp"
#include "onboard/base/base_loop.hpp"
#include "sim/drive_emulator/emulator_node.hpp"

namespace {

using namespace nbvscout;

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void BM_ControllerCycle(benchmark::State& state) {
  const base::BaseConfig config;
  drive_emulator::DriveEmulatorOptions options;
  options.base = config;
  drive_emulator::DriveEmulator emulator(options);
  base::BaseController controller;
  if (controller.configure(config) != base::ConfigError::kOk) {
    state.SkipWithError("configure failed");
    return;
  }
  std::vector<core::CanFrame> to_master;
  std::int64_t now = 0;
  emulator.power_on(now, to_master);
  controller.start(now);
  const auto cycle = [&](bool timed) {
    for (const auto& f : to_master) controller.read(f, now);
    to_master.clear();
    (void)controller.command_velocity({0.2, 0.3}, now);
    controller.update(now);
    base::TxQueue out;
    controller.write(out);
    benchmark::DoNotOptimize(out);
    if (timed) state.PauseTiming();
    for (const auto& f : out) emulator.on_frame(f, now, to_master);
    now += controller.period_ns();
    emulator.advance(now, to_master);
    if (timed) state.ResumeTiming();
  };
  for (int i = 0; i < 200; ++i) cycle(false);  // bring-up, enable
  if (controller.status().state != base::BaseState::kMoving) {
    state.SkipWithError("base not moving after bring-up");
    return;
  }
  for (auto _ : state) cycle(true);
}
BENCHMARK(BM_ControllerCycle);

void BM_Loop50Hz(benchmark::State& state) {
  const base::BaseConfig config;
  const std::string name = "bench-" + std::to_string(::getpid());
  hal::can::VirtualCanBus master_bus;
  hal::can::VirtualCanBus drive_bus;
  if (master_bus.open(name, {}) != hal::can::VirtualCanBus::OpenStatus::kOk ||
      drive_bus.open(name, {}) != hal::can::VirtualCanBus::OpenStatus::kOk) {
    state.SkipWithError("virtual bus");
    return;
  }
  drive_emulator::DriveEmulatorOptions options;
  options.base = config;
  drive_emulator::DriveEmulator emulator(options);
  drive_emulator::EmulatorNode node(drive_bus, emulator);
  std::mutex mutex;
  std::atomic<bool> stop{false};
  node.power_on(monotonic_ns());
  std::thread drives([&] {
    while (!stop) {
      pollfd p{drive_bus.poll_fd(), POLLIN, 0};
      (void)::poll(&p, 1, 1);
      const std::lock_guard<std::mutex> lock(mutex);
      node.pump(monotonic_ns());
    }
  });
  base::BaseController controller;
  (void)controller.configure(config);
  base::BaseLoop loop(master_bus, controller);
  const std::int64_t period = controller.period_ns();
  std::int64_t next = monotonic_ns();
  controller.start(next);
  const auto wait = [&] {
    next += period;
    timespec ts{static_cast<time_t>(next / 1'000'000'000), static_cast<long>(next % 1'000'000'000)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
    }
  };
  for (int i = 0; i < 150 && controller.status().state != base::BaseState::kReady; ++i) {
    wait();
    loop.tick(monotonic_ns());
  }
  std::vector<double> deviation_us;
  std::uint64_t frames = 0;
  double seconds = 0.0;
  for (auto _ : state) {
    const std::uint64_t f0 = loop.counters().rx_frames + loop.counters().tx_frames;
    const std::int64_t t0 = monotonic_ns();
    std::int64_t last = 0;
    for (int i = 0; i < 250; ++i) {  // 5 s
      (void)controller.command_velocity({0.2, 0.5}, monotonic_ns());
      wait();
      const std::int64_t now = monotonic_ns();
      if (last != 0) deviation_us.push_back(std::fabs(static_cast<double>(now - last - period)) * 1e-3);
      last = now;
      loop.tick(now);
    }
    const std::int64_t t1 = monotonic_ns();
    state.SetIterationTime(static_cast<double>(t1 - t0) * 1e-9);
    frames += loop.counters().rx_frames + loop.counters().tx_frames - f0;
    seconds += static_cast<double>(t1 - t0) * 1e-9;
  }
  stop = true;
  drives.join();
  std::sort(deviation_us.begin(), deviation_us.end());
  const auto at = [&](double q) {
    return deviation_us[static_cast<std::size_t>(q * static_cast<double>(deviation_us.size() - 1))];
  };
  state.counters["jitter_p50_us"] = at(0.5);
  state.counters["jitter_p99_us"] = at(0.99);
  state.counters["jitter_max_us"] = deviation_us.back();
  state.counters["can_frames_per_s"] = static_cast<double>(frames) / seconds;
  state.counters["moving"] = controller.status().state == base::BaseState::kMoving ? 1.0 : 0.0;
}
BENCHMARK(BM_Loop50Hz)->UseManualTime()->Iterations(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
