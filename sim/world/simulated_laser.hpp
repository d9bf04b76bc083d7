// SimulatedLaser: the LMS 2xx of the simulated robot, casting one ray per
// beam against the floor plan's walls (WallIndex) under the sensor model of
// laser_params.hpp. The noise comes from a seeded Mersenne Twister, so a run
// is reproducible for a given seed and call sequence.
//
// The caller owns the buffers: cast() fills ranges[i] for bearings[i]
// (radians in the sensor frame, REP-103), cast_regular() for the bearings
// angle_min + i * angle_increment of an LMS telegram. Metres; NaN for no
// echo (outside the field of view, a grazing dropout, under the minimum
// range), +inf where no wall lies within max range (core/scan.hpp). The sensor frame is taken at one instant (no motion during a scan).
//
// Memory: the generator's 2.5 KiB state plus the parameters; no heap. cast()
// and cast_regular() allocate nothing, throw nothing, and cost one
// WallIndex::raycast per beam. A call with mismatched spans or a
// non-finite pose fills NaN and is counted in bad_calls.
#pragma once

#include <cstdint>
#include <random>
#include <span>

#include "core/pose2.hpp"
#include "sim/world/geometry.hpp"
#include "sim/world/laser_params.hpp"
#include "sim/world/wall_index.hpp"

namespace nbvscout::world {

struct LaserCounters {
  std::uint64_t beams = 0;             // beams cast
  std::uint64_t returns = 0;           // beams with a finite range
  std::uint64_t outside_fov = 0;       // bearing outside the field of view
  std::uint64_t beyond_range = 0;      // no wall within max range, or measured at or past it (+inf)
  std::uint64_t no_return = 0;         // measured under the minimum range (NaN)
  std::uint64_t grazing_dropouts = 0;  // lost beyond the incidence limit
  std::uint64_t grazing_returns = 0;   // kept beyond the incidence limit, with grazing noise
  std::uint64_t bad_calls = 0;         // mismatched spans or non-finite pose
};

class SimulatedLaser {
 public:
  // `walls` must outlive the laser; `params` must have passed validate().
  SimulatedLaser(const WallIndex& walls, const LaserParams& params) noexcept;

  void cast(const core::Pose2& sensor, std::span<const double> bearings, std::span<float> ranges) noexcept;
  void cast_regular(const core::Pose2& sensor, double angle_min, double angle_increment, std::span<float> ranges) noexcept;

  // The noise-free first hit along one bearing, within max range (for tests
  // and for ground truth).
  [[nodiscard]] RayHit exact(const core::Pose2& sensor, double bearing) const noexcept;

  void reseed(std::uint64_t seed) noexcept { rng_.seed(seed); }
  [[nodiscard]] const LaserParams& params() const noexcept { return params_; }
  [[nodiscard]] const LaserCounters& counters() const noexcept { return counters_; }

 private:
  [[nodiscard]] float beam(const core::Pose2& sensor, double bearing) noexcept;
  [[nodiscard]] double uniform() noexcept;
  [[nodiscard]] double gaussian() noexcept;

  const WallIndex& walls_;
  LaserParams params_;
  double cos_incidence_limit_;
  std::mt19937_64 rng_;
  LaserCounters counters_;
};

}  // namespace nbvscout::world
