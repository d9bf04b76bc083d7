#include "hal/serial/serial_port.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <sys/ioctl.h>
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <exception>
#include <libserial/SerialPort.h>


namespace nbvscout::hal::serial {

namespace {

bool to_libserial(std::uint32_t baud, LibSerial::BaudRate& out) noexcept {
  switch (baud) {
    case 9600:
      out = LibSerial::BaudRate::BAUD_9600;
      return true;
    case 19200:
      out = LibSerial::BaudRate::BAUD_19200;
      return true;
    case 38400:
      out = LibSerial::BaudRate::BAUD_38400;
      return true;
    case 500000:
      out = LibSerial::BaudRate::BAUD_500000;
      return true;
    default:
      return false;
  }
}

// Puts a fresh pseudo-terminal slave on `fd` so that LibSerial's Close()
// (tcsetattr, then close) succeeds on a descriptor whose device is gone.
// Returns the spare pair's master, to be closed after Close(), or -1.
int swap_in_spare_tty(int fd) noexcept {
  int master = -1;
  int slave = -1;
  if (::openpty(&master, &slave, nullptr, nullptr, nullptr) != 0) return -1;
  const bool ok = ::dup2(slave, fd) == fd;
  ::close(slave);
  if (!ok) {
    ::close(master);
    return -1;
  }
  return master;
}

}  // namespace

const char* describe(SerialStatus s) noexcept {
  switch (s) {
    case SerialStatus::kOk:
      return "ok";
    case SerialStatus::kNoData:
      return "no data";
    case SerialStatus::kNotOpen:
      return "port not open";
    case SerialStatus::kOpenFailed:
      return "cannot open device";
    case SerialStatus::kBadBaud:
      return "unsupported baud rate";
    case SerialStatus::kHangup:
      return "device hung up";
    case SerialStatus::kIoError:
      return "device I/O error";
    case SerialStatus::kTooLong:
      return "write longer than the bound";
    case SerialStatus::kWouldBlock:
      return "device does not take output now";
  }
  return "unknown";
}

SerialPort::SerialPort() { write_buffer_.reserve(kMaxWriteBytes); }

SerialPort::~SerialPort() { close(); }

std::int64_t SerialPort::now_ns() noexcept {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<std::int64_t>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

SerialStatus SerialPort::open(std::string_view path, std::uint32_t baud) {
  close();
  LibSerial::BaudRate rate{};
  if (!to_libserial(baud, rate)) return SerialStatus::kBadBaud;
  path_.assign(path);
  port_ = std::make_unique<LibSerial::SerialPort>();
  try {
    port_->Open(path_);
    fd_ = port_->GetFileDescriptor();
    // Exclusive: further open(2)s of the tty fail with EBUSY (except with
    // CAP_SYS_ADMIN), whatever path they take to it; close() clears it.
    if (::ioctl(fd_, TIOCEXCL) != 0) {
      close();
      return SerialStatus::kOpenFailed;
    }
    port_->SetBaudRate(rate);
    port_->SetCharacterSize(LibSerial::CharacterSize::CHAR_SIZE_8);
    port_->SetParity(LibSerial::Parity::PARITY_NONE);
    port_->SetStopBits(LibSerial::StopBits::STOP_BITS_1);
    port_->SetFlowControl(LibSerial::FlowControl::FLOW_CONTROL_NONE);
    port_->SetVMin(1);
    port_->SetVTime(0);
    port_->FlushIOBuffers();
  } catch (const std::exception&) {
    // Open() may fail after open(2) (e.g. not a tty) and keep the fd.
    try {
      fd_ = port_->GetFileDescriptor();
    } catch (const std::exception&) {
      fd_ = -1;
    }
    close();
    return SerialStatus::kOpenFailed;
  }
  baud_ = baud;
  vmin_ = 1;
  return SerialStatus::kOk;
}

void SerialPort::close() noexcept {
  if (!port_) {
    fd_ = -1;
    return;
  }
  int spare_master = -1;
  if (fd_ >= 0) {
    // A pseudo-terminal keeps TIOCEXCL after its slave is closed while the
    // master is open, which would refuse this process's own reopen.
    (void)::ioctl(fd_, TIOCNXCL);
    termios probe{};
    if (::tcgetattr(fd_, &probe) != 0) spare_master = swap_in_spare_tty(fd_);
  }
  bool closed = false;
  try {
    if (port_->IsOpen()) port_->Close();
    closed = true;
  } catch (const std::exception&) {
    closed = false;
  }
  if (spare_master >= 0) ::close(spare_master);
  if (!closed) {
    // LibSerial still holds the fd and would throw again from its
    // destructor: close the descriptor here and let the object go unfreed.
    ::close(fd_);
    (void)port_.release();
  }
  port_.reset();
  fd_ = -1;
  baud_ = 0;
  vmin_ = 1;
}

SerialStatus SerialPort::fail(SerialStatus s) noexcept {
  close();
  return s;
}

SerialStatus SerialPort::set_baud(std::uint32_t baud) noexcept {
  if (!port_) return SerialStatus::kNotOpen;
  LibSerial::BaudRate rate{};
  if (!to_libserial(baud, rate)) return SerialStatus::kBadBaud;
  try {
    port_->SetBaudRate(rate);
  } catch (const std::exception&) {
    return fail(SerialStatus::kIoError);
  }
  baud_ = baud;
  return SerialStatus::kOk;
}

SerialStatus SerialPort::set_wake_threshold(std::uint8_t bytes) noexcept {
  if (!port_) return SerialStatus::kNotOpen;
  if (bytes == 0) bytes = 1;
  if (bytes == vmin_) return SerialStatus::kOk;
  try {
    port_->SetVMin(static_cast<short>(bytes));
  } catch (const std::exception&) {
    return fail(SerialStatus::kIoError);
  }
  vmin_ = bytes;
  return SerialStatus::kOk;
}

SerialStatus SerialPort::flush_input() noexcept {
  if (!port_) return SerialStatus::kNotOpen;
  try {
    port_->FlushInputBuffer();
  } catch (const std::exception&) {
    return fail(SerialStatus::kIoError);
  }
  return SerialStatus::kOk;
}

ReadResult SerialPort::read(std::span<std::uint8_t> out) noexcept {
  ReadResult r;
  if (!port_) return r;
  r.stamp_ns = now_ns();
  // No poll() here: the tty's poll waits for the flip-buffer worker when
  // less than VMIN bytes are in (n_tty_poll -> tty_buffer_flush_work), a
  // SCHED_OTHER kernel thread a real-time caller must not wait for. A
  // hung-up tty fails FIONREAD with EIO (its file operations are replaced
  // by the hang-up ones), which is how a vanished device shows.
  int available = 0;
  if (::ioctl(fd_, FIONREAD, &available) != 0) {
    r.status = fail(errno == EIO ? SerialStatus::kHangup : SerialStatus::kIoError);
    return r;
  }
  if (available <= 0) {
    r.status = SerialStatus::kNoData;
    return r;
  }
  // read(2) on LibSerial's descriptor: LibSerial's Read() sleeps 100 us
  // whenever the tty hands over less than asked, which a wake threshold
  // (VMIN) above 1 makes it do at every ring-buffer wrap.
  const std::size_t n = std::min({static_cast<std::size_t>(available), out.size(), kReadChunk});
  std::size_t got = 0;
  while (got < n) {
    const ssize_t k = ::read(fd_, out.data() + got, n - got);
    if (k > 0) {
      got += static_cast<std::size_t>(k);
      continue;
    }
    if (k < 0 && errno == EINTR) continue;
    if (k < 0 && errno == EAGAIN) break;
    r.status = fail(SerialStatus::kHangup);  // 0 (end of file) or EIO: the device is gone
    return r;
  }
  r.bytes = got;
  r.status = got > 0 ? SerialStatus::kOk : SerialStatus::kNoData;
  return r;
}

SerialStatus SerialPort::write(std::span<const std::uint8_t> bytes) noexcept {
  if (!port_) return SerialStatus::kNotOpen;
  if (bytes.size() > kMaxWriteBytes) return SerialStatus::kTooLong;
  if (bytes.empty()) return SerialStatus::kOk;
  // No poll() (see read()): the output queue's fill level decides. A tty's
  // output queue takes at least 2 KiB; refuse when it is nearly full so that
  // LibSerial's write loop never has to wait. A hung-up tty fails with EIO.
  int queued = 0;
  if (::ioctl(fd_, TIOCOUTQ, &queued) != 0) {
    return fail(errno == EIO ? SerialStatus::kHangup : SerialStatus::kIoError);
  }
  if (queued > 2048 - static_cast<int>(bytes.size())) return SerialStatus::kWouldBlock;
  write_buffer_.assign(bytes.begin(), bytes.end());
  try {
    port_->Write(write_buffer_);
  } catch (const std::exception&) {
    return fail(SerialStatus::kHangup);
  }
  return SerialStatus::kOk;
}

SerialStatus SerialPort::wait_readable(int timeout_ms) noexcept {
  if (!port_) return SerialStatus::kNotOpen;
  pollfd p{fd_, POLLIN, 0};
  const int ready = ::poll(&p, 1, timeout_ms);
  if (ready < 0) return errno == EINTR ? SerialStatus::kNoData : fail(SerialStatus::kIoError);
  return ready == 0 ? SerialStatus::kNoData : SerialStatus::kOk;
}

}  // namespace nbvscout::hal::serial
