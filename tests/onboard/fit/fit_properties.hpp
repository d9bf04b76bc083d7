// The fitter's contract, checked independently of its implementation:
//  - polylines cover increasing, disjoint beam ranges (no beam in two);
//  - every valid beam inside a polyline's range is within epsilon of it;
//  - every valid beam is either in a polyline's range or discarded, not both.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "onboard/fit/scan_fitter.hpp"
#include "onboard/fit/segment_distance.hpp"

namespace nbvscout::fit::testing {

template <std::size_t N>
double distance_to_polyline(const BasicFitResult<N>& result, const Polyline& p, double x, double y) {
  const auto v = result.vertices_of(p);
  double best = INFINITY;
  for (std::size_t s = 0; s + 1 < v.size(); ++s) {
    best = std::min(best, distance_to_segment(x, y, v[s].x, v[s].y, v[s + 1].x, v[s + 1].y));
  }
  return best;
}

// Returns the largest beam-to-polyline distance; adds failures to the test.
template <std::size_t N>
double check_fit_contract(const core::BasicScan<N>& scan, const BasicFitResult<N>& result, double epsilon) {
  std::vector<int> owner(scan.count, -1);
  double worst = 0.0;
  int previous_last = -1;
  for (std::size_t k = 0; k < result.polylines.size(); ++k) {
    const Polyline& p = result.polylines[k];
    EXPECT_LE(p.first_beam, p.last_beam);
    EXPECT_GT(static_cast<int>(p.first_beam), previous_last) << "polylines overlap or are out of order";
    previous_last = p.last_beam;
    EXPECT_GE(p.vertex_count, 2);
    for (std::size_t i = p.first_beam; i <= p.last_beam && i < scan.count; ++i) {
      EXPECT_EQ(owner[i], -1) << "beam " << i << " in two polylines";
      owner[i] = static_cast<int>(k);
      if (!scan.valid(i)) continue;
      const double b = scan.bearing(i);
      const double d = distance_to_polyline(result, p, scan.range[i] * std::cos(b), scan.range[i] * std::sin(b));
      worst = std::max(worst, d);
      EXPECT_LE(d, epsilon) << "beam " << i << " is " << d << " m from its polyline";
    }
  }
  std::size_t valid = 0;
  for (std::size_t i = 0; i < scan.count; ++i) valid += scan.valid(i) ? 1 : 0;
  EXPECT_EQ(result.valid_beams, valid);
  std::size_t covered = 0;
  for (std::size_t i = 0; i < scan.count; ++i) covered += (scan.valid(i) && owner[i] >= 0) ? 1 : 0;
  for (std::uint16_t d : result.discarded) {
    EXPECT_TRUE(scan.valid(d)) << "discarded beam " << d << " was not valid";
    EXPECT_EQ(owner[d], -1) << "discarded beam " << d << " is inside a polyline";
  }
  EXPECT_EQ(covered + result.discarded.size(), valid);
  return worst;
}

}  // namespace nbvscout::fit::testing
