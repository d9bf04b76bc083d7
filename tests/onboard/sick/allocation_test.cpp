// After initialisation the driver + sensor server path (read, frame, decode,
// serve, fit) allocates nothing: operator new is replaced in this binary and
// counted while the real link streams from the emulator over a real pty.
#include <gtest/gtest.h>

#include "tests/support/heap_counter.hpp"
#include "tests/onboard/sick/hil_link.hpp"

namespace nbvscout::hil {
namespace {

TEST(SickLinkAllocations, NoneWhileStreamingAndFitting) {
  {
    const std::uint64_t before = test::heap_allocations();
    void* p = ::operator new(16);
    ::operator delete(p);
    ASSERT_EQ(test::heap_allocations(), before + 1) << "the counter must see allocations";
  }
  Link link;
  std::string error;
  ASSERT_TRUE(link.start({}, 50, error)) << error;
  ASSERT_TRUE(link.run_until([&] { return link.sink->scans >= 10; }, 20.0));
  const std::uint64_t scans = link.sink->scans;
  std::uint64_t seen = 0;
  std::uint64_t fitted = 0;
  const std::uint64_t before = test::heap_allocations();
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
  const std::uint64_t allocations = test::heap_allocations() - before;
  EXPECT_EQ(allocations, 0U);
  EXPECT_GT(link.sink->scans - scans, 50U);
  EXPECT_GT(fitted, 40U);
}

}  // namespace
}  // namespace nbvscout::hil
