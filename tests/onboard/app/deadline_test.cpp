// Deadline timing (label deadline), with the figures printed:
//   1. every scan of the four CARMEN logs (../shared/data/carmen) goes
//      through the Sick sensor server's real-time fit within the 32 ms scan
//      period; the worst case per log is printed;
//   2. the onboard loop (OnboardLoop, pinned to CPU 0, SCHED_FIFO when
//      permitted, as robot.yaml asks on the robot) under a CPU hog on the
//      other core, with the LMS emulator streaming a real log at 500 kbaud
//      and the drive emulator program on the virtual CAN bus: every 50 Hz
//      control cycle starts and ends before the next one is released (20 ms),
//      so no SYNC, RPDO or master heartbeat is missed (the drives stop after
//      100 ms without one); p99.9 and the worst start latency are printed,
//      and the cycles that end later than the 5 ms budget of schedule.hpp
//      (overruns, which the robot reports in its Status) stay under 1 %.
// Only the requirement is asserted (32 ms, 20 ms), never the 5 ms budget of
// one cycle: a shared or virtual machine can stall a whole process for
// several milliseconds (7.1 ms once on a 2-core CI machine, every task at
// once, SCHED_FIFO applied), which a robot's own PC does not. The measured
// figures are far below the requirement. SCHED_FIFO when it is allowed.
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <thread>

#include "hal/os/monotonic_clock.hpp"
#include "onboard/app/onboard_loop.hpp"
#include "onboard/runtime/latency_histogram.hpp"
#include "onboard/runtime/schedule.hpp"
#include "onboard/sensor_server/sick_sensor_server.hpp"
#include "offboard/carmen/carmen_log.hpp"
#include "tests/onboard/app/onboard_rig.hpp"

namespace nbvscout::onboard_test {
namespace {

constexpr std::int64_t kScanPeriodNs = 32'000'000;

// SCHED_FIFO for the calling thread while it lives, if the kernel allows it.
class FifoScope {
 public:
  explicit FifoScope(int priority) {
    sched_param p{};
    p.sched_priority = priority;
    ok_ = ::pthread_setschedparam(::pthread_self(), SCHED_FIFO, &p) == 0;
  }
  ~FifoScope() {
    sched_param p{};
    (void)::pthread_setschedparam(::pthread_self(), SCHED_OTHER, &p);
  }
  [[nodiscard]] bool ok() const { return ok_; }

