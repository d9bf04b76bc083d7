// CanFrame: one classic CAN 2.0 frame as the protocol code sees it.
//
// The CANopen codecs (onboard/canopen) build and parse these; hal/can moves
// them to and from a bus, so the type lives below both, in core/. `id` is the 11-bit (or, with kExtended, 29-bit)
// identifier without flag bits; flags say extended, remote or error frame
// (error frames come only from the bus driver and carry the controller's
// error class in `id`, as SocketCAN's CAN_ERR_* bits). TimedCanFrame adds the
// receive time the driver took from the kernel (SO_TIMESTAMP, CLOCK_REALTIME).
//
// Memory: 16 bytes (24 with the timestamp), trivially copyable.
#pragma once

#include <array>
#include <cstdint>

namespace nbvscout::core {

struct CanFrame {
  static constexpr std::uint8_t kExtended = 0x01;
  static constexpr std::uint8_t kRemote = 0x02;
  static constexpr std::uint8_t kError = 0x04;

  std::uint32_t id = 0;
  std::uint8_t len = 0;  // 0..8 data bytes
  std::uint8_t flags = 0;
  std::array<std::uint8_t, 8> data{};

  [[nodiscard]] constexpr bool is_error() const noexcept { return (flags & kError) != 0; }
  [[nodiscard]] constexpr bool is_standard_data() const noexcept { return flags == 0; }
};

struct TimedCanFrame {
  CanFrame frame;
  std::int64_t stamp_ns = 0;  // kernel receive time, CLOCK_REALTIME, nanoseconds
};

}  // namespace nbvscout::core
