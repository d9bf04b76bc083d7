// The journal on real files: round trip, a torn last record cut at every
// byte, flipped bits at the end and in the middle, reopening, a failed
// append, unknown record types, and a real crash: a child process appends
// in a loop and is SIGKILLed, and every record it was told is durable is
// replayed, in order, with no corrupt record.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "hal/fs/append_file.hpp"
#include "hal/fs/read_whole_file.hpp"
#include "offboard/journal/journal.hpp"
#include "offboard/journal/journal_record.hpp"
#include "tests/support/temp_dir.hpp"

namespace nbvscout::journal {
namespace {

using Bytes = std::vector<std::uint8_t>;

// Record i: type alternating, a length that varies with i, bytes derived from i.
Bytes payload_of(std::uint32_t i) {
  Bytes p(5 + (i * 37U) % 300U);
  for (std::size_t k = 0; k < p.size(); ++k) p[k] = static_cast<std::uint8_t>(i * 31U + k);
  p[0] = static_cast<std::uint8_t>(i);
  p[1] = static_cast<std::uint8_t>(i >> 8U);
  p[2] = static_cast<std::uint8_t>(i >> 16U);
  return p;
}
RecordType type_of(std::uint32_t i) { return i % 3 == 0 ? RecordType::kSession : RecordType::kLocalModel; }

void expect_records(const std::vector<Record>& got, std::uint32_t count) {
  ASSERT_EQ(got.size(), count);
  for (std::uint32_t i = 0; i < count; ++i) {
    EXPECT_EQ(got[i].type, type_of(i)) << i;
    EXPECT_EQ(got[i].payload, payload_of(i)) << i;
  }
}

std::optional<Journal> open_journal(const std::filesystem::path& p, std::vector<Record>& replayed,
                                    ReplayReport& report) {
  std::string error;
  std::optional<Journal> j = Journal::open(p, replayed, report, error);
  EXPECT_TRUE(j.has_value()) << error;
  return j;
}

void write(Journal& j, std::uint32_t from, std::uint32_t to) {
  for (std::uint32_t i = from; i < to; ++i) {
    std::string error;
    ASSERT_TRUE(j.append(type_of(i), payload_of(i), error)) << error;
  }
}

Bytes file_bytes(const std::filesystem::path& p) {
  Bytes b;
  int e = 0;
  EXPECT_EQ(hal::fs::read_whole_file(p, b, e), hal::fs::FileStatus::kOk);
  return b;
}

void put_file(const std::filesystem::path& p, std::span<const std::uint8_t> b) {
  std::filesystem::remove(p);
  hal::fs::AppendFile f;
  ASSERT_EQ(f.open(p), hal::fs::FileStatus::kOk);
  ASSERT_EQ(f.append(b), hal::fs::FileStatus::kOk);
}

TEST(Journal, RoundTripAndReopenAppendsAfterTheKeptRecords) {
  journal_test::TempDir dir;
  const auto path = dir / "nbv.journal";
  std::vector<Record> replayed;
  ReplayReport report;
  {
    std::optional<Journal> j = open_journal(path, replayed, report);
    ASSERT_TRUE(j);
    EXPECT_TRUE(replayed.empty());
    EXPECT_EQ(report.records, 0U);
    write(*j, 0, 10);
    EXPECT_EQ(j->records_appended(), 10U);
    EXPECT_EQ(j->bytes(), file_bytes(path).size());
  }
  {
    std::optional<Journal> j = open_journal(path, replayed, report);
    ASSERT_TRUE(j);
    expect_records(replayed, 10);
    EXPECT_EQ(report.records, 10U);
    EXPECT_EQ(report.bytes, file_bytes(path).size());
    EXPECT_EQ(report.dropped_tail_bytes, 0U);
    EXPECT_TRUE(report.tail_error.empty());
    EXPECT_EQ(j->records_appended(), 0U);
    write(*j, 10, 15);
  }
  std::optional<Journal> j = open_journal(path, replayed, report);
  ASSERT_TRUE(j);
  expect_records(replayed, 15);
}

TEST(Journal, ATornLastRecordIsDroppedAtEveryCut) {
  journal_test::TempDir dir;
  const auto full = dir / "full";
  std::size_t last_begin = 0;
  {
    std::vector<Record> replayed;
    ReplayReport report;
    std::optional<Journal> j = open_journal(full, replayed, report);
    ASSERT_TRUE(j);
    write(*j, 0, 4);
    last_begin = static_cast<std::size_t>(j->bytes());
    write(*j, 4, 5);
  }
  const Bytes whole = file_bytes(full);
  const auto path = dir / "cut";
  for (std::size_t cut = last_begin; cut < whole.size(); ++cut) {
    put_file(path, std::span<const std::uint8_t>(whole).first(cut));
    std::vector<Record> replayed;
    ReplayReport report;
    std::optional<Journal> j = open_journal(path, replayed, report);
    ASSERT_TRUE(j) << cut;
    expect_records(replayed, 4);
    EXPECT_EQ(report.dropped_tail_bytes, cut - last_begin) << cut;
    EXPECT_EQ(report.bytes, last_begin);
    EXPECT_EQ(report.tail_error.empty(), cut == last_begin) << cut;
    if (cut > last_begin) {
      EXPECT_NE(report.tail_error.find("at offset " + std::to_string(last_begin)), std::string::npos)
          << report.tail_error;
    }
    EXPECT_EQ(file_bytes(path).size(), last_begin) << "the torn tail is truncated";
    if (cut % 16 != 0 && cut + 1 != whole.size()) continue;  // a sample of cuts: each costs several fdatasyncs
    write(*j, 4, 6);  // appending goes on after the kept records
    j.reset();
    std::optional<Journal> again = open_journal(path, replayed, report);
    expect_records(replayed, 6);
    EXPECT_TRUE(report.tail_error.empty());
  }
}

TEST(Journal, AppendAllKeepsAGroupWithOneSync) {
  journal_test::TempDir dir;
  const auto path = dir / "j";
  std::vector<Record> replayed;
  ReplayReport report;
  std::optional<Journal> j = open_journal(path, replayed, report);
  ASSERT_TRUE(j);
  write(*j, 0, 1);
  std::vector<Record> group;
  for (std::uint32_t i = 1; i < 4; ++i) group.push_back(Record{type_of(i), payload_of(i)});
  std::string error;
  ASSERT_TRUE(j->append_all(group, error)) << error;
  ASSERT_TRUE(j->append_all({}, error)) << error;
  EXPECT_EQ(j->records_appended(), 4U);
  write(*j, 4, 5);
  j.reset();
  j = open_journal(path, replayed, report);
  expect_records(replayed, 5);
}

TEST(Journal, AFlippedBitInTheLastRecordIsDroppedAsCorrupt) {
  journal_test::TempDir dir;
  const auto path = dir / "j";
  std::size_t last_begin = 0;
  {
    std::vector<Record> replayed;
    ReplayReport report;
    std::optional<Journal> j = open_journal(path, replayed, report);
    write(*j, 0, 3);
    last_begin = static_cast<std::size_t>(j->bytes());
    write(*j, 3, 4);
  }
  Bytes b = file_bytes(path);
  b[last_begin + kRecordHeaderBytes + 2] ^= 0x04U;  // inside the payload
  put_file(path, b);
  std::vector<Record> replayed;
  ReplayReport report;
  std::optional<Journal> j = open_journal(path, replayed, report);
  ASSERT_TRUE(j);
  expect_records(replayed, 3);
  EXPECT_EQ(report.dropped_tail_bytes, b.size() - last_begin);
  EXPECT_NE(report.tail_error.find("CRC-32 does not match"), std::string::npos) << report.tail_error;
}

TEST(Journal, DamageInTheMiddleIsRefusedAndNothingIsTruncated) {
  journal_test::TempDir dir;
  const auto path = dir / "j";
  std::size_t second = 0;
  {
    std::vector<Record> replayed;
    ReplayReport report;
    std::optional<Journal> j = open_journal(path, replayed, report);
    write(*j, 0, 1);
    second = static_cast<std::size_t>(j->bytes());
    write(*j, 1, 5);
  }
  Bytes b = file_bytes(path);
  b[second + kRecordHeaderBytes] ^= 0x80U;
  put_file(path, b);
  std::vector<Record> replayed;
  ReplayReport report;
  std::string error;
  EXPECT_FALSE(Journal::open(path, replayed, report, error).has_value());
  EXPECT_NE(error.find("offset " + std::to_string(second)), std::string::npos) << error;
  EXPECT_NE(error.find("not a torn tail"), std::string::npos) << error;
  EXPECT_EQ(file_bytes(path), b) << "the file is left as it was";
}

TEST(Journal, AnUnknownRecordTypeIsRefused) {
  journal_test::TempDir dir;
  const auto path = dir / "j";
  Bytes b;
  ASSERT_TRUE(encode_record(1, Bytes{1}, b));
  ASSERT_TRUE(encode_record(9, Bytes{2}, b));
  put_file(path, b);
  std::vector<Record> replayed;
  ReplayReport report;
  std::string error;
  EXPECT_FALSE(Journal::open(path, replayed, report, error).has_value());
  EXPECT_NE(error.find("unknown type 9"), std::string::npos) << error;
  EXPECT_EQ(file_bytes(path), b);
}

TEST(Journal, OpenFailsWithTheReason) {
  journal_test::TempDir dir;
  std::vector<Record> replayed;
  ReplayReport report;
  std::string error;
  EXPECT_FALSE(Journal::open(dir / "no" / "such" / "dir", replayed, report, error).has_value());
  EXPECT_NE(error.find("No such file or directory"), std::string::npos) << error;
}

// Issue 13: the process printed "journal X: journal X: ...". Every error
// of the journal names its path once, at the front, so its callers add none.
TEST(Journal, EveryErrorNamesThePathOnceAtTheFront) {
  journal_test::TempDir dir;
  const auto once_at_front = [](const std::string& error, const std::filesystem::path& p) {
    const std::string head = "journal " + p.string() + ": ";
    std::size_t n = 0;
    for (std::size_t at = error.find(p.string()); at != std::string::npos; at = error.find(p.string(), at + 1)) ++n;
    EXPECT_EQ(error.rfind(head, 0), 0U) << error;
    EXPECT_EQ(n, 1U) << error;
  };
  std::vector<Record> replayed;
  ReplayReport report;
  std::string error;
  // A directory, and a path whose directory is missing.
  std::filesystem::create_directory(dir / "adir");
  EXPECT_FALSE(Journal::open(dir / "adir", replayed, report, error).has_value());
  once_at_front(error, dir / "adir");
  error.clear();
  EXPECT_FALSE(Journal::open(dir / "no" / "j", replayed, report, error).has_value());
  once_at_front(error, dir / "no" / "j");
  // Damage in the middle.
  const auto damaged = dir / "damaged";
  {
    std::optional<Journal> j = open_journal(damaged, replayed, report);
    ASSERT_TRUE(j);
    write(*j, 0, 3);
  }
  Bytes b = file_bytes(damaged);
  b[record_bytes(payload_of(0).size()) + kRecordHeaderBytes + 1] ^= 0x10U;
  put_file(damaged, b);
  error.clear();
  EXPECT_FALSE(Journal::open(damaged, replayed, report, error).has_value());
  once_at_front(error, damaged);
  // A record too long to append.
  const auto path = dir / "j";
  std::optional<Journal> j = open_journal(path, replayed, report);
  ASSERT_TRUE(j);
  error.clear();
  EXPECT_FALSE(j->append(RecordType::kSession, Bytes(kMaxRecordPayloadBytes + 1), error));
  once_at_front(error, path);
}

TEST(Journal, AFailedAppendLeavesNoTornRecord) {
  journal_test::TempDir dir;
  const auto path = dir / "j";
  std::vector<Record> replayed;
  ReplayReport report;
  std::optional<Journal> j = open_journal(path, replayed, report);
  ASSERT_TRUE(j);
  write(*j, 0, 2);
  const std::uint64_t kept = j->bytes();
  struct rlimit old {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  void (*old_handler)(int) = ::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = old;
  small.rlim_cur = kept + 10;  // the next record gets 10 bytes in, then EFBIG
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  std::string error;
  const bool ok = j->append(type_of(2), payload_of(2), error);
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &old), 0);
  ::signal(SIGXFSZ, old_handler);
  EXPECT_FALSE(ok);
  EXPECT_NE(error.find("write failed"), std::string::npos) << error;
  EXPECT_FALSE(j->failed());
  EXPECT_EQ(file_bytes(path).size(), kept) << "the partial record was cut off";
  EXPECT_EQ(j->records_appended(), 2U);
  write(*j, 2, 4);
  j.reset();
  std::optional<Journal> again = open_journal(path, replayed, report);
  expect_records(replayed, 4);
  EXPECT_TRUE(report.tail_error.empty());
}

// The child appends records forever and, after each append() returns,
// writes the record's index to a pipe: those are the records it may
// acknowledge. The parent kills it with SIGKILL mid-stream.
TEST(Journal, SigkillMidStreamLosesNoDurableRecord) {
  journal_test::TempDir dir;
  const auto path = dir / "j";
  for (int round = 0; round < 3; ++round) {
    std::vector<Record> before;
    ReplayReport report;
    std::uint32_t start = 0;
    {
      std::optional<Journal> j = open_journal(path, before, report);
      ASSERT_TRUE(j);
      start = static_cast<std::uint32_t>(before.size());
    }
    int fds[2];
    ASSERT_EQ(::pipe(fds), 0);
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      ::close(fds[0]);
      std::vector<Record> r;
      ReplayReport rep;
      std::string error;
      std::optional<Journal> j = Journal::open(path, r, rep, error);
      if (!j) ::_exit(2);
      for (std::uint32_t i = static_cast<std::uint32_t>(r.size());; ++i) {
        if (!j->append(type_of(i), payload_of(i), error)) ::_exit(3);
        if (::write(fds[1], &i, sizeof i) != static_cast<ssize_t>(sizeof i)) ::_exit(4);
      }
    }
    ::close(fds[1]);
    // Let it write a number of records that varies by round, then kill it
    // without warning, while it is inside its loop.
    const std::uint32_t wanted = 20U + 17U * static_cast<std::uint32_t>(round);
    std::uint32_t acknowledged = 0;
    std::uint32_t seen = 0;
    std::uint32_t idx = 0;
    while (seen < wanted && ::read(fds[0], &idx, sizeof idx) == static_cast<ssize_t>(sizeof idx)) {
      acknowledged = idx + 1;
      ++seen;
    }
    ASSERT_EQ(::kill(child, SIGKILL), 0);
    // Whatever else it reported before it died is durable too.
    while (::read(fds[0], &idx, sizeof idx) == static_cast<ssize_t>(sizeof idx)) acknowledged = idx + 1;
    ::close(fds[0]);
    int status = 0;
    ASSERT_EQ(::waitpid(child, &status, 0), child);
    ASSERT_TRUE(WIFSIGNALED(status)) << "child exited with " << WEXITSTATUS(status);
    EXPECT_EQ(WTERMSIG(status), SIGKILL);

    std::vector<Record> replayed;
    std::optional<Journal> j = open_journal(path, replayed, report);
    ASSERT_TRUE(j);
    EXPECT_GE(replayed.size(), acknowledged) << "round " << round << ": an acknowledged record was lost";
    EXPECT_GE(acknowledged, start + wanted);
    expect_records(replayed, static_cast<std::uint32_t>(replayed.size()));
    std::printf("[ journal ] round %d: %u acknowledged, %zu replayed, %zu torn tail bytes%s%s\n", round,
                acknowledged, replayed.size(), report.dropped_tail_bytes, report.tail_error.empty() ? "" : ": ",
                report.tail_error.c_str());
  }
}

}  // namespace
}  // namespace nbvscout::journal