 private:
  bool ok_ = false;
};

TEST(Deadline, EveryCarmenScanIsFittedWithinTheScanPeriod) {
  const std::filesystem::path dir = std::filesystem::path(NBVSCOUT_DATA_DIR) / "carmen";
  const char* logs[] = {"intel-corrected.log.gz", "aces-corrected.log.gz", "csail-corrected.log.gz",
                        "freiburg-079-corrected.log.gz"};
  int fitted_logs = 0;
  for (const char* name : logs) {
    const auto path = dir / name;
    if (!std::filesystem::exists(path)) {
      std::printf("[ deadline ] %s: not under %s, skipped\n", name, dir.c_str());
      continue;
    }
    std::string error;
    const auto log = carmen::read_log(path, error);
    ASSERT_TRUE(log) << error;
    auto server = std::make_unique<sensor_server::SickSensorServer>(sensor_server::ServerConfig{});
    ASSERT_EQ(server->set_continuous(), sensor_server::ServerStatus::kOk);
    auto scan = std::make_unique<sick::LmsScan>();
    auto histogram = std::make_unique<runtime::LatencyHistogram>();
    std::size_t worst_index = 0;
    std::uint64_t served_before = server->counters().served;
    const FifoScope fifo(40);
    for (std::size_t i = 0; i < log->scans.size(); ++i) {
      if (!carmen::to_scan(log->scans[i], carmen::BearingConvention::kStartAtMinus90, carmen::kDefaultMaxValidRange,
                           scan->scan)) {
        continue;
      }
      scan->header.count = scan->scan.count;
      scan->header.averaged_scans = 1;
      scan->stamp_ns = static_cast<std::int64_t>(log->scans[i].timestamp * 1e9);
      const std::int64_t t0 = hal::os::now_ns();
      server->on_scan(*scan);
      const std::int64_t dt = hal::os::now_ns() - t0;
      if (dt > histogram->max_ns()) worst_index = i;
      histogram->add(dt);
    }
    const std::uint64_t served = server->counters().served - served_before;
    EXPECT_EQ(served, histogram->count()) << "every scan was fitted";
    std::printf("[ deadline ] fit %-30s %6llu scans  p50 %7.1f us  p99.9 %7.1f us  worst %7.1f us (scan %zu)%s\n",
                name, static_cast<unsigned long long>(histogram->count()),
                static_cast<double>(histogram->quantile_ns(0.5)) * 1e-3,
                static_cast<double>(histogram->quantile_ns(0.999)) * 1e-3,
                static_cast<double>(histogram->max_ns()) * 1e-3, worst_index, fifo.ok() ? "  [SCHED_FIFO]" : "");
    EXPECT_LT(histogram->max_ns(), kScanPeriodNs) << name << ": a scan took longer than the 32 ms scan period";
    EXPECT_GT(histogram->count(), 100U);
    ++fitted_logs;
  }
  if (fitted_logs == 0) GTEST_SKIP() << "no CARMEN logs under " << dir;
}

TEST(Deadline, ControlCyclesEndBeforeTheNextReleaseUnderLoad) {
  if (std::thread::hardware_concurrency() < 2) GTEST_SKIP() << "needs two CPUs: one for the loop, one for the hog";
  const std::filesystem::path log = std::filesystem::path(NBVSCOUT_DATA_DIR) / "carmen" / "csail-corrected.log.gz";
  RigOptions o;
  if (std::filesystem::exists(log)) {
    o.lms_args = {"--carmen", log.string()};  // real scans to fit (361 beams)
  }
  o.drives_in_process = false;  // the nbvscout-drive-emulator program on the bus
  o.sched_fifo = true;
  o.cpu = 0;
  OnboardRig rig;
  std::string error;
  ASSERT_TRUE(rig.start(o, error)) << error;
  const auto config = app::load_robot_config(rig.config_path(), error);
  ASSERT_TRUE(config) << error;
  cpu_set_t all;
  ASSERT_EQ(::sched_getaffinity(0, sizeof(all), &all), 0);
  auto loop = std::make_unique<app::OnboardLoop>(*config);
  hal::os::RealtimeOutcome rt;
  ASSERT_TRUE(loop->configure(error) && loop->activate({false}, rt, error)) << error;
  const auto step = [&] {
    loop->read();
    loop->update();
    loop->write();
  };
  ASSERT_TRUE(run_until(step,
                        [&] {
                          return loop->sick_driver().session().streaming() &&
                                 loop->sick_driver().session().baud() == 500000 &&
                                 loop->base().status().state == base::BaseState::kReady &&
                                 loop->link_client().state() == link::LinkClient::State::kConnected;
                        },
                        25.0));

  // The hog: a thread that never sleeps, on the other CPU.
  std::atomic<bool> hogging{true};
  std::thread hog([&] {
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(1, &one);
    (void)::sched_setaffinity(0, sizeof(one), &one);
    sched_param p{};
    (void)::pthread_setschedparam(::pthread_self(), SCHED_OTHER, &p);
    volatile std::uint64_t spin = 0;
    while (hogging.load(std::memory_order_relaxed)) spin = spin + 1;
  });
  run_until(step, [] { return false; }, 1.0);
  loop->reset_stats();
  const std::uint64_t scans_before = loop->sick_driver().session().counters().scans;
  const std::uint64_t frames_before = loop->counters().can_rx_frames;
  const double seconds = 20.0;
  run_until(step, [] { return false; }, seconds);
  hogging = false;
  hog.join();

  const runtime::TaskStats& control = loop->stats(runtime::Task::kBaseControl);
  const runtime::TaskStats& fit = loop->stats(runtime::Task::kFit);
  const double scans_per_s = static_cast<double>(loop->sick_driver().session().counters().scans - scans_before) / seconds;
  const double frames_per_s = static_cast<double>(loop->counters().can_rx_frames - frames_before) / seconds;
  std::printf("[ deadline ] loop on CPU 0 (%s, affinity %s), hog on CPU 1, %.1f scans/s at %u baud, %.0f CAN frames/s in\n",
              rt.sched_fifo == hal::os::RealtimeResult::kApplied ? "SCHED_FIFO 50" : "SCHED_OTHER: FIFO refused",
              hal::os::describe(rt.affinity), scans_per_s, loop->sick_driver().session().baud(), frames_per_s);
  std::printf("[ deadline ] base control: %llu cycles, start latency p99.9 %.1f us, worst %.1f us (budget %u us); "
              "run p99.9 %.1f us, worst %.1f us; overruns %llu, skipped releases %llu\n",
              static_cast<unsigned long long>(control.runs),
              static_cast<double>(control.latency.quantile_ns(0.999)) * 1e-3,
              static_cast<double>(control.worst_latency_ns) * 1e-3, runtime::spec(runtime::Task::kBaseControl).budget_us,
              static_cast<double>(control.run_time.quantile_ns(0.999)) * 1e-3,
              static_cast<double>(control.worst_run_ns) * 1e-3, static_cast<unsigned long long>(control.overruns),
              static_cast<unsigned long long>(control.skipped_releases));
  std::printf("[ deadline ] fit in the loop: %llu scans, run p99.9 %.1f us, worst %.1f us; scans dropped %llu\n",
              static_cast<unsigned long long>(fit.runs), static_cast<double>(fit.run_time.quantile_ns(0.999)) * 1e-3,
              static_cast<double>(fit.worst_run_ns) * 1e-3, static_cast<unsigned long long>(loop->scans_dropped()));

  for (const runtime::TaskSpec& s : runtime::kSchedule) {
    const runtime::TaskStats& t = loop->stats(s.task);
    std::printf("[ deadline ]   %-13.*s runs %6llu  overruns %3llu  latency p99.9 %8.1f us  max %8.1f us  run p99.9 %7.1f us  max %7.1f us\n",
                static_cast<int>(s.name.size()), s.name.data(), static_cast<unsigned long long>(t.runs),
                static_cast<unsigned long long>(t.overruns), static_cast<double>(t.latency.quantile_ns(0.999)) * 1e-3,
                static_cast<double>(t.worst_latency_ns) * 1e-3, static_cast<double>(t.run_time.quantile_ns(0.999)) * 1e-3,
                static_cast<double>(t.worst_run_ns) * 1e-3);
  }

  // The requirement: every cycle of the 50 Hz control ends before the next
  // release, and late cycles (past the 5 ms budget) are rare and counted.
  const std::int64_t period_ns = static_cast<std::int64_t>(runtime::spec(runtime::Task::kBaseControl).period_us) * 1000;
  EXPECT_GE(control.runs, static_cast<std::uint64_t>(seconds * 50 * 0.98));
  EXPECT_EQ(control.skipped_releases, 0U);
  EXPECT_LT(control.worst_latency_ns + control.worst_run_ns, period_ns);
  EXPECT_LE(control.overruns * 100, control.runs) << "more than 1 % of the cycles ended past their 5 ms budget";
  EXPECT_GT(scans_per_s, 20.0) << "the LMS streamed";
  EXPECT_GT(frames_per_s, 100.0) << "the drives were on the bus";

  sched_param p{};
  (void)::pthread_setschedparam(::pthread_self(), SCHED_OTHER, &p);
  (void)::sched_setaffinity(0, sizeof(all), &all);
}

}  // namespace
}  // namespace nbvscout::onboard_test
