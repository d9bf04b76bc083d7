// Radio-link bandwidth on real SICK data: for every scan of each CARMEN log,
// fitted at epsilon = 2.5 cm as onboard, the LocalModel frame the robot puts
// on the link (header, payload and tag) against the raw 0xB0 telegram the
// LMS would have sent for the same scan, and whether 30 scans/s fit a
// 2 Mbit/s radio. Printed first as a table; then Google Benchmark times the
// encode + seal and verify + decode of those frames.
//
// It is a tool, not the link library: it links the onboard fitter and the
// CARMEN reader to reproduce what the robot sends.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <numeric>
#include <string>
#include <vector>

#include "offboard_link/frame_codec.hpp"
#include "offboard_link/local_model.hpp"
#include "offboard_link/raw_scan.hpp"
#include "onboard/fit/scan_fitter.hpp"
#include "onboard/sick/telegram.hpp"
#include "offboard/carmen/carmen_log.hpp"
#include "tests/offboard_link/fit_to_model.hpp"

namespace {

using namespace nbvscout;

constexpr double kRadioBitsPerSecond = 2.0e6;
constexpr double kScansPerSecond = 30.0;
// One TCP segment per frame: IPv4 (20) + TCP with timestamps (32) bytes.
constexpr double kTcpIpBytesPerFrame = 52.0;
const char* const kLogs[] = {"intel-corrected.log.gz", "aces-corrected.log.gz", "csail-corrected.log.gz",
                             "freiburg-079-corrected.log.gz"};

struct LogFrames {
  std::string name;
  std::size_t beams = 0;
  std::vector<std::size_t> raw_bytes;          // 0xB0 telegram per scan
  std::vector<std::size_t> model_frames;       // LocalModel frame per scan
  std::vector<std::size_t> raw_scan_frames;    // the link's RawScan frame per scan
  std::vector<std::size_t> vertices;
  std::vector<std::size_t> fixed_payload;      // the same model without polylines and apexes
  std::vector<std::vector<std::uint8_t>> frames;  // the sealed LocalModel frames
};

link::LinkKey bench_key() {
  std::array<std::uint8_t, link::LinkKey::kBytes> b{};
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>(i * 13 + 5);
  return link::LinkKey(b);
}

link::SessionContext bench_context() {
  link::SessionContext c;
  c.robot_nonce.fill(0x11);
  c.base_nonce.fill(0x22);
  return c;
}

// The 0xB0 reply the LMS sends for this scan (cm units, 8/80 m mode).
std::size_t raw_telegram_bytes(const core::Scan& scan) {
  std::vector<std::uint8_t> data;
  data.push_back(static_cast<std::uint8_t>(scan.count & 0xFFU));
  data.push_back(static_cast<std::uint8_t>(scan.count >> 8U));
  for (std::size_t i = 0; i < scan.count; ++i) {
    const std::uint16_t cm = scan.valid(i)
                                 ? static_cast<std::uint16_t>(std::min(std::lround(scan.range[i] * 100.0F), 8182L))
                                 : std::uint16_t{0x1FFF};
    data.push_back(static_cast<std::uint8_t>(cm & 0xFFU));
    data.push_back(static_cast<std::uint8_t>(cm >> 8U));
  }
  data.push_back(0x10);  // status byte
  std::vector<std::uint8_t> out(sick::kMaxTelegramBytes);
  return sick::encode_telegram(sick::kLmsToHost, sick::reply::kMeasuredValues, data, out);
}

std::size_t seal(link::MessageType type, std::span<std::uint8_t> frame, std::size_t payload) {
  const link::FrameCodec codec(bench_key());
  return codec.seal(link::Direction::kRobotToBase, bench_context(), type, 1, payload, frame);
}

std::vector<LogFrames> load_all() {
  std::vector<LogFrames> out;
  fit::FitParams params;
  params.epsilon_m = 0.025;
  auto fitter = std::make_unique<fit::ScanFitter>(params);
  auto result = std::make_unique<fit::FitResult>();
  auto scan = std::make_unique<core::Scan>();
  auto model = std::make_unique<link::LocalModel>();
  auto raw = std::make_unique<link::RawScan>();
  std::vector<std::uint8_t> buffer(link::kMaxFrameBytes);
  for (const char* name : kLogs) {
    const std::filesystem::path path = std::filesystem::path(NBVSCOUT_DATA_DIR) / "carmen" / name;
    std::string error;
    const std::optional<carmen::Log> log = std::filesystem::exists(path) ? carmen::read_log(path, error) : std::nullopt;
    if (!log) {
      std::printf("%s: not found or unreadable (%s); set NBVSCOUT_DATA_DIR\n", path.c_str(), error.c_str());
      continue;
    }
    LogFrames lf;
    lf.name = name;
    std::uint32_t seq = 0;
    for (const carmen::LaserRecord& rec : log->scans) {
      if (!carmen::to_scan(rec, carmen::BearingConvention::kStartAtMinus90, carmen::kDefaultMaxValidRange, *scan)) {
        continue;
      }
      fitter->fit(*scan, *result);
      if (!link::test::to_local_model(*scan, *result, rec, *model)) continue;
      model->model_seq = ++seq;
      std::vector<std::uint8_t> frame(link::kMaxFrameBytes);
      const link::EncodeResult e = link::encode_local_model(*model, link::payload_area(frame));
      if (e.status != link::CodecStatus::kOk) continue;
      frame.resize(seal(link::MessageType::kLocalModel, frame, e.size));
      lf.beams = scan->count;
      lf.model_frames.push_back(frame.size());
      lf.frames.push_back(std::move(frame));
      lf.raw_bytes.push_back(raw_telegram_bytes(*scan));
      lf.vertices.push_back(model->vertex_count);
      const std::uint16_t polylines = model->polyline_count;
      const std::uint16_t vertex_count = model->vertex_count;
      model->polyline_count = 0;
      model->vertex_count = 0;
      lf.fixed_payload.push_back(link::encode_local_model(*model, link::payload_area(buffer)).size);
      model->polyline_count = polylines;
      model->vertex_count = vertex_count;

      *raw = link::RawScan{};
      raw->stamp_s = rec.timestamp;
      raw->angle_min = scan->angle_min;
      raw->angle_increment = scan->angle_increment;
      raw->count = scan->count;
      std::copy(scan->range.begin(), scan->range.begin() + scan->count, raw->range.begin());
      std::vector<std::uint8_t> raw_frame(link::kMaxFrameBytes);
      const link::EncodeResult r = link::encode_raw_scan(*raw, link::payload_area(raw_frame));
      if (r.status == link::CodecStatus::kOk) {
        lf.raw_scan_frames.push_back(seal(link::MessageType::kRawScan, raw_frame, r.size));
      }
    }
    out.push_back(std::move(lf));
  }
  return out;
}

double mean(const std::vector<std::size_t>& v) {
  return v.empty() ? 0.0 : static_cast<double>(std::accumulate(v.begin(), v.end(), std::size_t{0})) / static_cast<double>(v.size());
}

std::size_t percentile(std::vector<std::size_t> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5)];
}

