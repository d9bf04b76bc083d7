// Figures of the nbvscout-onboard program itself, run as the robot runs it
// (mlockall and SCHED_FIFO when permitted), against the real emulators: the
// LMS emulator replaying a real CARMEN log (csail, 361 beams, 37.5 scans/s)
// at 500 kbaud on a pty, the drive emulator program on the virtual CAN bus,
// and the base's end of the link over loopback TCP in this process.
//
// BM_OnboardRss/1 and /0: resident memory (VmRSS of /proc/PID/status) once
//   streaming (the initialisation figure), the largest seen while
//   streaming, and at the end, with mlockall as robot.yaml asks (/1: every
//   mapped page is resident from the start) and without it (/0: pages
//   become resident as they are first touched, so growth would show). The
//   requirement is end == initialised within one page per thread. Runs
//   --rss_seconds=S (default 600, the 10-minute check; shorter for a look).
// BM_OnboardCpuShare/30 and /0: the program's CPU time (user + system from
//   /proc/PID/stat) per second of wall time, in % of one core, with the
//   sensor server at 30 scans/s and at every scan (continuous), polylines
//   fitted for each. Runs --cpu_seconds=S (default 30).
// Both print their figures; nothing is asserted.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "tests/onboard/app/onboard_rig.hpp"

