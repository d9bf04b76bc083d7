// The device locks that keep a second nbvscout-onboard off the robot: the
// serial device's UUCP lock file (live holder named, stale lock of a dead
// process taken over, a foreign file left alone), the CAN interface and
// node set's flock, and TIOCEXCL on the open serial port, including after
// it is closed and reopened.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "hal/can/can_node_lock.hpp"
#include "hal/serial/pty_device.hpp"
#include "hal/serial/serial_port.hpp"
#include "hal/serial/uucp_lock.hpp"

namespace nbvscout {
namespace {

namespace fs = std::filesystem;
using hal::can::CanNodeLock;
using hal::serial::UucpLock;

class LockDir : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/nbv-lock-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }

  [[nodiscard]] std::string text_of(const fs::path& p) const {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  }

  fs::path dir_;
};

std::string pid_text(pid_t pid) {
  std::array<char, 16> t{};
  std::snprintf(t.data(), t.size(), "%10d\n", static_cast<int>(pid));
  return t.data();
}

// Under qemu-user (the aarch64 cross tests) a forked child that exits
// hangs in the emulator's fork emulation and the test never ends; these
// tests run natively on the x86-64 and i686 builds.
bool under_qemu_user() { return std::getenv("NBVSCOUT_UNDER_QEMU_USER") != nullptr; }
constexpr const char* kQemuFork = "qemu-user: a forked child that exits hangs in the emulator; run natively";

// A process that is alive until killed.
pid_t live_process() {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::pause();
    ::_exit(0);
  }
  return pid;
}

// The PID of a process that has exited and been reaped.
pid_t dead_pid() {
  const pid_t pid = ::fork();
  if (pid == 0) ::_exit(0);
  int st = 0;
  ::waitpid(pid, &st, 0);
  return pid;
}

TEST(UucpLockName, FollowsTheConvention) {
  EXPECT_EQ(UucpLock::lock_name("/dev/ttyS0"), "LCK..ttyS0");
  EXPECT_EQ(UucpLock::lock_name("/dev/ttyUSB1"), "LCK..ttyUSB1");
  EXPECT_EQ(UucpLock::lock_name("/dev/serial/by-id/usb-FTDI_X-if00"), "LCK..serial_by-id_usb-FTDI_X-if00");
  EXPECT_EQ(UucpLock::lock_name("/tmp/lms0"), "LCK..tmp_lms0");
}

TEST_F(LockDir, UucpLockHoldsTheOwnPidInTenDigitsAndGoesOnRelease) {
  UucpLock lock;
  ASSERT_EQ(lock.acquire(dir_, "/dev/ttyS7"), UucpLock::Status::kOk) << std::strerror(lock.last_error());
  EXPECT_EQ(lock.path(), dir_ / "LCK..ttyS7");
  EXPECT_EQ(text_of(lock.path()), pid_text(::getpid()));
  EXPECT_EQ(text_of(lock.path()).size(), 11U);
  EXPECT_EQ(lock.stale_pid(), 0);
  lock.release();
  EXPECT_FALSE(fs::exists(dir_ / "LCK..ttyS7"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_), fs::directory_iterator()), 0) << "no temporary left";
}

TEST_F(LockDir, UucpLockOfALiveProcessIsHeldAndNamed) {
  if (under_qemu_user()) GTEST_SKIP() << kQemuFork;
  const pid_t holder = live_process();
  ASSERT_GT(holder, 0);
  std::ofstream(dir_ / "LCK..ttyS7") << pid_text(holder);
  UucpLock lock;
  EXPECT_EQ(lock.acquire(dir_, "/dev/ttyS7"), UucpLock::Status::kHeld);
  EXPECT_EQ(lock.holder_pid(), holder);
  EXPECT_FALSE(lock.held());
  lock.release();
  EXPECT_EQ(text_of(dir_ / "LCK..ttyS7"), pid_text(holder)) << "the holder's lock stays";
  ::kill(holder, SIGKILL);
  int st = 0;
  ::waitpid(holder, &st, 0);
}

TEST_F(LockDir, UucpLockOfADeadProcessIsTakenOver) {
  if (under_qemu_user()) GTEST_SKIP() << kQemuFork;
  const pid_t gone = dead_pid();
  std::ofstream(dir_ / "LCK..ttyS7") << pid_text(gone);
  UucpLock lock;
  ASSERT_EQ(lock.acquire(dir_, "/dev/ttyS7"), UucpLock::Status::kOk) << std::strerror(lock.last_error());
  EXPECT_EQ(lock.stale_pid(), gone);
  EXPECT_EQ(text_of(dir_ / "LCK..ttyS7"), pid_text(::getpid()));
  // Another writer's layout: no padding.
  lock.release();
  std::ofstream(dir_ / "LCK..ttyS7") << gone << "\n";
  EXPECT_EQ(lock.acquire(dir_, "/dev/ttyS7"), UucpLock::Status::kOk);
}

// A program killed by SIGKILL whose parent has not reaped it yet is a
// zombie: kill(pid, 0) still succeeds, but it holds nothing any more.
TEST_F(LockDir, UucpLockOfAZombieIsTakenOver) {
  if (under_qemu_user()) GTEST_SKIP() << kQemuFork;
  const pid_t zombie = ::fork();
  if (zombie == 0) ::_exit(0);
  ASSERT_GT(zombie, 0);
  // Until it is a zombie (not reaped: no waitpid yet).
  for (int i = 0; i < 200 && text_of("/proc/" + std::to_string(zombie) + "/stat").find(") Z") == std::string::npos;
       ++i) {
    ::usleep(5000);
  }
  ASSERT_EQ(::kill(zombie, 0), 0) << "still there, as a zombie";
  std::ofstream(dir_ / "LCK..ttyS7") << pid_text(zombie);
  UucpLock lock;
  EXPECT_EQ(lock.acquire(dir_, "/dev/ttyS7"), UucpLock::Status::kOk);
  EXPECT_EQ(lock.stale_pid(), zombie);
  int st = 0;
  ::waitpid(zombie, &st, 0);
}