void print_table(const std::vector<LogFrames>& logs) {
  std::printf("\nRadio link bandwidth, LocalModel frames at epsilon = 2.5 cm (frame = %zu B header + payload + %zu B tag)\n\n",
              link::kHeaderBytes, link::kTagBytes);
  std::printf("%-30s %6s %5s %9s %9s %8s %8s %8s %7s %8s %9s %9s %10s %9s\n", "log", "scans", "beams", "raw 0xB0",
              "frame avg", "p50", "p95", "max", "% raw", "fixed B", "vert/scan", "B/vertex", "RawScan fr", "30/s kbit");
  for (const LogFrames& l : logs) {
    const double raw = mean(l.raw_bytes);
    const double frame = mean(l.model_frames);
    const double vertices = mean(l.vertices);
    const double fixed = mean(l.fixed_payload);
    const double per_vertex =
        vertices > 0 ? (frame - static_cast<double>(link::kHeaderBytes + link::kTagBytes) - fixed) / vertices : 0.0;
    const double kbit = (frame + kTcpIpBytesPerFrame) * 8.0 * kScansPerSecond / 1000.0;
    std::printf("%-30s %6zu %5zu %9.0f %9.1f %8zu %8zu %8zu %6.1f%% %8.1f %9.1f %9.2f %10.1f %9.1f\n", l.name.c_str(),
                l.model_frames.size(), l.beams, raw, frame, percentile(l.model_frames, 0.5),
                percentile(l.model_frames, 0.95), percentile(l.model_frames, 1.0), 100.0 * frame / raw, fixed,
                vertices, per_vertex, mean(l.raw_scan_frames), kbit);
  }
  std::printf("\n%% raw: mean frame / mean 0xB0 telegram (target <= 15%%). fixed B: payload before the first\n"
              "polyline (model_seq, stamp, pose, sensor model, counts). B/vertex: the rest, per vertex.\n"
              "RawScan fr: the link's own RawScan frame for the same scan (mm ranges, delta-coded).\n");
  std::printf("\n30 scans/s on a 2 Mbit/s radio (with %g B of TCP/IP headers per frame):\n", kTcpIpBytesPerFrame);
  for (const LogFrames& l : logs) {
    const double worst = (static_cast<double>(percentile(l.model_frames, 1.0)) + kTcpIpBytesPerFrame) * 8.0 * kScansPerSecond;
    const double avg = (mean(l.model_frames) + kTcpIpBytesPerFrame) * 8.0 * kScansPerSecond;
    const double raw = (mean(l.raw_bytes) + kTcpIpBytesPerFrame) * 8.0 * kScansPerSecond;
    std::printf("  %-30s models %6.1f kbit/s avg (%4.1f%% of the radio), %6.1f kbit/s if every scan were the largest;"
                " raw telegrams %6.1f kbit/s: %s\n",
                l.name.c_str(), avg / 1000.0, 100.0 * avg / kRadioBitsPerSecond, worst / 1000.0, raw / 1000.0,
                worst <= kRadioBitsPerSecond ? "fits" : "does NOT fit");
  }
  std::printf("\n");
}

