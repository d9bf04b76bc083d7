// SegmentGrid's ordered cell walk (the planner's settings: 1 mm padding)
// against a brute-force scan of all segments.
#include <gtest/gtest.h>

#include <cstddef>
#include <random>
#include <set>
#include <vector>

#include "core/vec2.hpp"
#include "offboard/layout/segment_grid.hpp"

namespace nbvscout::layout {
namespace {

bool crosses(core::Vec2 a, core::Vec2 b, core::Vec2 c, core::Vec2 d) {
  const auto orient = [](core::Vec2 p, core::Vec2 q, core::Vec2 r) { return cross(q - p, r - p); };
  return orient(a, b, c) * orient(a, b, d) <= 0.0 && orient(c, d, a) * orient(c, d, b) <= 0.0;
}

TEST(SegmentGridWalk, WalkVisitsCellsInOrderAndStopsWhenDone) {
  // Three unit-length vertical walls at x = 0.5, 2.5, 4.5 along y in [0, 1]; cells 1 m.
  const std::vector<core::Vec2> a{{4.5, 0.0}, {0.5, 0.0}, {2.5, 0.0}};
  const std::vector<core::Vec2> b{{4.5, 1.0}, {0.5, 1.0}, {2.5, 1.0}};
  SegmentGrid grid(SegmentGridOptions{.cell_size_m = 1.0, .padding_m = 1e-3});
  grid.build(a, b);
  std::vector<std::size_t> order;
  std::vector<double> exits;
  grid.walk({0.1, 0.5}, {4.9, 0.5}, [&](std::size_t i) { order.push_back(i); },
            [&](double t) {
              exits.push_back(t);
              return false;
            });
  EXPECT_EQ(order, (std::vector<std::size_t>{1, 2, 0}));
  // The grid starts at the walls' lowest x, 0.5: the walk is clipped to it
  // (cells 0 .. 4; nothing is filed outside).
  ASSERT_EQ(exits.size(), 5U);
  EXPECT_NEAR(exits[0], (1.5 - 0.1) / 4.8, 1e-12);
  EXPECT_NEAR(exits[1], (2.5 - 0.1) / 4.8, 1e-12);
  EXPECT_NEAR(exits.back(), 1.0, 1e-12);
  order.clear();
  grid.walk({0.1, 0.5}, {4.9, 0.5}, [&](std::size_t i) { order.push_back(i); },
            [&](double) { return !order.empty(); });
  EXPECT_EQ(order, (std::vector<std::size_t>{1}));  // stopped after the first wall's cell
  // A walk from outside the grid's bounds still finds the walls it crosses.
  order.clear();
  grid.walk({-3.0, 0.5}, {1.0, 0.5}, [&](std::size_t i) { order.push_back(i); }, [](double) { return false; });
  EXPECT_EQ(order, (std::vector<std::size_t>{1}));
}

TEST(SegmentGridWalk, WalkFindsEverySegmentACrossingLineMeets) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::uniform_real_distribution<double> du(-1.0, 1.0);
  std::vector<core::Vec2> a;
  std::vector<core::Vec2> b;
  for (int k = 0; k < 300; ++k) {
    const core::Vec2 p{u(rng), u(rng)};
    a.push_back(p);
    b.push_back(p + core::Vec2{du(rng), du(rng)});
  }
  SegmentGrid grid(SegmentGridOptions{.cell_size_m = 0.5, .padding_m = 1e-3});
  grid.build(a, b);
  std::size_t found_total = 0;
  for (int k = 0; k < 500; ++k) {
    const core::Vec2 p{u(rng), u(rng)};
    const core::Vec2 q{u(rng), u(rng)};
    std::set<std::size_t> seen;
    std::size_t visits = 0;
    grid.walk(p, q,
              [&](std::size_t i) {
                ++visits;
                seen.insert(i);
              },
              [](double) { return false; });
    EXPECT_EQ(visits, seen.size());  // once each
    for (std::size_t i = 0; i < a.size(); ++i) {
      if (crosses(p, q, a[i], b[i])) {
        EXPECT_TRUE(seen.count(i) == 1) << "segment " << i << " missed by walk " << k;
        ++found_total;
      }
    }
  }
  EXPECT_GT(found_total, 500U);  // the lines did cross many segments
}

}  // namespace
}  // namespace nbvscout::layout
