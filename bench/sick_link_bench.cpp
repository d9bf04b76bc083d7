// Benchmark figures of the Sick link (issue: onboard CPU and latency).
//
// BM_SickLinkStreaming runs the real link: nbvscout-lms-emulator replaying a
// real CARMEN log (csail, 361 beams at 0.5 deg, 37.5 scans/s) on a pty at
// 500 kbaud, and in this thread the onboard loop (poll, LmsDriver::update,
// SickSensorServer with polyline fitting of every scan). It reports:
//   cpu_pct_core  CPU time of this thread (getrusage RUSAGE_THREAD, user +
//                 system) per second of streaming, in % of one core;
//   lat_p50_us / lat_p99_us / lat_max_us  from the read that delivered a
//                 telegram's last byte (clock sampled before the read) to its
//                 polylines being ready;
//   scans_per_s   scans fitted per second.
// BM_DecodeAndFit is the pure CPU part for one telegram: framing, decoding
// and fitting a real 361-beam scan, without any I/O.
#include <benchmark/benchmark.h>
#include <sched.h>
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "hal/serial/serial_port.hpp"
#include "onboard/sensor_server/link_wait.hpp"
#include "onboard/sensor_server/sick_sensor_server.hpp"
#include "onboard/sick/lms_driver.hpp"
#include "onboard/sick/measured_values.hpp"
#include "onboard/sick/telegram_framer.hpp"
#include "offboard/carmen/carmen_log.hpp"
#include "sim/lms_emulator/emulator_process.hpp"

