// Every scan of every CARMEN log, fitted at epsilon 2.5 cm as onboard, sent
// through the LocalModel codec: it fits a frame and comes back within 0.5 mm.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "offboard_link/local_model.hpp"
#include "offboard_link/wire_format.hpp"
#include "onboard/fit/scan_fitter.hpp"
#include "offboard/carmen/carmen_log.hpp"
#include "tests/offboard_link/fit_to_model.hpp"

namespace nbvscout::link {
namespace {

class CarmenLogs : public ::testing::TestWithParam<const char*> {};

TEST_P(CarmenLogs, EveryFittedScanRoundTripsWithinHalfAMillimetre) {
  const std::filesystem::path path = std::filesystem::path(NBVSCOUT_DATA_DIR) / "carmen" / GetParam();
  if (!std::filesystem::exists(path)) GTEST_SKIP() << path << " not found (set NBVSCOUT_DATA_DIR)";
  std::string error;
  const std::optional<carmen::Log> log = carmen::read_log(path, error);
  ASSERT_TRUE(log.has_value()) << error;
  fit::FitParams params;
  params.epsilon_m = 0.025;
  auto fitter = std::make_unique<fit::ScanFitter>(params);
  auto result = std::make_unique<fit::FitResult>();
  auto scan = std::make_unique<core::Scan>();
  auto model = std::make_unique<LocalModel>();
  auto back = std::make_unique<LocalModel>();
  std::vector<std::uint8_t> payload(kMaxPayloadBytes);
  std::size_t scans = 0;
  std::size_t largest = 0;
  for (const carmen::LaserRecord& rec : log->scans) {
    ASSERT_TRUE(carmen::to_scan(rec, carmen::BearingConvention::kStartAtMinus90, carmen::kDefaultMaxValidRange, *scan));
    fitter->fit(*scan, *result);
    ASSERT_TRUE(test::to_local_model(*scan, *result, rec, *model));
    model->model_seq = static_cast<std::uint32_t>(++scans);
    const EncodeResult e = encode_local_model(*model, payload);
    ASSERT_EQ(e.status, CodecStatus::kOk) << "line " << rec.line;
    largest = std::max(largest, e.size);
    ASSERT_EQ(decode_local_model(std::span<const std::uint8_t>(payload.data(), e.size), *back), CodecStatus::kOk);
    ASSERT_EQ(back->vertex_count, model->vertex_count);
    for (std::size_t i = 0; i < model->vertex_count; ++i) {
      ASSERT_NEAR(back->vertices[i].x, model->vertices[i].x, 0.5e-3 + 1e-6);
      ASSERT_NEAR(back->vertices[i].y, model->vertices[i].y, 0.5e-3 + 1e-6);
    }
  }
  EXPECT_GT(scans, 100U);
  EXPECT_LE(largest + kHeaderBytes + kTagBytes, kMaxFrameBytes);
}

INSTANTIATE_TEST_SUITE_P(Radish, CarmenLogs,
                         ::testing::Values("intel-corrected.log.gz", "aces-corrected.log.gz",
                                           "csail-corrected.log.gz", "freiburg-079-corrected.log.gz"));

}  // namespace
}  // namespace nbvscout::link
