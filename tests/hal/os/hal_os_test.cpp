// hal/os: the timerfd keeps its grid and reports missed periods, the
// signalfd turns a signal into a readable descriptor and restores the mask,
// the poller ignores absent descriptors, the real-time set-up reports what
// it could not do, and the log output never waits on a full pipe or socket.
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstdlib>
#include <string>
#include <csignal>

#include "hal/os/monotonic_clock.hpp"
#include "hal/os/nonblocking_output.hpp"
#include "hal/os/poller.hpp"
#include "hal/os/realtime_setup.hpp"
#include "hal/os/signal_fd.hpp"
#include "hal/os/timer_fd.hpp"

namespace nbvscout::hal::os {
namespace {

TEST(TimerFd, ExpiresOnItsGridAndCountsMissedPeriods) {
  TimerFd t;
  ASSERT_EQ(t.open(), TimerFd::Status::kOk);
  std::uint64_t n = 99;
  ASSERT_EQ(t.read_expirations(n), TimerFd::Status::kOk);
  EXPECT_EQ(n, 0U) << "not armed yet";
  const std::int64_t period = 5'000'000;
  const std::int64_t first = now_ns() + period;
  ASSERT_EQ(t.start(first, period), TimerFd::Status::kOk);
  Poller p;
  std::size_t slot = 0;
  ASSERT_EQ(p.add(t.fd(), POLLIN, slot), Poller::Status::kReady);
  ASSERT_EQ(p.wait(1000), Poller::Status::kReady);
  const std::int64_t woke = now_ns();
  EXPECT_GE(woke, first);
  ASSERT_EQ(t.read_expirations(n), TimerFd::Status::kOk);
  EXPECT_GE(n, 1U);
  // Sleep through about four periods: they are reported at once.
  ::usleep(21'000);
  ASSERT_EQ(t.read_expirations(n), TimerFd::Status::kOk);
  EXPECT_GE(n, 3U);
  EXPECT_LE(n, 6U);
  ASSERT_EQ(t.stop(), TimerFd::Status::kOk);
  EXPECT_EQ(t.start(first, 0), TimerFd::Status::kSystemError);
  t.close();
  EXPECT_EQ(t.read_expirations(n), TimerFd::Status::kNotOpen);
}

bool blocked(int sig) {
  sigset_t now;
  pthread_sigmask(SIG_SETMASK, nullptr, &now);
  return sigismember(&now, sig) == 1;
}

TEST(SignalFd, DeliversTheSignalAsDataAndRestoresTheMask) {
  ASSERT_FALSE(blocked(SIGUSR2));
  {
    SignalFd s;
    ASSERT_EQ(s.open({SIGUSR2}), SignalFd::Status::kOk);
    EXPECT_TRUE(blocked(SIGUSR2));
    int sig = -1;
    ASSERT_EQ(s.read(sig), SignalFd::Status::kOk);
    EXPECT_EQ(sig, 0) << "nothing pending";
    ASSERT_EQ(::pthread_kill(::pthread_self(), SIGUSR2), 0);
    Poller p;
    std::size_t slot = 0;
    ASSERT_EQ(p.add(s.fd(), POLLIN, slot), Poller::Status::kReady);
    ASSERT_EQ(p.wait(1000), Poller::Status::kReady);
    EXPECT_TRUE(p.readable(slot));
    ASSERT_EQ(s.read(sig), SignalFd::Status::kOk);
    EXPECT_EQ(sig, SIGUSR2);
  }
  EXPECT_FALSE(blocked(SIGUSR2));
}

TEST(Poller, IgnoresAbsentDescriptorsAndTimesOut) {
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  Poller p;
  std::size_t absent = 0;
  std::size_t pipe_slot = 0;
  ASSERT_EQ(p.add(-1, POLLIN, absent), Poller::Status::kReady);
  ASSERT_EQ(p.add(fds[0], POLLIN, pipe_slot), Poller::Status::kReady);
  EXPECT_EQ(p.wait(10), Poller::Status::kTimeout);
  ASSERT_EQ(::write(fds[1], "x", 1), 1);
  EXPECT_EQ(p.wait(1000), Poller::Status::kReady);
  EXPECT_TRUE(p.readable(pipe_slot));
  EXPECT_FALSE(p.readable(absent));
  EXPECT_EQ(p.revents(7), 0);
  for (std::size_t i = p.size(); i < Poller::kMaxFds; ++i) ASSERT_EQ(p.add(-1, 0, absent), Poller::Status::kReady);
  EXPECT_EQ(p.add(-1, 0, absent), Poller::Status::kFull);
  ::close(fds[0]);
  ::close(fds[1]);
}

TEST(RealtimeSetup, DoesOnlyWhatIsAskedAndReportsRefusals) {
  const RealtimeOutcome none = apply_realtime(RealtimeRequest{});
  EXPECT_EQ(none.affinity, RealtimeResult::kNotAsked);
  EXPECT_EQ(none.lock_memory, RealtimeResult::kNotAsked);
  EXPECT_EQ(none.sched_fifo, RealtimeResult::kNotAsked);

  cpu_set_t before;
  ASSERT_EQ(::sched_getaffinity(0, sizeof(before), &before), 0);
  RealtimeRequest bad;
  bad.cpu = 1000;  // no such CPU here
  const RealtimeOutcome refused = apply_realtime(bad);
  EXPECT_EQ(refused.affinity, RealtimeResult::kRefused);
  EXPECT_EQ(refused.affinity_errno, EINVAL);

  RealtimeRequest pin;
  pin.cpu = ::sched_getcpu();
  EXPECT_EQ(apply_realtime(pin).affinity, RealtimeResult::kApplied);
  cpu_set_t after;
  ASSERT_EQ(::sched_getaffinity(0, sizeof(after), &after), 0);
  EXPECT_EQ(CPU_COUNT(&after), 1);
  ASSERT_EQ(::sched_setaffinity(0, sizeof(before), &before), 0);

  // SCHED_FIFO at priority 0 is invalid whatever the privileges: refused, and
  // the thread stays where it was.
  RealtimeRequest fifo;
  fifo.sched_fifo = true;
  fifo.priority = 0;
  const RealtimeOutcome f = apply_realtime(fifo);
  EXPECT_EQ(f.sched_fifo, RealtimeResult::kRefused);
  EXPECT_EQ(f.sched_errno, EINVAL);
  EXPECT_EQ(current_policy(), SCHED_OTHER);
  EXPECT_STREQ(describe(RealtimeResult::kRefused), "refused");
}

// Writes until the output takes nothing more; the bytes written. It must
// never wait: a full pipe or socket makes write() return 0.
std::size_t fill(NonBlockingOutput& out) {
  const std::array<char, 1024> chunk{};
  std::size_t total = 0;
  for (int i = 0; i < 100000; ++i) {
    const std::size_t n = out.write(chunk);
    if (n == 0) return total;
    total += n;
  }
  return total;
}

TEST(NonBlockingOutput, AFullPipeOrSocketNeverBlocksAndTheSharedFlagsStay) {
  int p[2];
  ASSERT_EQ(::pipe(p), 0);
  NonBlockingOutput pipe_out;
  ASSERT_TRUE(pipe_out.open(p[1]));
  EXPECT_EQ(pipe_out.kind(), NonBlockingOutput::Kind::kReopened);
  EXPECT_EQ(pipe_out.write(std::string_view("line\n")), 5U);
  std::array<char, 16> got{};
  ASSERT_EQ(::read(p[0], got.data(), got.size()), 5);
  EXPECT_EQ(std::string(got.data(), 5), "line\n");
  const std::int64_t t0 = now_ns();
  EXPECT_GE(fill(pipe_out), 4096U) << "it wrote until the pipe was full";
  EXPECT_EQ(pipe_out.write(std::string_view("more\n")), 0U) << "full: nothing, at once";
  EXPECT_LT(now_ns() - t0, 2'000'000'000) << "no wait";
  EXPECT_EQ(::fcntl(p[1], F_GETFL) & O_NONBLOCK, 0) << "the shared descriptor stays blocking";
  ::close(p[0]);
  ::close(p[1]);

  int sv[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, sv), 0);
  NonBlockingOutput socket_out;
  ASSERT_TRUE(socket_out.open(sv[0]));
  EXPECT_EQ(socket_out.kind(), NonBlockingOutput::Kind::kSocket);
  EXPECT_GT(fill(socket_out), 0U);
  EXPECT_EQ(socket_out.write(std::string_view("more\n")), 0U);
  EXPECT_EQ(::fcntl(sv[0], F_GETFL) & O_NONBLOCK, 0);
  ::close(sv[0]);
  ::close(sv[1]);

  char name[] = "/tmp/nbv-log-XXXXXX";
  const int f = ::mkstemp(name);
  ASSERT_GE(f, 0);
  NonBlockingOutput file_out;
  ASSERT_TRUE(file_out.open(f));
  EXPECT_EQ(file_out.kind(), NonBlockingOutput::Kind::kFile);
  EXPECT_EQ(file_out.write(std::string_view("a\n")), 2U);
  EXPECT_EQ(::lseek(f, 0, SEEK_CUR), 2) << "the file's own offset moves on";
  ::close(f);
  ::unlink(name);
  NonBlockingOutput closed;
  EXPECT_FALSE(closed.open(-1));
  EXPECT_EQ(closed.write(std::string_view("x")), 0U);
}

}  // namespace
}  // namespace nbvscout::hal::os