namespace {

using nbvscout::hal::serial::SerialPort;

double thread_cpu_s() {
  rusage u{};
  ::getrusage(RUSAGE_THREAD, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec) * 1e-6;
}

std::string log_path() { return std::string(NBVSCOUT_DATA_DIR) + "/carmen/csail-corrected.log.gz"; }

void BM_SickLinkStreaming(benchmark::State& state) {
  const double seconds = static_cast<double>(state.range(0));
  // range(1) = 1: the loop thread at SCHED_FIFO priority 50, as the robot runs
  // it; the emulator stays a normal process.
  bool realtime = false;
  sched_param normal{};
  const int normal_policy = ::sched_getscheduler(0);
  ::sched_getparam(0, &normal);
  if (state.range(1) == 1) {
    const sched_param rt{50};
    realtime = ::sched_setscheduler(0, SCHED_FIFO, &rt) == 0;
    if (!realtime) {
      state.SkipWithError("SCHED_FIFO not permitted here");
      return;
    }
  }
  std::vector<std::string> args{"--resolution", "0.5"};
  const bool real = std::filesystem::exists(log_path());
  if (real) {
    args.insert(args.end(), {"--carmen", log_path()});
  } else {
    args.insert(args.end(), {"--room", "6x4", "--pose", "2,1.5,0.3"});
  }
  for (auto _ : state) {
    nbvscout::lms_emulator::EmulatorProcess emulator;
    const std::string link = "/tmp/nbv-bench-lms-" + std::to_string(::getpid());
    const std::string trace = link + ".trace";
    std::vector<std::string> all = args;
    all.insert(all.end(), {"--trace", trace});
    std::string error;
    if (!emulator.start(NBVSCOUT_LMS_EMULATOR, link, all, error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    auto server = std::make_unique<nbvscout::sensor_server::SickSensorServer>(
        nbvscout::sensor_server::ServerConfig{});
    SerialPort port;
    nbvscout::sick::DriverConfig config;
    config.device = link;
    auto driver = std::make_unique<nbvscout::sick::LmsDriver>(port, config, *server);
    auto step = [&] {
      nbvscout::sensor_server::wait_for_link(port, 5);
      (void)driver->update();
    };
    driver->start();
    const std::int64_t give_up = SerialPort::now_ns() + 20'000'000'000;
    while (server->counters().served < 10 && SerialPort::now_ns() < give_up) step();
    if (server->counters().served < 10) {
      state.SkipWithError("the link did not stream");
      return;
    }
    std::vector<double> latency_us;
    latency_us.reserve(static_cast<std::size_t>(seconds * 100));
    std::vector<std::pair<std::uint64_t, std::int64_t>> ready;  // driver sequence, polylines ready
    ready.reserve(static_cast<std::size_t>(seconds * 100));
    std::uint64_t seen = server->latest_after(0)->sequence;
    const std::uint64_t served0 = server->counters().served;
    const double cpu0 = thread_cpu_s();
    const std::int64_t t0 = SerialPort::now_ns();
    const std::int64_t t_end = t0 + static_cast<std::int64_t>(seconds * 1e9);
    while (SerialPort::now_ns() < t_end) {
      step();
      if (const auto* s = server->latest_after(seen)) {
        if (s->sequence == seen + 1) {
          latency_us.push_back(static_cast<double>(s->ready_ns - s->raw.stamp_ns) * 1e-3);
          ready.emplace_back(s->raw.sequence, s->ready_ns);
        }
        seen = s->sequence;
      }
    }
    const double wall = static_cast<double>(SerialPort::now_ns() - t0) * 1e-9;
    const double cpu = thread_cpu_s() - cpu0;
    const auto served = static_cast<double>(server->counters().served - served0);
    const std::string stats = emulator.stop();
    // End to end: the emulator's write of a telegram's last byte to its
    // polylines, matched by telegram number (valid with no loss).
    std::vector<double> e2e_us;
    if (std::FILE* f = std::fopen(trace.c_str(), "r")) {
      std::vector<std::int64_t> written(1, 0);
      unsigned long long k = 0;
      long long t = 0;
      while (std::fscanf(f, "%llu %lld", &k, &t) == 2) {
        if (k == written.size()) written.push_back(t);
      }
      std::fclose(f);
      std::remove(trace.c_str());
      for (const auto& [seq, at] : ready) {
        if (seq < written.size()) e2e_us.push_back(static_cast<double>(at - written[seq]) * 1e-3);
      }
      std::sort(e2e_us.begin(), e2e_us.end());
    }
    const bool aligned = driver->framer_counters().bad_crc == 0 && driver->framer_counters().resyncs == 0;
    auto pct_of = [](const std::vector<double>& v, double p) {
      return v.empty() ? 0.0 : v[std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())))];
    };
    std::sort(latency_us.begin(), latency_us.end());
    auto pct = [&](double p) {
      return latency_us.empty() ? 0.0 : latency_us[std::min(latency_us.size() - 1, static_cast<std::size_t>(p * static_cast<double>(latency_us.size())))];
    };
    state.counters["cpu_pct_core"] = 100.0 * cpu / wall;
    state.counters["scans_per_s"] = served / wall;
    state.counters["lat_p50_us"] = pct(0.50);
    state.counters["lat_p99_us"] = pct(0.99);
    state.counters["lat_max_us"] = latency_us.empty() ? 0.0 : latency_us.back();
    state.counters["crc_errors"] = static_cast<double>(driver->framer_counters().bad_crc);
    state.counters["resyncs"] = static_cast<double>(driver->framer_counters().resyncs);
    std::printf("[ figures ] emulator %s\n[ figures ] framer: %llu telegrams, %llu truncated, %llu resyncs\n", stats.c_str(),
                static_cast<unsigned long long>(driver->framer_counters().telegrams),
                static_cast<unsigned long long>(driver->framer_counters().truncated),
                static_cast<unsigned long long>(driver->framer_counters().resyncs));
    std::printf(
        "[ figures ] %s, 361 beams at 0.5 deg, 500 kbaud, fitting every scan (epsilon 2.5 cm), %.1f s, %s:\n"
        "[ figures ]   onboard CPU %.3f %% of one core (%.4f s CPU in %.2f s), %.1f scans/s\n"
        "[ figures ]   last byte -> polylines: p50 %.1f us, p99 %.1f us, max %.1f us over %zu scans\n",
        real ? "csail-corrected CARMEN replay" : "ray-cast room (CARMEN log not found)", wall,
        realtime ? "loop at SCHED_FIFO 50" : "loop at normal priority", 100.0 * cpu / wall,
        cpu, wall, served / wall, pct(0.5), pct(0.99), latency_us.empty() ? 0.0 : latency_us.back(),
        latency_us.size());
    if (aligned && !e2e_us.empty()) {
      state.counters["e2e_p50_us"] = pct_of(e2e_us, 0.5);
      state.counters["e2e_p99_us"] = pct_of(e2e_us, 0.99);
      std::printf("[ figures ]   emulator write of last byte -> polylines (end to end, incl. pty wake-up): "
                  "p50 %.1f us, p99 %.1f us, max %.1f us\n",
                  pct_of(e2e_us, 0.5), pct_of(e2e_us, 0.99), e2e_us.back());
    }
  }
  if (realtime) ::sched_setscheduler(0, normal_policy, &normal);
}

