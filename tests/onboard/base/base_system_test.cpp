// The onboard base controller against the drive emulator over a real bus, in
// real time: the controller's 50 Hz loop on this thread (clock_nanosleep to
// absolute deadlines), the emulator on its own thread and its own bus
// endpoint, polling at 1 kHz. Built twice: against SocketCAN on vcan0 (run in
// the canvm VM) and against the virtual bus (run on the host, label unit).
// Prints the figures: loop period jitter, frames per second, stop latency.
#include <gtest/gtest.h>
#include <linux/can/error.h>
#include <poll.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "hal/can/socket_can_bus.hpp"
#include "hal/can/virtual_can_bus.hpp"
#include "onboard/base/base_loop.hpp"
#include "sim/drive_emulator/emulator_node.hpp"

namespace nbvscout::test {
namespace {

std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

void sleep_until(std::int64_t t) {
  timespec ts{static_cast<time_t>(t / 1'000'000'000), static_cast<long>(t % 1'000'000'000)};
  while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
  }
}

#ifdef NBVSCOUT_SYSTEM_TEST_SOCKETCAN
// Without CAN in the kernel (any machine but the canvm VM) there is nothing to test.
constexpr bool kSkipWhenUnavailable = true;
std::string bus_name() {
  const char* env = std::getenv("NBVSCOUT_CAN_INTERFACE");
  return env != nullptr ? env : "vcan0";
}
std::unique_ptr<hal::can::CanBus> open_bus(std::string& why) {
  auto bus = std::make_unique<hal::can::SocketCanBus>();
  const auto s = bus->open(bus_name(), {});
  if (s != hal::can::SocketCanBus::OpenStatus::kOk) {
    why = std::string("SocketCAN on ") + bus_name() + ": " + hal::can::describe(s);
    return nullptr;
  }
  return bus;
}
#else
// The virtual bus always exists: failing to open it is a failure, not a skip.
constexpr bool kSkipWhenUnavailable = false;
std::string bus_name() {
  const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
  return "sys-" + std::to_string(::getpid()) + "-" + std::to_string(std::hash<std::string>{}(test) % 1000000);
}
std::unique_ptr<hal::can::CanBus> open_bus(std::string& why) {
  auto bus = std::make_unique<hal::can::VirtualCanBus>();
  const auto s = bus->open(bus_name(), {});
  if (s != hal::can::VirtualCanBus::OpenStatus::kOk) {
    why = hal::can::describe(s);
    return nullptr;
  }
  return bus;
}
#endif

std::string describe(const base::BaseStatus& s) {
  return "state " + std::to_string(static_cast<int>(s.state)) + ", halt reason " +
         std::to_string(static_cast<int>(s.halt_reason)) + ", heartbeat losses " +
         std::to_string(s.safety.heartbeat_losses) + ", drive faults " + std::to_string(s.safety.drive_faults) +
         ", no-data " + std::to_string(s.safety.nodata_events) + ", timeouts " +
         std::to_string(s.safety.command_timeouts) + ", tx dropped " + std::to_string(s.protocol.tx_dropped);
}

// The emulator on its own thread; every access from the test goes through `mutex`.
class EmulatorThread {
 public:
  EmulatorThread(hal::can::CanBus& bus, const base::BaseConfig& config) : emulator_(options(config)), node_(bus, emulator_) {
    node_.power_on(monotonic_ns());
    thread_ = std::thread([this, &bus] {
      while (!stop_) {
        pollfd p{bus.poll_fd(), POLLIN, 0};
        (void)::poll(&p, 1, 1);
        const std::lock_guard<std::mutex> lock(mutex);
        node_.pump(monotonic_ns());
      }
    });
  }
  ~EmulatorThread() {
    stop_ = true;
    thread_.join();
  }
  drive_emulator::DriveEmulator& emulator() { return emulator_; }
  drive_emulator::EmulatorNode& node() { return node_; }
  std::mutex mutex;

