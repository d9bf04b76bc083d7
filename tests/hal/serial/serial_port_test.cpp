// hal::serial::SerialPort (LibSerial) on a real pseudo-terminal.
#include <gtest/gtest.h>

#include <cstdlib>
#include <unistd.h>

#include <array>
#include <chrono>
#include <filesystem>
#include <string>
#include <thread>

#include "hal/serial/pty_device.hpp"
#include "hal/serial/serial_port.hpp"

namespace nbvscout::hal::serial {
namespace {

std::string temp_link(const char* name) {
  return (std::filesystem::temp_directory_path() / (std::string(name) + "-" + std::to_string(::getpid()))).string();
}

ReadResult read_some(SerialPort& port, std::span<std::uint8_t> out, std::size_t want) {
  ReadResult total;
  std::size_t got = 0;
  for (int i = 0; i < 200 && got < want; ++i) {
    const ReadResult r = port.read(out.subspan(got));
    if (r.status == SerialStatus::kOk) {
      if (got == 0) total.stamp_ns = r.stamp_ns;
      got += r.bytes;
    } else if (r.status != SerialStatus::kNoData) {
      total.status = r.status;
      return total;
    }
    (void)port.wait_readable(5);
  }
  total.status = SerialStatus::kOk;
  total.bytes = got;
  return total;
}

TEST(SerialPort, OpensAPtyAt500000AndChangesRateAtRunTime) {
  if (std::getenv("NBVSCOUT_UNDER_QEMU_USER") != nullptr) {
    GTEST_SKIP() << "qemu-user cannot set 500000 baud: its termios translation drops the rate";
  }
  PtyDevice pty;
  std::string error;
  ASSERT_TRUE(pty.open(temp_link("nbv-serial-a"), error)) << error;
  SerialPort port;
  ASSERT_EQ(port.open(pty.link_path(), 500000), SerialStatus::kOk);
  EXPECT_EQ(pty.slave_baud(), 500000U);
  ASSERT_EQ(port.set_baud(38400), SerialStatus::kOk);
  EXPECT_EQ(pty.slave_baud(), 38400U);
  EXPECT_EQ(port.set_baud(115200), SerialStatus::kBadBaud);
  EXPECT_EQ(port.baud(), 38400U);
}

TEST(SerialPort, ReadsAreNonBlockingAndStampedBeforeTheRead) {
  PtyDevice pty;
  std::string error;
  ASSERT_TRUE(pty.open(temp_link("nbv-serial-b"), error)) << error;
  SerialPort port;
  ASSERT_EQ(port.open(pty.slave_path(), 500000), SerialStatus::kOk);
  std::array<std::uint8_t, 64> buf{};
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_EQ(port.read(buf).status, SerialStatus::kNoData);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::milliseconds(50));
  const std::array<std::uint8_t, 5> hello{0x02, 0x80, 0x00, 0xFF, 0x15};
  const std::int64_t before_write = SerialPort::now_ns();
  ASSERT_EQ(pty.write(hello), 5);
  const ReadResult r = read_some(port, buf, 5);
  const std::int64_t after_read = SerialPort::now_ns();
  ASSERT_EQ(r.status, SerialStatus::kOk);
  ASSERT_EQ(r.bytes, 5U);
  EXPECT_TRUE(std::equal(hello.begin(), hello.end(), buf.begin()));  // 8 bits clean, no translation
  EXPECT_GE(r.stamp_ns, before_write);
  EXPECT_LE(r.stamp_ns, after_read);
  const std::array<std::uint8_t, 3> reply{0x0D, 0x0A, 0x11};  // CR LF XON pass through raw
  ASSERT_EQ(port.write(reply), SerialStatus::kOk);
  std::array<std::uint8_t, 8> in{};
  long n = 0;
  for (int i = 0; i < 100 && n < 3; ++i) {
    const long k = pty.read(std::span<std::uint8_t>(in).subspan(static_cast<std::size_t>(n)));
    if (k > 0) n += k;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  ASSERT_EQ(n, 3);
  EXPECT_TRUE(std::equal(reply.begin(), reply.end(), in.begin()));
  std::array<std::uint8_t, SerialPort::kMaxWriteBytes + 1> too_long{};
  EXPECT_EQ(port.write(too_long), SerialStatus::kTooLong);
}

TEST(SerialPort, ReportsAVanishedDeviceAndReopensItByPath) {
  PtyDevice pty;
  std::string error;
  ASSERT_TRUE(pty.open(temp_link("nbv-serial-c"), error)) << error;
  SerialPort port;
  ASSERT_EQ(port.open(pty.link_path(), 9600), SerialStatus::kOk);
  pty.unplug();
  std::array<std::uint8_t, 16> buf{};
  SerialStatus s = SerialStatus::kNoData;
  for (int i = 0; i < 100 && s == SerialStatus::kNoData; ++i) {
    s = port.read(buf).status;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  EXPECT_EQ(s, SerialStatus::kHangup);
  EXPECT_FALSE(port.is_open());
  EXPECT_EQ(port.read(buf).status, SerialStatus::kNotOpen);
  EXPECT_EQ(port.write(buf), SerialStatus::kNotOpen);
  ASSERT_TRUE(pty.open(pty.link_path(), error)) << error;
  ASSERT_EQ(port.open(pty.link_path(), 9600), SerialStatus::kOk);
  const std::array<std::uint8_t, 2> b{0x06, 0x06};
  ASSERT_EQ(pty.write(b), 2);
  EXPECT_EQ(read_some(port, buf, 2).bytes, 2U);
}

TEST(SerialPort, OpenErrorsAreStatusCodes) {
  SerialPort port;
  EXPECT_EQ(port.open("/nonexistent/tty", 9600), SerialStatus::kOpenFailed);
  EXPECT_EQ(port.open("/dev/null", 9600), SerialStatus::kOpenFailed);  // not a tty
  EXPECT_EQ(port.open("/dev/null", 1234), SerialStatus::kBadBaud);
  EXPECT_FALSE(port.is_open());
}

}  // namespace
}  // namespace nbvscout::hal::serial
