// After initialisation the driver + sensor server path (read, frame, decode,
// serve, fit) allocates nothing: operator new is replaced in this binary and
// counted while the real link streams from the emulator over a real pty.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "tests/sick_link/hil_link.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<std::uint64_t> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n == 0 ? 1 : n)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }

namespace nbvscout::hil {
namespace {

TEST(SickLinkAllocations, NoneWhileStreamingAndFitting) {
  {
    const std::uint64_t before = g_allocations.load();
    g_counting = true;
    void* p = ::operator new(16);
    g_counting = false;
    ::operator delete(p);
    ASSERT_EQ(g_allocations.load(), before + 1) << "the counter must see allocations";
  }
  Link link;
  std::string error;
  ASSERT_TRUE(link.start({}, 50, error)) << error;
  ASSERT_TRUE(link.run_until([&] { return link.sink->scans >= 10; }, 20.0));
  const std::uint64_t scans = link.sink->scans;
  std::uint64_t seen = 0;
  std::uint64_t fitted = 0;
  g_allocations = 0;
  g_counting = true;
  for (int mode = 0; mode < 2; ++mode) {
    if (mode == 1) (void)link.server->set_rate(30);
    const double end = Link::now_s() + 1.0;
    while (Link::now_s() < end) {
      link.step();
      if (const auto* s = link.server->latest_after(seen)) {
        seen = s->sequence;
        fitted += s->fit.polylines.empty() ? 0 : 1;
      }
    }
  }
  g_counting = false;
  const std::uint64_t allocations = g_allocations.load();
  EXPECT_EQ(allocations, 0U);
  EXPECT_GT(link.sink->scans - scans, 50U);
  EXPECT_GT(fitted, 40U);
}

}  // namespace
}  // namespace nbvscout::hil