void BM_EncodeAndSealLocalModel(benchmark::State& state, const LogFrames& l) {
  std::vector<std::unique_ptr<link::LocalModel>> models;
  for (const auto& f : l.frames) {
    auto m = std::make_unique<link::LocalModel>();
    const auto payload = std::span<const std::uint8_t>(f).subspan(link::kHeaderBytes, f.size() - link::kHeaderBytes - link::kTagBytes);
    if (link::decode_local_model(payload, *m) == link::CodecStatus::kOk) models.push_back(std::move(m));
  }
  std::vector<std::uint8_t> frame(link::kMaxFrameBytes);
  std::size_t i = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    const link::EncodeResult e = link::encode_local_model(*models[i], link::payload_area(frame));
    bytes += seal(link::MessageType::kLocalModel, frame, e.size);
    benchmark::DoNotOptimize(frame.data());
    i = (i + 1) % models.size();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
  state.counters["frame_B"] = mean(l.model_frames);
  state.counters["raw_B"] = mean(l.raw_bytes);
}

void BM_VerifyAndDecodeLocalModel(benchmark::State& state, const LogFrames& l) {
  const link::FrameCodec codec(bench_key());
  const link::SessionContext ctx = bench_context();
  auto model = std::make_unique<link::LocalModel>();
  std::size_t i = 0;
  std::size_t bad = 0;
  for (auto _ : state) {
    const std::vector<std::uint8_t>& f = l.frames[i];
    if (!codec.verify(link::Direction::kRobotToBase, ctx, f)) ++bad;
    const auto payload = std::span<const std::uint8_t>(f).subspan(link::kHeaderBytes, f.size() - link::kHeaderBytes - link::kTagBytes);
    if (link::decode_local_model(payload, *model) != link::CodecStatus::kOk) ++bad;
    benchmark::DoNotOptimize(model->vertex_count);
    i = (i + 1) % l.frames.size();
  }
  if (bad > 0) state.SkipWithError("frames failed to verify or decode");
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  const std::vector<LogFrames> logs = load_all();
  print_table(logs);
  for (const LogFrames& l : logs) {
    if (l.frames.empty()) continue;
    const std::string log = l.name.substr(0, l.name.find('-'));
    benchmark::RegisterBenchmark(("EncodeAndSealLocalModel/" + log).c_str(), BM_EncodeAndSealLocalModel, std::cref(l));
    benchmark::RegisterBenchmark(("VerifyAndDecodeLocalModel/" + log).c_str(), BM_VerifyAndDecodeLocalModel,
                                 std::cref(l));
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
