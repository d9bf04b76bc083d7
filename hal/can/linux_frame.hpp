// Conversion between core::CanFrame and Linux's struct can_frame (the
// 16-byte classic CAN layout of linux/can.h), and the receive path shared by
// both bus implementations: one non-blocking recvmsg() with the kernel's
// SO_TIMESTAMP and SO_RXQ_OVFL control messages. The virtual bus uses the
// same 16-byte layout as its datagram, so both buses parse one format.
//
// Memory: a 64-byte control buffer on the stack per read.
// Complexity: O(1); read_frame is one system call.
#pragma once

#include <linux/can.h>
#include <sys/socket.h>
#include <sys/time.h>

#include <cerrno>
#include <cstdint>
#include <cstring>

#include "core/can_frame.hpp"

namespace nbvscout::hal::can::linux_frame {

[[nodiscard]] inline can_frame to_linux(const core::CanFrame& f) noexcept {
  can_frame out{};
  if ((f.flags & core::CanFrame::kError) != 0) {
    out.can_id = (f.id & CAN_ERR_MASK) | CAN_ERR_FLAG;
  } else if ((f.flags & core::CanFrame::kExtended) != 0) {
    out.can_id = (f.id & CAN_EFF_MASK) | CAN_EFF_FLAG;
  } else {
    out.can_id = f.id & CAN_SFF_MASK;
  }
  if ((f.flags & core::CanFrame::kRemote) != 0) out.can_id |= CAN_RTR_FLAG;
  out.len = f.len > CAN_MAX_DLEN ? CAN_MAX_DLEN : f.len;
  std::memcpy(out.data, f.data.data(), out.len);
  return out;
}

// False for a frame that cannot be classic CAN (length over 8).
[[nodiscard]] inline bool from_linux(const can_frame& in, core::CanFrame& f) noexcept {
  if (in.len > CAN_MAX_DLEN) return false;
  f = core::CanFrame{};
  if ((in.can_id & CAN_ERR_FLAG) != 0) {
    f.flags = core::CanFrame::kError;
    f.id = in.can_id & CAN_ERR_MASK;
  } else if ((in.can_id & CAN_EFF_FLAG) != 0) {
    f.flags = core::CanFrame::kExtended;
    f.id = in.can_id & CAN_EFF_MASK;
  } else {
    f.id = in.can_id & CAN_SFF_MASK;
  }
  if ((in.can_id & CAN_RTR_FLAG) != 0) f.flags |= core::CanFrame::kRemote;
  f.len = in.len;
  std::memcpy(f.data.data(), in.data, in.len);
  return true;
}

enum class ReadResult : std::uint8_t { kFrame, kEmpty, kError, kMalformed };

// One non-blocking read of a 16-byte can_frame with its kernel timestamp.
// `dropped` receives the socket's SO_RXQ_OVFL drop counter when present.
[[nodiscard]] inline ReadResult read_frame(int fd, can_frame& raw, std::int64_t& stamp_ns,
                                           std::uint32_t& dropped) noexcept {
  iovec iov{&raw, sizeof(raw)};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(timeval)) + CMSG_SPACE(sizeof(std::uint32_t))];
  msghdr msg{};
  msg.msg_iov = &iov;
  msg.msg_iovlen = 1;
  msg.msg_control = control;
  msg.msg_controllen = sizeof(control);
  const ssize_t n = recvmsg(fd, &msg, MSG_DONTWAIT);
  if (n < 0) return (errno == EAGAIN || errno == EWOULDBLOCK) ? ReadResult::kEmpty : ReadResult::kError;
  if (n != static_cast<ssize_t>(sizeof(can_frame)) || (msg.msg_flags & MSG_TRUNC) != 0) {
    return ReadResult::kMalformed;
  }
  stamp_ns = 0;
  for (cmsghdr* c = CMSG_FIRSTHDR(&msg); c != nullptr; c = CMSG_NXTHDR(&msg, c)) {
    if (c->cmsg_level != SOL_SOCKET) continue;
    if (c->cmsg_type == SCM_TIMESTAMP) {
      timeval tv{};
      std::memcpy(&tv, CMSG_DATA(c), sizeof(tv));
      stamp_ns = static_cast<std::int64_t>(tv.tv_sec) * 1'000'000'000 + static_cast<std::int64_t>(tv.tv_usec) * 1000;
    } else if (c->cmsg_type == SO_RXQ_OVFL) {
      std::memcpy(&dropped, CMSG_DATA(c), sizeof(dropped));
    }
  }
  return ReadResult::kFrame;
}

}  // namespace nbvscout::hal::can::linux_frame
