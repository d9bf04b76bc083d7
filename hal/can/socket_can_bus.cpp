#include "hal/can/socket_can_bus.hpp"

#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <sys/socket.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cstring>

#include "hal/can/linux_frame.hpp"

namespace nbvscout::hal::can {

SocketCanBus::~SocketCanBus() { close(); }

void SocketCanBus::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

SocketCanBus::OpenStatus SocketCanBus::open(std::string_view interface,
                                            std::span<const CanFilter> filters) noexcept {
  close();
  if (interface.empty() || interface.size() >= IFNAMSIZ) return OpenStatus::kBadInterfaceName;
  if (filters.size() > kMaxFilters) return OpenStatus::kTooManyFilters;
  const int fd = ::socket(PF_CAN, SOCK_RAW | SOCK_NONBLOCK | SOCK_CLOEXEC, CAN_RAW);
  if (fd < 0) return OpenStatus::kNoCanSupport;

  std::array<char, IFNAMSIZ> name{};
  std::memcpy(name.data(), interface.data(), interface.size());
  const unsigned index = if_nametoindex(name.data());
  if (index == 0) {
    ::close(fd);
    return OpenStatus::kNoSuchInterface;
  }

  std::array<can_filter, kMaxFilters> table{};
  for (std::size_t i = 0; i < filters.size(); ++i) {
    table[i].can_id = filters[i].id;
    table[i].can_mask = filters[i].mask;
  }
  const can_err_mask_t err_mask = CAN_ERR_MASK;
  const int on = 1;
  const bool options_ok =
      (filters.empty() ||
       ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_FILTER, table.data(),
                    static_cast<socklen_t>(filters.size() * sizeof(can_filter))) == 0) &&
      ::setsockopt(fd, SOL_CAN_RAW, CAN_RAW_ERR_FILTER, &err_mask, sizeof(err_mask)) == 0 &&
      ::setsockopt(fd, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof(on)) == 0 &&
      ::setsockopt(fd, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof(on)) == 0;
  if (!options_ok) {
    ::close(fd);
    return OpenStatus::kSocketOption;
  }

  sockaddr_can address{};
  address.can_family = AF_CAN;
  address.can_ifindex = static_cast<int>(index);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&address), sizeof(address)) != 0) {
    ::close(fd);
    return OpenStatus::kBind;
  }
  fd_ = fd;
  tracker_.reset();
  kernel_drops_ = 0;
  return OpenStatus::kOk;
}

SendStatus SocketCanBus::send(const core::CanFrame& frame) noexcept {
  if (fd_ < 0) {
    ++counters_.tx_errors;
    return SendStatus::kDown;
  }
  if (tracker_.state() == BusState::kBusOff) {
    ++counters_.tx_refused_bus_off;
    return SendStatus::kBusOff;
  }
  const can_frame raw = linux_frame::to_linux(frame);
  const ssize_t n = ::send(fd_, &raw, sizeof(raw), MSG_DONTWAIT);
  if (n == static_cast<ssize_t>(sizeof(raw))) {
    ++counters_.tx_frames;
    return SendStatus::kOk;
  }
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == ENOBUFS)) {
    ++counters_.tx_would_block;
    return SendStatus::kWouldBlock;
  }
  ++counters_.tx_errors;
  return (n < 0 && (errno == ENETDOWN || errno == ENXIO)) ? SendStatus::kDown : SendStatus::kError;
}

ReceiveStatus SocketCanBus::receive(core::TimedCanFrame& out) noexcept {
  if (fd_ < 0) return ReceiveStatus::kError;
  can_frame raw{};
  std::uint32_t drops = kernel_drops_;
  switch (linux_frame::read_frame(fd_, raw, out.stamp_ns, drops)) {
    case linux_frame::ReadResult::kEmpty:
      return ReceiveStatus::kEmpty;
    case linux_frame::ReadResult::kError:
    case linux_frame::ReadResult::kMalformed:
      ++counters_.rx_errors;
      return ReceiveStatus::kError;
    case linux_frame::ReadResult::kFrame:
      break;
  }
  counters_.rx_dropped += drops - kernel_drops_;
  kernel_drops_ = drops;
  if (!linux_frame::from_linux(raw, out.frame)) {
    ++counters_.rx_errors;
    return ReceiveStatus::kError;
  }
  if (out.frame.is_error()) {
    tracker_.on_error_frame(out.frame);
    return ReceiveStatus::kBusEvent;
  }
  ++counters_.rx_frames;
  return ReceiveStatus::kFrame;
}

const char* describe(SocketCanBus::OpenStatus s) noexcept {
  switch (s) {
    case SocketCanBus::OpenStatus::kOk:
      return "ok";
    case SocketCanBus::OpenStatus::kNoCanSupport:
      return "socket(PF_CAN, SOCK_RAW, CAN_RAW) failed: this kernel has no CAN (load can, can-raw)";
    case SocketCanBus::OpenStatus::kBadInterfaceName:
      return "CAN interface name empty or too long";
    case SocketCanBus::OpenStatus::kNoSuchInterface:
      return "no such CAN interface";
    case SocketCanBus::OpenStatus::kTooManyFilters:
      return "too many CAN receive filters";
    case SocketCanBus::OpenStatus::kSocketOption:
      return "setsockopt on the CAN socket failed";
    case SocketCanBus::OpenStatus::kBind:
      return "bind to the CAN interface failed";
  }
  return "unknown";
}

}  // namespace nbvscout::hal::can
