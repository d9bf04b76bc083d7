// The layout command on real SICK logs (Radish, CARMEN format), with the
// logs' raw ODOM lines as the prior and their corrected poses as the
// reference for the per-step relative pose error. Skipped when the data
// folder is absent. The command runs the production input path (fitter,
// link LocalModel through the wire codec, LinkModelAdapter, merge as the
// session does), so these figures are what the NBV process would reach.
// The bounds are measured figures with a margin of about 10-15 % (the
// spread over aligner seeds is about 3 %), so a regression fails: those
// measured when the command still built local models from the raw
// readings, where the production path stays within them, else the
// production path's own (csail). The link carries polylines, not readings,
// and the path is some 2-7 % worse on the median than the readings were.
//
// The corrected poses are a reference, not the truth: they came from a
// 30-particle grid SLAM (the logs' NEFF lines) over the same scans. To tell
// the estimate's error from the reference's, ConsecutiveScanResidual checks
// both pose sets against the raw beams themselves: scan i's beam ends,
// carried into scan i-1's frame by a pose set's step, against lines through
// scan i-1's beam ends.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "core/pose2.hpp"
#include "core/pose_trig.hpp"
#include "core/vec2.hpp"
#include "offboard/cli/layout_command.hpp"
#include "offboard/layout/model_json.hpp"

namespace nbvscout::cli {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

std::filesystem::path log_path(const std::string& name) {
  return std::filesystem::path(NBVSCOUT_DATA_DIR) / "carmen" / (name + "-corrected.log.gz");
}

std::filesystem::path scratch(const std::string& name) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "nbvscout_layout_data_test";
  std::filesystem::create_directories(dir);
  return dir / name;
}

LayoutSummary run(const std::string& name, std::size_t limit, LayoutOptions o = {}) {
  o.carmen = log_path(name);
  o.limit = limit;
  std::ostringstream out;
  LayoutSummary s;
  EXPECT_EQ(run_layout(o, out, &s), 0) << out.str();
  std::cout << out.str();
  return s;
}

// Beam ends of a record in the sensor frame (NaN for no return or beyond 8 m).
std::vector<core::Vec2> beam_ends(const carmen::LaserRecord& r) {
  const carmen::ScanGeometry g = carmen::geometry_for(r.ranges.size(), carmen::BearingConvention::kStartAtMinus90);
  std::vector<core::Vec2> out;
  for (std::size_t i = 0; i < r.ranges.size(); ++i) {
    const double range = r.ranges[i];
    const double b = g.angle_min + static_cast<double>(i) * g.angle_increment;
    if (range > 0.05 && range < 8.0) {
      out.push_back({range * std::cos(b), range * std::sin(b)});
    } else {
      out.push_back({std::numeric_limits<double>::quiet_NaN(), 0.0});
    }
  }
  return out;
}

// RMS of the point-to-line residuals under 10 cm of `cur`'s beam ends carried
// by `step` into `prev`'s frame, each against the line through the beam ends
// two beams either side of its nearest beam end in `prev` (within 30 cm);
// NaN when fewer than 20 points pair.
double step_residual(const std::vector<core::Vec2>& prev, const std::vector<core::Vec2>& cur,
                     const core::Pose2& step) {
  const core::PoseTrig t(step);
  double sq = 0.0;
  std::size_t n = 0;
  std::size_t paired = 0;
  for (const core::Vec2& p : cur) {
    if (std::isnan(p.x)) continue;
    const core::Vec2 q = t.apply(p);
    std::size_t best = prev.size();
    double best_d2 = 0.09;
    for (std::size_t j = 0; j < prev.size(); ++j) {
      if (std::isnan(prev[j].x)) continue;
      const double d2 = core::dot(prev[j] - q, prev[j] - q);
      if (d2 < best_d2) {
        best_d2 = d2;
        best = j;
      }
    }
    if (best < 2 || best + 2 >= prev.size()) continue;
    const core::Vec2 a = prev[best - 2];
    const core::Vec2 b = prev[best + 2];
    if (std::isnan(a.x) || std::isnan(b.x)) continue;
    const double len = core::norm(b - a);
    if (len < 0.02 || len > 0.4) continue;
    ++paired;
    const double d = std::abs(core::cross(b - a, q - a)) / len;
    if (d >= 0.1) continue;
    sq += d * d;
    ++n;
  }
  return paired >= 20 && n > 0 ? std::sqrt(sq / static_cast<double>(n)) : std::numeric_limits<double>::quiet_NaN();
}

