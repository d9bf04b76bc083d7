// hal/fs on real files: AppendFile creates with mode 0600, appends at the
// end (also after a truncate), reports failures with errno, and retries a
// short write (RLIMIT_FSIZE makes the kernel write part of a buffer, then
// refuse with EFBIG). read_whole_file reads every byte and tells a missing
// file by ENOENT.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdint>
#include <vector>

#include "hal/fs/append_file.hpp"
#include "hal/fs/read_whole_file.hpp"
#include "tests/support/temp_dir.hpp"

namespace nbvscout::hal::fs {
namespace {

using Bytes = std::vector<std::uint8_t>;

Bytes read(const std::filesystem::path& p) {
  Bytes out;
  int e = 0;
  EXPECT_EQ(read_whole_file(p, out, e), FileStatus::kOk) << describe(FileStatus::kReadFailed, p.string(), e);
  return out;
}

TEST(AppendFile, CreatesPrivateAndAppendsAtTheEnd) {
  journal_test::TempDir dir;
  const auto path = dir / "log";
  AppendFile f;
  EXPECT_EQ(f.append(Bytes{1}), FileStatus::kNotOpen);
  ASSERT_EQ(f.open(path), FileStatus::kOk) << f.message(FileStatus::kOpenFailed);
  struct stat st {};
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777U, 0600U);
  ASSERT_EQ(f.append(Bytes{1, 2, 3}), FileStatus::kOk);
  ASSERT_EQ(f.append(Bytes{4, 5}), FileStatus::kOk);
  EXPECT_EQ(read(path), (Bytes{1, 2, 3, 4, 5}));
  ASSERT_EQ(f.truncate(2), FileStatus::kOk);
  ASSERT_EQ(f.append(Bytes{9}), FileStatus::kOk);  // O_APPEND: after the cut, not at the old end
  EXPECT_EQ(read(path), (Bytes{1, 2, 9}));
  std::uint64_t size = 0;
  ASSERT_EQ(f.size(size), FileStatus::kOk);
  EXPECT_EQ(size, 3U);

  AppendFile again;  // reopening keeps what is there
  ASSERT_EQ(again.open(path), FileStatus::kOk);
  ASSERT_EQ(again.append(Bytes{7}), FileStatus::kOk);
  EXPECT_EQ(read(path), (Bytes{1, 2, 9, 7}));
  AppendFile moved = std::move(again);
  EXPECT_FALSE(again.is_open());  // NOLINT(bugprone-use-after-move): the moved-from state is the point
  ASSERT_EQ(moved.append(Bytes{8}), FileStatus::kOk);
  EXPECT_EQ(read(path).size(), 5U);
}

TEST(AppendFile, FailuresCarryErrno) {
  journal_test::TempDir dir;
  AppendFile f;
  const auto path = dir / "missing-dir" / "log";
  EXPECT_EQ(f.open(path), FileStatus::kOpenFailed);
  EXPECT_EQ(f.last_error(), ENOENT);
  EXPECT_FALSE(f.is_open());
  const std::string m = f.message(FileStatus::kOpenFailed);
  EXPECT_NE(m.find("cannot open"), std::string::npos) << m;
  EXPECT_NE(m.find("missing-dir"), std::string::npos) << m;
  EXPECT_NE(m.find("No such file or directory"), std::string::npos) << m;
  EXPECT_EQ(f.truncate(0), FileStatus::kNotOpen);

  Bytes out{1, 2};
  int e = 0;
  EXPECT_EQ(read_whole_file(path, out, e), FileStatus::kOpenFailed);
  EXPECT_EQ(e, ENOENT);
  EXPECT_TRUE(out.empty());
  EXPECT_EQ(read_whole_file(dir.path(), out, e), FileStatus::kReadFailed);  // a directory
  EXPECT_EQ(e, EISDIR);
}

TEST(AppendFile, AShortWriteIsContinuedAndAFullFileIsAnError) {
  journal_test::TempDir dir;
  const auto path = dir / "log";
  AppendFile f;
  ASSERT_EQ(f.open(path), FileStatus::kOk);
  struct rlimit old {};
  ASSERT_EQ(::getrlimit(RLIMIT_FSIZE, &old), 0);
  void (*old_handler)(int) = ::signal(SIGXFSZ, SIG_IGN);
  struct rlimit small = old;
  small.rlim_cur = 100;
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &small), 0);
  const Bytes block(60, 0xAB);
  const FileStatus first = f.append(block);
  const FileStatus second = f.append(block);  // 40 bytes fit, then EFBIG
  const int error = f.last_error();
  ASSERT_EQ(::setrlimit(RLIMIT_FSIZE, &old), 0);
  ::signal(SIGXFSZ, old_handler);
  EXPECT_EQ(first, FileStatus::kOk);
  EXPECT_EQ(second, FileStatus::kWriteFailed);
  EXPECT_EQ(error, EFBIG);
  EXPECT_EQ(read(path).size(), 100U) << "the short write was continued up to the limit";
}

TEST(ReadWholeFile, ReadsEveryByteOfALargeFile) {
  journal_test::TempDir dir;
  const auto path = dir / "big";
  AppendFile f;
  ASSERT_EQ(f.open(path), FileStatus::kOk);
  Bytes data(300'000);
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<std::uint8_t>(i * 7U);
  ASSERT_EQ(f.append(data), FileStatus::kOk);
  EXPECT_EQ(read(path), data);
}

}  // namespace
}  // namespace nbvscout::hal::fs
