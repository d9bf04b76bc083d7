// After initialisation the onboard loop allocates nothing. This binary
// replaces malloc, calloc, realloc and the aligned allocators (and operator
// new, which uses them) and counts every call made on the loop's thread
// while the real loop runs for seconds against the real LMS emulator on a
// pty, the drive emulator on the virtual CAN bus and the base's end of the
// link over loopback TCP, through commands of every kind, an LMS output-mode
// change (serial writes) and a link cut and reconnect (each logged, and the
// lines written to stderr by the loop). The threads of the rig allocate
// freely; they are not counted.
//
// Exempt, as hal/serial/serial_port.hpp and onboard_loop.hpp say: reopening
// a serial device that vanished (LibSerial allocates its object and the
// path string). This test does not unplug the LMS.
//
// Under AddressSanitizer (which owns malloc) only operator new is counted.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include "onboard/app/onboard_loop.hpp"
#include "tests/onboard/app/onboard_rig.hpp"

namespace {
thread_local bool t_counting = false;
std::atomic<std::uint64_t> g_allocations{0};
void note() noexcept {
  if (t_counting) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

#if defined(__SANITIZE_ADDRESS__)
#define NBV_COUNT_IN_NEW 1
#else
#define NBV_COUNT_IN_NEW 0
extern "C" {
void* __libc_malloc(std::size_t);
void* __libc_calloc(std::size_t, std::size_t);
void* __libc_realloc(void*, std::size_t);
void* __libc_memalign(std::size_t, std::size_t);
void __libc_free(void*);

void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
void* calloc(std::size_t a, std::size_t b) {
  note();
  return __libc_calloc(a, b);
}
void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
void* memalign(std::size_t alignment, std::size_t n) {
  note();
  return __libc_memalign(alignment, n);
}
void* aligned_alloc(std::size_t alignment, std::size_t n) {
  note();
  return __libc_memalign(alignment, n);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t n) {
  note();
  void* p = __libc_memalign(alignment, n);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}
void free(void* p) { __libc_free(p); }
}
#endif

void* operator new(std::size_t n) {
  if (NBV_COUNT_IN_NEW) note();
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace nbvscout::onboard_test {
namespace {

TEST(OnboardAllocations, NoneAfterInitialisation) {
  {
    g_allocations = 0;
    t_counting = true;
    void* volatile a = std::malloc(24);
    int* volatile b = new int(3);
    t_counting = false;
    std::free(a);
    delete b;
    ASSERT_EQ(g_allocations.load(), NBV_COUNT_IN_NEW ? 1U : 2U) << "the counters must see allocations";
  }
  OnboardRig rig;
  std::string error;
  ASSERT_TRUE(rig.start({}, error)) << error;
  const auto config = app::load_robot_config(rig.config_path(), error);
  ASSERT_TRUE(config) << error;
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
                                 loop->base().status().state == base::BaseState::kReady &&
                                 rig.link_base.model_count() >= 10;
                        },
                        25.0));

  // The commands the base sends during the counted window, at these times (s).
  struct Timed {
    double at;
    link::Command command;
    bool cut_link = false;
  };
  const auto make = [](link::CommandKind k, auto&& set) {
    link::Command c;
    c.kind = k;
    set(c);
    return c;
  };
  const auto none = [](link::Command&) {};
  std::vector<Timed> plan{
      {0.3, make(link::CommandKind::kRotate, [](link::Command& c) { c.angle_rad = 0.3; c.rate_rad_s = 0.8; })},
      {1.2, make(link::CommandKind::kWaypointPath, [](link::Command& c) {
         c.waypoint_count = 1;
         c.waypoints[0] = link::Waypoint{0.05, 0.0, 0.2};
       })},
      {2.0, link::Command{}, true},
      {3.5, make(link::CommandKind::kSetSpeedMode, [](link::Command& c) { c.scans_per_s = 5; })},
      {4.0, make(link::CommandKind::kSetAveraging, [](link::Command& c) { c.averaging = 3; })},
      {5.0, make(link::CommandKind::kSetAveraging, [](link::Command& c) { c.averaging = 1; })},
      {5.2, make(link::CommandKind::kSetContinuous, [](link::Command& c) { c.continuous = true; })},
      {5.4, make(link::CommandKind::kSetBatch, [](link::Command& c) { c.batch = 20; })},
      {5.6, make(link::CommandKind::kRequestRawScan, none)},
      {6.0, make(link::CommandKind::kView360, [](link::Command& c) { c.rate_rad_s = 0.8; })},
      {7.5, make(link::CommandKind::kStop, none)},
  };
  const std::uint64_t models_before = loop->counters().models_submitted;
  const std::uint64_t connects_before = loop->link_client().counters().connects;
  const double theta_before = loop->base().status().pose.theta;
  const std::uint64_t log_lines_before = loop->log().added();
  bool mean_seen = false;
  bool turned = false;

  g_allocations = 0;
  const auto t0 = std::chrono::steady_clock::now();
  std::size_t next = 0;
  t_counting = true;
  for (;;) {
    step();
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t_counting = false;  // the rig's bookkeeping below is not the loop's
    if (next < plan.size() && t >= plan[next].at) {
      if (plan[next].cut_link) {
        rig.link_base.abort_connections();
      } else {
        rig.link_base.send(plan[next].command);
      }
      ++next;
    }
    mean_seen = mean_seen || loop->sick_driver().session().output_mode().mean_of == 3;
    turned = turned || std::abs(loop->base().status().pose.theta - theta_before) > 0.2;
    t_counting = true;
    if (t > 8.5) break;
  }
  t_counting = false;
  const std::uint64_t allocations = g_allocations.load();
  EXPECT_EQ(allocations, 0U) << "allocations on the loop's thread after initialisation";
  // The window did real work.
  EXPECT_GT(loop->counters().models_submitted - models_before, 100U);
  EXPECT_EQ(loop->counters().commands, plan.size() - 1);
  EXPECT_GE(loop->link_client().counters().connects, connects_before + 1) << "the link came back after the cut";
  EXPECT_GE(loop->log().added() - log_lines_before, 2U) << "the cut and the reconnect were logged (HealthLog)";
  EXPECT_TRUE(loop->log().empty()) << "and written out by the status task";
  EXPECT_TRUE(mean_seen) << "the LMS switched to mean values (serial writes)";
  EXPECT_TRUE(turned);
  EXPECT_GE(rig.link_base.raw_scans(), 1U);
  EXPECT_GE(loop->view().counters().started, 1U);
  std::printf("[ onboard ] %llu allocations on the loop thread in 8.5 s; %llu models, %llu CAN frames sent\n",
              static_cast<unsigned long long>(allocations),
              static_cast<unsigned long long>(loop->counters().models_submitted - models_before),
              static_cast<unsigned long long>(loop->counters().can_tx_frames));
}

}  // namespace
}  // namespace nbvscout::onboard_test