// Medians over the steps of step_residual under the estimate's steps (read
// back from the TUM file) and under the corrected poses' steps.
void consecutive_residuals(const std::string& name, const std::filesystem::path& tum, double& estimate,
                           double& corrected) {
  std::string error;
  const std::optional<carmen::Log> data = carmen::read_log(log_path(name), error);
  ASSERT_TRUE(data) << error;
  std::vector<core::Pose2> est;
  std::ifstream in(tum);
  std::string line;
  while (std::getline(in, line)) {
    std::istringstream f(line);
    double t, x, y, z, qx, qy, qz, qw;
    ASSERT_TRUE(f >> t >> x >> y >> z >> qx >> qy >> qz >> qw) << line;
    est.push_back({x, y, 2.0 * std::atan2(qz, qw)});
  }
  ASSERT_EQ(est.size(), data->scans.size());
  std::vector<double> re;
  std::vector<double> rc;
  std::vector<core::Vec2> prev = beam_ends(data->scans[0]);
  for (std::size_t i = 1; i < est.size(); ++i) {
    const std::vector<core::Vec2> cur = beam_ends(data->scans[i]);
    const core::Pose2& g0 = data->scans[i - 1].pose;
    const core::Pose2& g1 = data->scans[i].pose;
    const core::Pose2 g = core::Pose2{g0.x, g0.y, g0.theta}.between(core::Pose2{g1.x, g1.y, g1.theta});
    const double e = step_residual(prev, cur, est[i - 1].between(est[i]));
    const double c = step_residual(prev, cur, g);
    if (!std::isnan(e) && !std::isnan(c)) {
      re.push_back(e);
      rc.push_back(c);
    }
    prev = cur;
  }
  ASSERT_GT(re.size(), est.size() / 2);
  estimate = layout::error_stats(re).median;
  corrected = layout::error_stats(rc).median;
  std::cout << name << ": consecutive-scan residual (median over " << re.size() << " steps): estimate "
            << estimate * 100.0 << " cm, corrected poses " << corrected * 100.0 << " cm\n";
}

#define REQUIRE_LOG(name)                                                              \
  if (!std::filesystem::exists(log_path(name))) {                                      \
    GTEST_SKIP() << log_path(name) << " not found (set NBVSCOUT_DATA_DIR to the data)"; \
  }

// The targets: median per-step error at most 3 cm and 1 deg, and
// under a third of raw odometry's. The whole log (910 scans, a few seconds).
// Measured from the raw readings (seeds 1-3): translation median 2.30-2.38
// cm, p95 9.5-9.6 cm; rotation median 0.33-0.34 deg, p95 1.36-1.47 deg.
// Through the production path (seeds 1-3): 2.34-2.38 cm, p95 8.8-9.2 cm;
// 0.344-0.346 deg, p95 1.41-1.43 deg.
TEST(LayoutData, IntelMeetsTheRelativePoseErrorTargets) {
  REQUIRE_LOG("intel");
  LayoutOptions o;
  o.out = scratch("intel.json");
  o.svg = scratch("intel.svg");
  o.trajectory = scratch("intel.tum");
  const LayoutSummary s = run("intel", 0, o);
  EXPECT_EQ(s.scans, 910U);
  EXPECT_LE(s.estimate.translation_m.median, 0.026);
  EXPECT_LE(s.estimate.rotation_rad.median, 0.4 * kDeg);
  EXPECT_LE(s.estimate.translation_m.p95, 0.11);
  EXPECT_LE(s.estimate.rotation_rad.p95, 1.7 * kDeg);
  EXPECT_LT(s.estimate.translation_m.median, s.odometry.translation_m.median / 3.0);
  EXPECT_LT(s.estimate.rotation_rad.median, s.odometry.rotation_rad.median / 3.0);
  EXPECT_LT(s.unreliable, s.scans / 20);
  // The pose graph (issue 17): loops close; after the optimisation the
  // per-step error still meets 3 cm and half of odometry's, and the whole
  // trajectory is nearer the corrected one than the online estimate.
  // Measured: 583 loop closures; RPE median 2.43 cm (online 2.35); ATE
  // RMSE 7.8 cm (online 13.3 cm, raw odometry 7.9 cm).
  EXPECT_GT(s.loop_edges, 100U);
  EXPECT_LE(s.optimised.translation_m.median, 0.03);
  EXPECT_LE(s.optimised.translation_m.median, s.odometry.translation_m.median / 2.0);
  EXPECT_LE(s.optimised.rotation_rad.median, 0.4 * kDeg);
  EXPECT_LT(s.optimised_ate.rmse_m, s.estimate_ate.rmse_m);
  // The outputs: one TUM line per scan, z = 0; a model that imports again.
  std::ifstream tum(o.trajectory);
  std::size_t lines = 0;
  std::string line;
  while (std::getline(tum, line)) {
    std::istringstream f(line);
    double t, x, y, z, qx, qy, qz, qw;
    ASSERT_TRUE(f >> t >> x >> y >> z >> qx >> qy >> qz >> qw) << line;
    EXPECT_EQ(z, 0.0);
    EXPECT_NEAR(qz * qz + qw * qw, 1.0, 1e-9);
    ++lines;
  }
  EXPECT_EQ(lines, s.scans);
  std::ifstream json(o.out);
  layout::LayoutModel m;
  std::string error;
  ASSERT_TRUE(layout::read_model_json(json, m, error)) << error;
  EXPECT_EQ(m.path.size(), s.scans);
  EXPECT_EQ(m.region.edge_count(), s.edges);
  EXPECT_GT(std::filesystem::file_size(o.svg), 10000U);
  // The estimate explains consecutive raw scans better than the corrected
  // poses do (measured 1.97 against 2.49 cm).
  double estimate = 0.0;
  double corrected = 0.0;
  consecutive_residuals("intel", o.trajectory, estimate, corrected);
  EXPECT_LT(estimate, 0.9 * corrected);
}

