// The offboard journal's cost: append + fdatasync of one record (what every
// received local model costs the NBV process before it may be acked), for a
// typical LocalModel payload (300 B, about the CARMEN logs' mean frame, see
// the README's bandwidth table) and the largest one the link can carry; and
// Journal::open() replaying the journal of a long exploration.
//
// fdatasync on tmpfs costs nothing, so the journal lives on a real disk:
// a fresh directory under --journal_dir (default: the current directory),
// removed afterwards. Figures: records/s and bytes/s (Google Benchmark
// counters).
#include <benchmark/benchmark.h>
#include <stdlib.h>

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "hal/fs/append_file.hpp"
#include "offboard/journal/journal.hpp"
#include "offboard/journal/journal_record.hpp"
#include "offboard_link/local_model.hpp"

namespace {

using nbvscout::journal::Journal;
using nbvscout::journal::Record;
using nbvscout::journal::RecordType;
using nbvscout::journal::ReplayReport;

std::vector<std::uint8_t> payload(std::size_t n) {
  std::vector<std::uint8_t> p(n);
  for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<std::uint8_t>(i * 13U);
  return p;
}

void append_durable(benchmark::State& state, const std::filesystem::path& dir) {
  const auto path = dir / ("append-" + std::to_string(state.range(0)));
  std::filesystem::remove(path);
  std::vector<Record> replayed;
  ReplayReport report;
  std::string error;
  std::optional<Journal> j = Journal::open(path, replayed, report, error);
  if (!j) {
    state.SkipWithError(error.c_str());
    return;
  }
  const std::vector<std::uint8_t> p = payload(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    if (!j->append(RecordType::kLocalModel, p, error)) {
      state.SkipWithError(error.c_str());
      break;
    }
  }
  state.counters["records/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations()) * state.range(0));
  j.reset();
  std::filesystem::remove(path);
}

// append_all() of range(0) records of 300 B with one fdatasync (group commit).
void append_group(benchmark::State& state, const std::filesystem::path& dir) {
  const auto path = dir / "group";
  std::filesystem::remove(path);
  std::vector<Record> replayed;
  ReplayReport report;
  std::string error;
  std::optional<Journal> j = Journal::open(path, replayed, report, error);
  if (!j) {
    state.SkipWithError(error.c_str());
    return;
  }
  const std::vector<Record> group(static_cast<std::size_t>(state.range(0)), Record{RecordType::kLocalModel, payload(300)});
  for (auto _ : state) {
    if (!j->append_all(group, error)) {
      state.SkipWithError(error.c_str());
      break;
    }
  }
  state.counters["records/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * state.range(0)), benchmark::Counter::kIsRate);
  j.reset();
  std::filesystem::remove(path);
}

// open() of a journal of range(0) records of 300 B (a 30-minute streamed
// exploration at 5 scans/s is 9000 models). The file is written in one
// piece: only the replay is measured.
void replay(benchmark::State& state, const std::filesystem::path& dir) {
  const auto path = dir / "replay";
  std::filesystem::remove(path);
  const std::vector<std::uint8_t> p = payload(300);
  std::vector<std::uint8_t> bytes;
  for (std::int64_t i = 0; i < state.range(0); ++i) {
    if (!nbvscout::journal::encode_record(static_cast<std::uint8_t>(RecordType::kLocalModel), p, bytes)) return;
  }
  nbvscout::hal::fs::AppendFile f;
  if (f.open(path) != nbvscout::hal::fs::FileStatus::kOk ||
      f.append(bytes) != nbvscout::hal::fs::FileStatus::kOk) {
    state.SkipWithError("cannot write the journal");
    return;
  }
  for (auto _ : state) {
    std::vector<Record> replayed;
    ReplayReport report;
    std::string error;
    std::optional<Journal> j = Journal::open(path, replayed, report, error);
    if (!j || replayed.size() != static_cast<std::size_t>(state.range(0))) {
      state.SkipWithError(error.empty() ? "replayed the wrong number of records" : error.c_str());
      break;
    }
    benchmark::DoNotOptimize(replayed.data());
  }
  state.counters["records/s"] =
      benchmark::Counter(static_cast<double>(state.iterations() * state.range(0)), benchmark::Counter::kIsRate);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
  std::filesystem::remove(path);
}

}  // namespace

int main(int argc, char** argv) {
  std::filesystem::path base = std::filesystem::current_path();
  std::vector<char*> rest;
  constexpr std::string_view kFlag = "--journal_dir=";
  for (int i = 0; i < argc; ++i) {
    if (std::string_view(argv[i]).starts_with(kFlag)) {
      base = argv[i] + kFlag.size();
    } else {
      rest.push_back(argv[i]);
    }
  }
  std::string pattern = (base / "nbvscout-journal-bench-XXXXXX").string();
  if (::mkdtemp(pattern.data()) == nullptr) {
    std::perror(pattern.c_str());
    return 1;
  }
  const std::filesystem::path dir = pattern;
  benchmark::RegisterBenchmark("BM_AppendDurable", [&dir](benchmark::State& s) { append_durable(s, dir); })
      ->Arg(300)
      ->Arg(static_cast<std::int64_t>(nbvscout::link::max_local_model_bytes()))
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_AppendGroup", [&dir](benchmark::State& s) { append_group(s, dir); })
      ->Arg(10)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  benchmark::RegisterBenchmark("BM_Replay", [&dir](benchmark::State& s) { replay(s, dir); })
      ->Arg(9000)
      ->UseRealTime()
      ->Unit(benchmark::kMillisecond);
  int n = static_cast<int>(rest.size());
  benchmark::Initialize(&n, rest.data());
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::error_code ec;
  std::filesystem::remove_all(dir, ec);
  return 0;
}