TEST_F(LockDir, UucpLockLeavesAFileWithoutAPidAlone) {
  std::ofstream(dir_ / "LCK..ttyS7") << "not a pid\n";
  UucpLock lock;
  EXPECT_EQ(lock.acquire(dir_, "/dev/ttyS7"), UucpLock::Status::kUnreadable);
  EXPECT_EQ(text_of(dir_ / "LCK..ttyS7"), "not a pid\n");
  EXPECT_EQ(lock.acquire(dir_ / "absent", "/dev/ttyS7"), UucpLock::Status::kError);
  EXPECT_EQ(lock.last_error(), ENOENT);
}

TEST_F(LockDir, CanNodeLockIsOnePerInterfaceAndNodeSet) {
  const std::array<std::uint8_t, 2> nodes{2, 1};
  const std::array<std::uint8_t, 2> others{3, 4};
  EXPECT_EQ(CanNodeLock::lock_name("can0", nodes), "nbvscout-can-can0-1-2.lock");
  CanNodeLock first;
  ASSERT_EQ(first.acquire(dir_, "can0", nodes), CanNodeLock::Status::kOk) << std::strerror(first.last_error());
  EXPECT_EQ(text_of(dir_ / "nbvscout-can-can0-1-2.lock"), pid_text(::getpid()));
  // flock is per open file, so a second lock in this process is refused as another process's would be.
  CanNodeLock second;
  EXPECT_EQ(second.acquire(dir_, "can0", std::array<std::uint8_t, 2>{1, 2}), CanNodeLock::Status::kHeld);
  EXPECT_EQ(second.holder_pid(), ::getpid());
  CanNodeLock other_nodes;
  EXPECT_EQ(other_nodes.acquire(dir_, "can0", others), CanNodeLock::Status::kOk);
  CanNodeLock other_bus;
  EXPECT_EQ(other_bus.acquire(dir_, "nbvscout", nodes), CanNodeLock::Status::kOk);
  first.release();
  EXPECT_FALSE(fs::exists(dir_ / "nbvscout-can-can0-1-2.lock"));
  EXPECT_EQ(second.acquire(dir_, "can0", nodes), CanNodeLock::Status::kOk);
}

TEST_F(LockDir, CanNodeLockOfAProcessThatDiedIsFree) {
  if (under_qemu_user()) GTEST_SKIP() << kQemuFork;
  const std::array<std::uint8_t, 2> nodes{1, 2};
  const pid_t child = ::fork();
  if (child == 0) {
    CanNodeLock lock;
    const bool ok = lock.acquire(dir_, "can0", nodes) == CanNodeLock::Status::kOk;
    ::_exit(ok ? 0 : 1);  // no release: as if killed
  }
  int st = 0;
  ASSERT_EQ(::waitpid(child, &st, 0), child);
  ASSERT_TRUE(WIFEXITED(st) && WEXITSTATUS(st) == 0);
  EXPECT_EQ(text_of(dir_ / "nbvscout-can-can0-1-2.lock"), pid_text(child)) << "left behind";
  CanNodeLock lock;
  EXPECT_EQ(lock.acquire(dir_, "can0", nodes), CanNodeLock::Status::kOk);
  EXPECT_EQ(text_of(dir_ / "nbvscout-can-can0-1-2.lock"), pid_text(::getpid()));
}

// errno of open(2) of `path` by another process without CAP_SYS_ADMIN
// (this one drops to nobody first when it runs as root); 0 if it opened.
// -1: the test cannot drop privileges here.
int open_errno_elsewhere(const std::string& path) {
  const pid_t child = ::fork();
  if (child == 0) {
    if (::geteuid() == 0 && (::setgid(65534) != 0 || ::setuid(65534) != 0)) ::_exit(255);
    const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK);
    ::_exit(fd >= 0 ? 0 : (errno & 0x7f));
  }
  int st = 0;
  ::waitpid(child, &st, 0);
  if (!WIFEXITED(st) || WEXITSTATUS(st) == 255) return -1;
  return WEXITSTATUS(st);
}

TEST(SerialPortExclusive, NoOtherProcessOpensTheTtyWhileItIsOpenAndAfterwardsAnyMay) {
  if (under_qemu_user()) GTEST_SKIP() << kQemuFork;
  hal::serial::PtyDevice pty;
  std::string error;
  ASSERT_TRUE(pty.open("", error)) << error;
  ASSERT_EQ(::chmod(pty.slave_path().c_str(), 0666), 0);
  if (open_errno_elsewhere(pty.slave_path()) != 0) GTEST_SKIP() << "cannot open the pty from a second uid here";
  hal::serial::SerialPort port;
  ASSERT_EQ(port.open(pty.slave_path(), 9600), hal::serial::SerialStatus::kOk);
  EXPECT_EQ(open_errno_elsewhere(pty.slave_path()), EBUSY) << "TIOCEXCL";
  port.close();
  // A pseudo-terminal keeps the flag while its master is open: close() must clear it.
  EXPECT_EQ(open_errno_elsewhere(pty.slave_path()), 0);
  ASSERT_EQ(port.open(pty.slave_path(), 9600), hal::serial::SerialStatus::kOk) << "the port's own reopen";
  EXPECT_EQ(open_errno_elsewhere(pty.slave_path()), EBUSY);
}

}  // namespace
}  // namespace nbvscout