namespace {

using nbvscout::onboard_test::Child;
using nbvscout::onboard_test::OnboardRig;
using nbvscout::onboard_test::RigOptions;

double g_rss_seconds = 600.0;
double g_cpu_seconds = 30.0;

struct ProcStatus {
  long rss_kb = -1;
  long threads = -1;
};

ProcStatus proc_status(pid_t pid) {
  ProcStatus s;
  std::ifstream in("/proc/" + std::to_string(pid) + "/status");
  std::string key;
  while (in >> key) {
    if (key == "VmRSS:") in >> s.rss_kb;
    if (key == "Threads:") in >> s.threads;
    in.ignore(1 << 12, '\n');
  }
  return s;
}

// utime + stime of the process, seconds.
double proc_cpu_s(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  std::getline(in, line);
  const auto close = line.rfind(')');
  if (close == std::string::npos) return -1.0;
  std::istringstream rest(line.substr(close + 2));
  std::string field;
  unsigned long long utime = 0;
  unsigned long long stime = 0;
  for (int i = 3; i <= 15 && rest >> field; ++i) {
    if (i == 14) utime = std::stoull(field);
    if (i == 15) stime = std::stoull(field);
  }
  return static_cast<double>(utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

// The rig and the program, streaming; false (with the reason) if it did not come up.
bool start(OnboardRig& rig, Child& program, const std::string& mode, bool lock_memory, std::string& error) {
  RigOptions o;
  o.lms_args = {"--carmen", std::string(NBVSCOUT_DATA_DIR) + "/carmen/csail-corrected.log.gz"};
  o.drives_in_process = false;
  o.sched_fifo = true;
  o.extra_sick = "  server:\n    mode: " + mode + "\n";
  o.scan_queue = 8;
  if (!rig.start(o, error)) return false;
  // As the robot runs: lock memory when permitted.
  {
    std::ifstream in(rig.config_path());
    std::stringstream text;
    text << in.rdbuf();
    std::string y = text.str();
    const auto at = y.find("  mlockall: false");
    if (at != std::string::npos && lock_memory) y.replace(at, 17, "  mlockall: true");
    std::ofstream(rig.config_path()) << y;
  }
  if (!program.start({NBVSCOUT_ONBOARD, "--config", rig.config_path()}, true)) {
    error = "cannot start nbvscout-onboard";
    return false;
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(30);
  while (std::chrono::steady_clock::now() < deadline) {
    if (program.wait(0.0)) {
      error = "nbvscout-onboard exited: " + program.output();
      return false;
    }
    if (rig.link_base.model_count() >= 40) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  error = "no models within 30 s";
  return false;
}

void BM_OnboardRss(benchmark::State& state) {
  for (auto _ : state) {
    OnboardRig rig;
    Child program;
    std::string error;
    if (!start(rig, program, "continuous", state.range(0) == 1, error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    std::this_thread::sleep_for(std::chrono::seconds(2));
    const ProcStatus init = proc_status(program.pid());
    long max_kb = init.rss_kb;
    const std::size_t models0 = rig.link_base.model_count();
    const auto t0 = std::chrono::steady_clock::now();
    while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < g_rss_seconds) {
      std::this_thread::sleep_for(std::chrono::seconds(1));
      const ProcStatus now = proc_status(program.pid());
      if (now.rss_kb > max_kb) max_kb = now.rss_kb;
      if (program.wait(0.0)) break;
    }
    const ProcStatus end = proc_status(program.pid());
    const double streamed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double models_per_s = static_cast<double>(rig.link_base.model_count() - models0) / streamed_s;
    program.stop(SIGTERM);
    const long page_kb = ::sysconf(_SC_PAGESIZE) / 1024;
    const long growth = end.rss_kb - init.rss_kb;
    const bool within = growth <= init.threads * page_kb && growth >= -init.threads * page_kb;
    state.counters["rss_init_kB"] = static_cast<double>(init.rss_kb);
    state.counters["rss_end_kB"] = static_cast<double>(end.rss_kb);
    state.counters["rss_max_kB"] = static_cast<double>(max_kb);
    state.counters["growth_kB"] = static_cast<double>(growth);
    state.counters["threads"] = static_cast<double>(init.threads);
    state.counters["streamed_s"] = streamed_s;
    state.counters["models_per_s"] = models_per_s;
    std::printf("[ onboard ] RSS (%s): %ld kB once streaming, %ld kB after %.0f s (max %ld kB): growth %ld kB, "
                "allowed +-%ld kB (%ld thread(s) x %ld kB page): %s; %.1f models/s reached the base\n",
                state.range(0) == 1 ? "mlockall" : "no mlockall", init.rss_kb, end.rss_kb, streamed_s, max_kb, growth, init.threads * page_kb, init.threads, page_kb,
                within ? "within" : "NOT within", models_per_s);
  }
}
BENCHMARK(BM_OnboardRss)->Arg(1)->Arg(0)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

void BM_OnboardCpuShare(benchmark::State& state) {
  const std::string mode = state.range(0) == 0 ? "continuous" : "rate:" + std::to_string(state.range(0));
  for (auto _ : state) {
    OnboardRig rig;
    Child program;
    std::string error;
    if (!start(rig, program, mode, true, error)) {
      state.SkipWithError(error.c_str());
      return;
    }
    std::this_thread::sleep_for(std::chrono::seconds(1));
    const double cpu0 = proc_cpu_s(program.pid());
    const std::size_t models0 = rig.link_base.model_count();
    const auto t0 = std::chrono::steady_clock::now();
    std::this_thread::sleep_for(std::chrono::duration<double>(g_cpu_seconds));
    const double cpu = proc_cpu_s(program.pid()) - cpu0;
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const double models_per_s = static_cast<double>(rig.link_base.model_count() - models0) / wall;
    program.stop(SIGTERM);
    state.counters["cpu_pct_core"] = 100.0 * cpu / wall;
    state.counters["models_per_s"] = models_per_s;
    std::printf("[ onboard ] CPU share (%s, fitting every scan served): %.2f %% of one core over %.0f s, "
                "%.1f models/s to the base\n",
                mode.c_str(), 100.0 * cpu / wall, wall, models_per_s);
  }
}
BENCHMARK(BM_OnboardCpuShare)->Arg(30)->Arg(0)->Iterations(1)->Unit(benchmark::kSecond)->UseRealTime();

// Takes --rss_seconds=S and --cpu_seconds=S out of argv.
void take_flags(int& argc, char** argv) {
  int out = 1;
  for (int i = 1; i < argc; ++i) {
    const char* a = argv[i];
    if (std::strncmp(a, "--rss_seconds=", 14) == 0) {
      g_rss_seconds = std::atof(a + 14);
    } else if (std::strncmp(a, "--cpu_seconds=", 14) == 0) {
      g_cpu_seconds = std::atof(a + 14);
    } else {
      argv[out++] = argv[i];
    }
  }
  argc = out;
}

}  // namespace

int main(int argc, char** argv) {
  take_flags(argc, argv);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