 private:
  static drive_emulator::DriveEmulatorOptions options(const base::BaseConfig& config) {
    drive_emulator::DriveEmulatorOptions o;
    o.base = config;
    return o;
  }
  drive_emulator::DriveEmulator emulator_;
  drive_emulator::EmulatorNode node_;
  std::atomic<bool> stop_{false};
  std::thread thread_;
};

class BaseSystem : public ::testing::Test {
 protected:
  void SetUp() override {
    // The square is about odometry, not deadlines: under an emulated CPU on a
    // shared machine a stalled period must not trip a watchdog there. The
    // heartbeat test keeps the shipped timing.
    const std::string test = ::testing::UnitTest::GetInstance()->current_test_info()->name();
    if (test.find("Square") != std::string::npos) {
      config_.heartbeat_period_s = 0.05;
      config_.master_heartbeat_timeout_s = 0.5;
      config_.nodata_periods = 25;
    }
    std::string why;
    master_bus_ = open_bus(why);
    if (!master_bus_) {
      if (kSkipWhenUnavailable && std::getenv("NBVSCOUT_REQUIRE_CAN") == nullptr) GTEST_SKIP() << why;
      FAIL() << why;
    }
    drive_bus_ = open_bus(why);
    ASSERT_NE(drive_bus_, nullptr) << why;
    emulator_ = std::make_unique<EmulatorThread>(*drive_bus_, config_);
    ASSERT_EQ(controller_.configure(config_), base::ConfigError::kOk);
    loop_ = std::make_unique<base::BaseLoop>(*master_bus_, controller_);
    next_ = monotonic_ns();
    controller_.start(next_);
  }

  // One loop period: wait for the deadline, tick, record the period.
  void tick() {
    next_ += controller_.period_ns();
    sleep_until(next_);
    const std::int64_t now = monotonic_ns();
    if (last_wake_ != 0) periods_.push_back(now - last_wake_);
    last_wake_ = now;
    loop_->tick(now);
  }
  template <typename Each, typename Done>
  bool run(double seconds, Each each, Done done) {
    const std::int64_t end = monotonic_ns() + static_cast<std::int64_t>(seconds * 1e9);
    while (monotonic_ns() < end) {
      each();
      tick();
      if (done()) return true;
    }
    return false;
  }
  bool bring_up() {
    return run(5.0, [] {}, [&] { return controller_.status().state == base::BaseState::kReady; });
  }
  void print_jitter(const char* what) {
    if (periods_.size() < 10) return;
    std::vector<double> dev;
    for (const std::int64_t p : periods_) dev.push_back(std::fabs(static_cast<double>(p - controller_.period_ns())) * 1e-6);
    std::sort(dev.begin(), dev.end());
    const auto at = [&](double q) { return dev[static_cast<std::size_t>(q * static_cast<double>(dev.size() - 1))]; };
    std::printf("[figure] %s: %zu loop periods at %.0f Hz, |period - %.0f ms| p50 %.3f ms, p99 %.3f ms, max %.3f ms\n",
                what, periods_.size(), config_.loop_rate_hz, static_cast<double>(controller_.period_ns()) * 1e-6,
                at(0.5), at(0.99), dev.back());
  }

  // The longest loop period seen (0 before two wake-ups).
  [[nodiscard]] std::int64_t max_period_ns() const {
    return periods_.empty() ? 0 : *std::max_element(periods_.begin(), periods_.end());
  }

