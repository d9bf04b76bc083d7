// Parameters of the scan-to-polyline pipeline, with their SI units, and the
// one-time validation done at configuration (never in the loop).
#pragma once

#include <cstdint>
#include <string_view>

namespace nbvscout::fit {

inline constexpr std::uint16_t kMaxGapBeams = 15;

struct FitParams {
  // Largest distance (m) from any fitted beam to its polyline. The paper's 2.5 cm.
  double epsilon_m = 0.025;
  // Adaptive breakpoint detector (Borges & Aldon 2004): consecutive points are
  // in one cluster while their distance is below
  //   r * sin(dphi) / sin(lambda - dphi) + 3 sigma.
  // lambda (rad) is the most grazing surface angle still taken as one surface
  // (10 deg: surfaces seen at more than 80 deg incidence are split apart).
  double breakpoint_lambda_rad = 0.17453292519943295;
  double range_sigma_m = 0.01;  // the sensor's range noise (m), LMS 2xx ~1 cm
  // Runs of at most this many invalid beams may be bridged inside a cluster.
  std::uint16_t max_gap_beams = 1;
  // Clusters with fewer valid points are discarded (isolated points, mixed pixels).
  std::uint16_t min_cluster_points = 4;
  // Refit each segment by total least squares and place vertices at the lines'
  // intersections (less noise in the layout); kept only if the epsilon bound
  // still holds for every point, else the cluster keeps its chord vertices.
  bool refine_vertices = true;
};

enum class [[nodiscard]] ParamError : std::uint8_t { kOk, kEpsilon, kLambda, kSigma, kMinPoints, kMaxGap };

[[nodiscard]] constexpr ParamError validate(const FitParams& p) noexcept {
  if (!(p.epsilon_m > 0.0 && p.epsilon_m <= 1.0)) return ParamError::kEpsilon;
  if (!(p.breakpoint_lambda_rad > 0.02 && p.breakpoint_lambda_rad < 1.5)) return ParamError::kLambda;
  if (!(p.range_sigma_m >= 0.0 && p.range_sigma_m < 1.0)) return ParamError::kSigma;
  if (p.min_cluster_points < 2) return ParamError::kMinPoints;
  if (p.max_gap_beams > kMaxGapBeams) return ParamError::kMaxGap;
  return ParamError::kOk;
}

[[nodiscard]] constexpr std::string_view describe(ParamError e) noexcept {
  switch (e) {
    case ParamError::kOk:
      return "ok";
    case ParamError::kEpsilon:
      return "fit.epsilon_m must be in (0, 1] metres";
    case ParamError::kLambda:
      return "fit.breakpoint_lambda_rad must be in (0.02, 1.5) radians";
    case ParamError::kSigma:
      return "fit.range_sigma_m must be in [0, 1) metres";
    case ParamError::kMinPoints:
      return "fit.min_cluster_points must be at least 2";
    case ParamError::kMaxGap:
      return "fit.max_gap_beams must be at most 15";
  }
  return "unknown";
}

}  // namespace nbvscout::fit
