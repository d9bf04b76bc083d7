#include "hal/can/virtual_can_bus.hpp"

#include <linux/can.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdio>
#include <cstring>

#include "hal/can/linux_frame.hpp"

namespace nbvscout::hal::can {

VirtualCanBus::~VirtualCanBus() { close(); }

void VirtualCanBus::close() noexcept {
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
}

VirtualCanBus::OpenStatus VirtualCanBus::open(std::string_view bus_name,
                                              std::span<const CanFilter> filters) noexcept {
  close();
  if (bus_name.empty() || bus_name.size() > kMaxNameLength) return OpenStatus::kBadName;
  if (filters.size() > kMaxFilters) return OpenStatus::kTooManyFilters;
  for (std::size_t i = 0; i < filters.size(); ++i) filters_[i] = filters[i];
  filter_count_ = filters.size();

  for (std::size_t s = 0; s < kSlots; ++s) {
    sockaddr_un& a = peers_[s];
    a = sockaddr_un{};
    a.sun_family = AF_UNIX;
    // Abstract address: a leading NUL, then the name (not NUL-terminated).
    const int n = std::snprintf(a.sun_path + 1, sizeof(a.sun_path) - 1, "nbvscout-vcan/%.*s/%zu",
                                static_cast<int>(bus_name.size()), bus_name.data(), s);
    if (n <= 0) return OpenStatus::kBadName;
    peer_lengths_[s] = static_cast<socklen_t>(offsetof(sockaddr_un, sun_path) + 1 + static_cast<std::size_t>(n));
  }

  const int fd = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd < 0) return OpenStatus::kSocket;
  const int on = 1;
  if (::setsockopt(fd, SOL_SOCKET, SO_TIMESTAMP, &on, sizeof(on)) != 0) {
    ::close(fd);
    return OpenStatus::kSocket;
  }
  for (std::size_t s = 0; s < kSlots; ++s) {
    if (::bind(fd, reinterpret_cast<const sockaddr*>(&peers_[s]), peer_lengths_[s]) == 0) {
      fd_ = fd;
      slot_ = s;
      tracker_.reset();
      return OpenStatus::kOk;
    }
    if (errno != EADDRINUSE) break;
  }
  ::close(fd);
  return OpenStatus::kBusFull;
}

bool VirtualCanBus::accepts(const core::CanFrame& f) const noexcept {
  if (filter_count_ == 0) return true;
  const can_frame raw = linux_frame::to_linux(f);
  for (std::size_t i = 0; i < filter_count_; ++i) {
    if ((raw.can_id & filters_[i].mask) == (filters_[i].id & filters_[i].mask)) return true;
  }
  return false;
}

SendStatus VirtualCanBus::send(const core::CanFrame& frame) noexcept {
  if (fd_ < 0) {
    ++counters_.tx_errors;
    return SendStatus::kDown;
  }
  if (tracker_.state() == BusState::kBusOff) {
    ++counters_.tx_refused_bus_off;
    return SendStatus::kBusOff;
  }
  const can_frame raw = linux_frame::to_linux(frame);
  for (std::size_t s = 0; s < kSlots; ++s) {
    if (s == slot_) continue;
    const ssize_t n = ::sendto(fd_, &raw, sizeof(raw), MSG_DONTWAIT,
                               reinterpret_cast<const sockaddr*>(&peers_[s]), peer_lengths_[s]);
    if (n >= 0) continue;
    if (errno == EAGAIN || errno == EWOULDBLOCK) {
      ++counters_.rx_dropped;  // that peer's queue is full: it loses this frame
    } else if (errno != ECONNREFUSED && errno != ENOENT) {
      ++counters_.tx_errors;
      return SendStatus::kError;
    }
  }
  ++counters_.tx_frames;
  return SendStatus::kOk;
}

ReceiveStatus VirtualCanBus::receive(core::TimedCanFrame& out) noexcept {
  if (fd_ < 0) return ReceiveStatus::kError;
  for (;;) {
    can_frame raw{};
    std::uint32_t drops = 0;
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
    if (!linux_frame::from_linux(raw, out.frame)) {
      ++counters_.rx_errors;
      return ReceiveStatus::kError;
    }
    if (out.frame.is_error()) {
      tracker_.on_error_frame(out.frame);
      return ReceiveStatus::kBusEvent;
    }
    if (!accepts(out.frame)) continue;
    ++counters_.rx_frames;
    return ReceiveStatus::kFrame;
  }
}

const char* describe(VirtualCanBus::OpenStatus s) noexcept {
  switch (s) {
    case VirtualCanBus::OpenStatus::kOk:
      return "ok";
    case VirtualCanBus::OpenStatus::kBadName:
      return "virtual CAN bus name empty or too long";
    case VirtualCanBus::OpenStatus::kTooManyFilters:
      return "too many CAN receive filters";
    case VirtualCanBus::OpenStatus::kSocket:
      return "Unix datagram socket failed";
    case VirtualCanBus::OpenStatus::kBusFull:
      return "every slot of the virtual CAN bus is taken";
  }
  return "unknown";
}

}  // namespace nbvscout::hal::can