  base::BaseConfig config_{};
  std::unique_ptr<hal::can::CanBus> master_bus_;
  std::unique_ptr<hal::can::CanBus> drive_bus_;
  std::unique_ptr<EmulatorThread> emulator_;
  base::BaseController controller_;
  std::unique_ptr<base::BaseLoop> loop_;
  std::vector<std::int64_t> periods_;
  std::int64_t next_ = 0;
  std::int64_t last_wake_ = 0;
};

TEST_F(BaseSystem, OneMetreSquareOdometryWithinTwoCentimetresOfGroundTruth) {
  ASSERT_TRUE(bring_up()) << "drives not ready";
  const std::int64_t t0 = monotonic_ns();
  const std::uint64_t frames0 = loop_->counters().rx_frames + loop_->counters().tx_frames;
  const std::vector<base::Waypoint> path{{1, 0}, {1, 1}, {0, 1}, {0, 0}};
  ASSERT_EQ(controller_.command_path(path, 0.0, monotonic_ns()), base::BaseController::CommandResult::kAccepted);
  const bool done = run(
      60.0, [&] { controller_.keep_alive(monotonic_ns()); },
      [&] {
        return controller_.status().state == base::BaseState::kReady && !controller_.follower().active();
      });
  ASSERT_TRUE(done) << "square not finished: " << describe(controller_.status()) << ", longest period "
                    << static_cast<double>(*std::max_element(periods_.begin(), periods_.end())) * 1e-6 << " ms";
  run(0.5, [] {}, [] { return false; });
  const double seconds = static_cast<double>(monotonic_ns() - t0) * 1e-9;
  const std::uint64_t frames = loop_->counters().rx_frames + loop_->counters().tx_frames - frames0;

  core::Pose2 truth;
  {
    const std::lock_guard<std::mutex> lock(emulator_->mutex);
    truth = emulator_->emulator().ground_truth();
  }
  const core::Pose2 odom = controller_.status().pose;
  std::printf("[figure] square on %s: %.1f s, odometry - truth = (%.4f, %.4f) m, %.4f rad; truth (%.3f, %.3f)\n",
              bus_name().c_str(), seconds, odom.x - truth.x, odom.y - truth.y, odom.theta - truth.theta, truth.x,
              truth.y);
  std::printf("[figure] CAN frames on the bus: %.0f frames/s (%llu in %.1f s)\n", static_cast<double>(frames) / seconds,
              static_cast<unsigned long long>(frames), seconds);
  print_jitter("square");
  EXPECT_NEAR(odom.x, truth.x, 0.02);
  EXPECT_NEAR(odom.y, truth.y, 0.02);
  EXPECT_NEAR(truth.x, 0.0, 0.05);
  EXPECT_NEAR(truth.y, 0.0, 0.05);
  const base::BaseStatus& s = controller_.status();
  EXPECT_EQ(s.safety.heartbeat_losses, 0U);
  EXPECT_EQ(s.safety.command_timeouts, 0U);
  EXPECT_EQ(s.safety.nodata_events, 0U);
  EXPECT_EQ(s.protocol.tx_dropped, 0U);
}

TEST_F(BaseSystem, QuickStopWithin100msOfAHeartbeatLoss) {
  ASSERT_TRUE(bring_up()) << "drives not ready";
  run(1.0, [&] { (void)controller_.command_velocity({0.3, 0.0}, monotonic_ns()); }, [] { return false; });
  ASSERT_EQ(controller_.status().state, base::BaseState::kMoving);
  std::int64_t silent_at = 0;
  {
    const std::lock_guard<std::mutex> lock(emulator_->mutex);
    auto& e = emulator_->emulator();
    e.drive(drive_emulator::DriveEmulator::Side::kLeft).arm_quick_stop_watch();
    e.drive(drive_emulator::DriveEmulator::Side::kRight).arm_quick_stop_watch();
    e.drive(drive_emulator::DriveEmulator::Side::kRight).set_silent(true);
    silent_at = monotonic_ns();
  }
  run(0.5, [&] { (void)controller_.command_velocity({0.3, 0.0}, monotonic_ns()); }, [] { return false; });
  std::int64_t left_stop = -1;
  std::int64_t right_stop = -1;
  double v = 1.0;
  {
    const std::lock_guard<std::mutex> lock(emulator_->mutex);
    auto& e = emulator_->emulator();
    left_stop = e.drive(drive_emulator::DriveEmulator::Side::kLeft).quick_stop_ns();
    right_stop = e.drive(drive_emulator::DriveEmulator::Side::kRight).quick_stop_ns();
    v = e.ground_truth_twist().v;
  }
  ASSERT_GE(left_stop, 0) << "left drive never got a quick stop";
  ASSERT_GE(right_stop, 0) << "right drive never got a quick stop";
  const double left_ms = static_cast<double>(left_stop - silent_at) * 1e-6;
  const double right_ms = static_cast<double>(right_stop - silent_at) * 1e-6;
  std::printf("[figure] heartbeat loss to quick stop: left %.1f ms, right %.1f ms (limit 100 ms)\n", left_ms, right_ms);
  print_jitter("heartbeat loss");
  EXPECT_LE(left_ms, 100.0);
  EXPECT_LE(right_ms, 100.0);
  // One silent drive is one loss. A loop that itself stalled longer than the
  // loss window (heartbeat_loss_periods heartbeat periods; the canvm VM's
  // emulated CPUs stalled 100 ms once) also sees the other drive's heartbeat
  // late: then more losses are right, and the stall is named. The exact count
  // on simulated time is controller_sim_test's.
  const double window_ms = config_.heartbeat_period_s * config_.heartbeat_loss_periods * 1e3;
  const double stall_ms = static_cast<double>(max_period_ns()) * 1e-6;
  if (stall_ms <= window_ms) {
    EXPECT_EQ(controller_.status().safety.heartbeat_losses, 1U);
  } else {
    EXPECT_GE(controller_.status().safety.heartbeat_losses, 1U);
    std::printf("[figure] the loop stalled %.1f ms, longer than the %.0f ms loss window: %llu losses counted\n", stall_ms,
                window_ms, static_cast<unsigned long long>(controller_.status().safety.heartbeat_losses));
  }
  EXPECT_EQ(controller_.status().state, base::BaseState::kHalted);
  EXPECT_NEAR(v, 0.0, 1e-9) << "the robot is standing 400 ms after the stop";
}

TEST_F(BaseSystem, BusOffReportedByTheControllerStopsUntilRestartAndANewCommand) {
  ASSERT_TRUE(bring_up()) << "drives not ready";
  run(0.6, [&] { (void)controller_.command_velocity({0.2, 0.0}, monotonic_ns()); }, [] { return false; });
  ASSERT_EQ(controller_.status().state, base::BaseState::kMoving);
  // A third endpoint stands in for the CAN controller's error reports (on
  // SocketCAN these are real error frames through the kernel's error filter).
  std::string why;
  auto controller_reports = open_bus(why);
  ASSERT_NE(controller_reports, nullptr) << why;
  core::CanFrame bus_off;
  bus_off.flags = core::CanFrame::kError;
  bus_off.id = CAN_ERR_BUSOFF;
  bus_off.len = CAN_ERR_DLC;
  ASSERT_EQ(controller_reports->send(bus_off), hal::can::SendStatus::kOk);
  run(0.3, [&] { (void)controller_.command_velocity({0.2, 0.0}, monotonic_ns()); }, [] { return false; });
  EXPECT_EQ(controller_.status().state, base::BaseState::kBusOff);
  EXPECT_EQ(controller_.status().safety.bus_offs, 1U);
  EXPECT_EQ(master_bus_->state(), hal::can::BusState::kBusOff);

  core::CanFrame restarted = bus_off;
  restarted.id = CAN_ERR_RESTARTED;
  ASSERT_EQ(controller_reports->send(restarted), hal::can::SendStatus::kOk);
  run(0.5, [&] { controller_.keep_alive(monotonic_ns()); }, [] { return false; });
  EXPECT_EQ(controller_.status().state, base::BaseState::kHalted);
  EXPECT_EQ(controller_.status().halt_reason, base::HaltReason::kBusOff);
  run(1.0, [&] { (void)controller_.command_velocity({0.2, 0.0}, monotonic_ns()); },
      [&] { return controller_.status().state == base::BaseState::kMoving; });
  EXPECT_EQ(controller_.status().state, base::BaseState::kMoving);
  EXPECT_EQ(master_bus_->counters().restarts, 1U);
}

}  // namespace
}  // namespace nbvscout::test