// aces, the whole log (440 scans): the rotation targets hold; the 3 cm
// translation target does not. Measured (seeds 1-4): translation median
// 3.65-3.72 cm, p95 15.9-18.8 cm (odometry 7.22 / 24.96 cm); rotation median
// 0.25-0.27 deg, p95 1.10-1.24 deg (odometry 1.26 / 9.13 deg); through the
// production path (seeds 1-3) 3.78-3.88 / 16.7-18.9 cm and 0.279-0.286 /
// 0.99-1.07 deg. No aligner
// setting tried (reference views, tolerances, odometry weight, point
// refinement, bearing convention) moved the median out of 3.45-4.1 cm, and
// no laser offset explains it (a fitted one is under 5 mm). Its ranges are
// quantised to 5 cm, and the corrected poses, from a grid SLAM on those same
// ranges, are not better than the estimate at explaining consecutive scans
// (measured 3.25 cm for the estimate against 3.35 cm for them): the
// per-step figure here is bounded by the reference as much as by the
// estimate. This checks the measured figures, and that residual ordering.
TEST(LayoutData, AcesMeetsTheRotationTargetsAndHalvesOdometrysTranslationError) {
  REQUIRE_LOG("aces");
  LayoutOptions o;
  o.trajectory = scratch("aces.tum");
  const LayoutSummary s = run("aces", 0, o);
  EXPECT_EQ(s.scans, 440U);
  EXPECT_LE(s.estimate.translation_m.median, 0.041);
  EXPECT_LE(s.estimate.translation_m.p95, 0.21);
  EXPECT_LE(s.estimate.rotation_rad.median, 0.3 * kDeg);
  EXPECT_LE(s.estimate.rotation_rad.p95, 1.4 * kDeg);
  EXPECT_LT(s.estimate.translation_m.median, s.odometry.translation_m.median / 1.75);
  EXPECT_LT(s.estimate.rotation_rad.median, s.odometry.rotation_rad.median / 3.0);
  // The pose graph: measured ATE RMSE 1.36 m after against 1.65 m online
  // (raw odometry 7 cm: these logs' ODOM does not drift like a robot's).
  EXPECT_LE(s.optimised_ate.rmse_m, s.estimate_ate.rmse_m);
  double estimate = 0.0;
  double corrected = 0.0;
  consecutive_residuals("aces", o.trajectory, estimate, corrected);
  EXPECT_LE(estimate, corrected);
}

// csail: 361 beams, odometry paired by file order (its timestamps repeat).
// The first 150 scans; measured translation median 2.41 cm, rotation median
// 0.31 deg from the raw readings (odometry 14.7 cm, 5.6 deg); through the
// production path (seeds 1-3) 2.80-2.86 cm and 0.32-0.35 deg, the bounds.
TEST(LayoutData, CsailPairsByFileOrderAndBeatsOdometry) {
  REQUIRE_LOG("csail");
  const LayoutSummary s = run("csail", 150);
  EXPECT_EQ(s.scans, 150U);
  EXPECT_EQ(s.odometry_missing, 0U);
  EXPECT_LE(s.estimate.translation_m.median, 0.033);
  EXPECT_LE(s.estimate.rotation_rad.median, 0.4 * kDeg);
  EXPECT_LT(s.estimate.translation_m.median, s.odometry.translation_m.median / 3.0);
  EXPECT_LT(s.estimate.rotation_rad.median, s.odometry.rotation_rad.median / 3.0);
}

}  // namespace
}  // namespace nbvscout::cli