BENCHMARK(BM_SickLinkStreaming)
    ->Args({10, 0})
    ->Args({10, 1})
    ->ArgNames({"seconds", "fifo"})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

void BM_DecodeAndFit(benchmark::State& state) {
  std::string error;
  const auto log = nbvscout::carmen::read_log(log_path(), error);
  if (!log || log->scans.empty()) {
    state.SkipWithError("csail log not found (NBVSCOUT_DATA_DIR)");
    return;
  }
  // Encode the log's scans as the LMS sends them (mm units).
  std::vector<std::vector<std::uint8_t>> telegrams;
  for (const auto& rec : log->scans) {
    std::vector<std::uint8_t> data;
    const auto n = static_cast<std::uint16_t>(rec.ranges.size());
    const auto word = static_cast<std::uint16_t>(n | (1U << 14U));
    data.push_back(static_cast<std::uint8_t>(word & 0xFFU));
    data.push_back(static_cast<std::uint8_t>(word >> 8U));
    for (const float r : rec.ranges) {
      const auto v = static_cast<std::uint16_t>(r > 0.0F && r < 8.18F ? r * 1000.0F : 0x1FFF);
      data.push_back(static_cast<std::uint8_t>(v & 0xFFU));
      data.push_back(static_cast<std::uint8_t>(v >> 8U));
    }
    data.push_back(0x10);
    std::vector<std::uint8_t> t(nbvscout::sick::kMaxTelegramBytes);
    t.resize(nbvscout::sick::encode_telegram(nbvscout::sick::kLmsToHost, 0xB0, data, t));
    telegrams.push_back(std::move(t));
  }
  auto framer = std::make_unique<nbvscout::sick::TelegramFramer>();
  auto scan = std::make_unique<nbvscout::sick::LmsScan>();
  auto server = std::make_unique<nbvscout::sensor_server::SickSensorServer>(nbvscout::sensor_server::ServerConfig{});
  std::size_t i = 0;
  for (auto _ : state) {
    framer->feed(telegrams[i], [&](nbvscout::sick::TelegramFramer::Event, const nbvscout::sick::TelegramView& v) {
      if (nbvscout::sick::decode_measured_values(v, scan->header, scan->scan.range) != nbvscout::sick::DecodeStatus::kOk) return;
      scan->scan.count = scan->header.count;
      scan->scan.angle_min = -1.5707964F;
      scan->scan.angle_increment = static_cast<float>(3.14159265358979 / (scan->header.count - 1));
      server->on_scan(*scan);
    });
    i = (i + 1) % telegrams.size();
  }
  benchmark::DoNotOptimize(server->counters().served);
  state.counters["scans"] = static_cast<double>(server->counters().served);
}
BENCHMARK(BM_DecodeAndFit)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
