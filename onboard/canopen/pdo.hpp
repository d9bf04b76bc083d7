// The process data objects of a wheel drive in profile velocity mode, with
// this project's fixed mapping (CiA 402's usual default, set once on the
// drive by its commissioning tool; the master only sets the transmission type
// to synchronous over SDO):
//   RPDO1 0x200+n, 6 bytes: controlword 0x6040 (u16), target velocity 0x60FF (i32)
//   TPDO1 0x180+n, 6 bytes: statusword 0x6041 (u16), position actual 0x6064 (i32)
//   TPDO2 0x280+n, 4 bytes: velocity actual 0x606C (i32)
// All little-endian. Velocities are encoder counts per second at the motor
// shaft, positions encoder counts.
//
// Complexity: O(1), no state.
#pragma once

#include <cstdint>
#include <optional>

#include "core/can_frame.hpp"
#include "onboard/canopen/cob_id.hpp"

namespace nbvscout::canopen {

struct Rpdo1 {
  std::uint16_t controlword = 0;
  std::int32_t target_velocity = 0;
};
struct Tpdo1 {
  std::uint16_t statusword = 0;
  std::int32_t position = 0;
};
struct Tpdo2 {
  std::int32_t velocity = 0;
};

namespace pdo_detail {
constexpr void put_u16(core::CanFrame& f, std::size_t at, std::uint16_t v) noexcept {
  f.data[at] = static_cast<std::uint8_t>(v & 0xFFU);
  f.data[at + 1] = static_cast<std::uint8_t>(v >> 8U);
}
constexpr void put_i32(core::CanFrame& f, std::size_t at, std::int32_t v) noexcept {
  const auto u = static_cast<std::uint32_t>(v);
  for (std::size_t i = 0; i < 4; ++i) f.data[at + i] = static_cast<std::uint8_t>(u >> (8U * i));
}
constexpr std::uint16_t get_u16(const core::CanFrame& f, std::size_t at) noexcept {
  return static_cast<std::uint16_t>(f.data[at] | (f.data[at + 1] << 8U));
}
constexpr std::int32_t get_i32(const core::CanFrame& f, std::size_t at) noexcept {
  std::uint32_t u = 0;
  for (std::size_t i = 0; i < 4; ++i) u |= static_cast<std::uint32_t>(f.data[at + i]) << (8U * i);
  return static_cast<std::int32_t>(u);
}
}  // namespace pdo_detail

[[nodiscard]] constexpr core::CanFrame encode_rpdo1(std::uint8_t node, Rpdo1 p) noexcept {
  core::CanFrame f;
  f.id = cob_id(kRpdo1Base, node);
  f.len = 6;
  pdo_detail::put_u16(f, 0, p.controlword);
  pdo_detail::put_i32(f, 2, p.target_velocity);
  return f;
}
[[nodiscard]] constexpr core::CanFrame encode_tpdo1(std::uint8_t node, Tpdo1 p) noexcept {
  core::CanFrame f;
  f.id = cob_id(kTpdo1Base, node);
  f.len = 6;
  pdo_detail::put_u16(f, 0, p.statusword);
  pdo_detail::put_i32(f, 2, p.position);
  return f;
}
[[nodiscard]] constexpr core::CanFrame encode_tpdo2(std::uint8_t node, Tpdo2 p) noexcept {
  core::CanFrame f;
  f.id = cob_id(kTpdo2Base, node);
  f.len = 4;
  pdo_detail::put_i32(f, 0, p.velocity);
  return f;
}

// Each decoder returns nullopt for a frame on another COB-ID, and also for one
// on the right COB-ID with the wrong length (the caller counts that).
[[nodiscard]] constexpr std::optional<Rpdo1> decode_rpdo1(const core::CanFrame& f, std::uint8_t node) noexcept {
  if (!f.is_standard_data() || f.id != cob_id(kRpdo1Base, node) || f.len != 6) return std::nullopt;
  return Rpdo1{pdo_detail::get_u16(f, 0), pdo_detail::get_i32(f, 2)};
}
[[nodiscard]] constexpr std::optional<Tpdo1> decode_tpdo1(const core::CanFrame& f, std::uint8_t node) noexcept {
  if (!f.is_standard_data() || f.id != cob_id(kTpdo1Base, node) || f.len != 6) return std::nullopt;
  return Tpdo1{pdo_detail::get_u16(f, 0), pdo_detail::get_i32(f, 2)};
}
[[nodiscard]] constexpr std::optional<Tpdo2> decode_tpdo2(const core::CanFrame& f, std::uint8_t node) noexcept {
  if (!f.is_standard_data() || f.id != cob_id(kTpdo2Base, node) || f.len != 4) return std::nullopt;
  return Tpdo2{pdo_detail::get_i32(f, 0)};
}

[[nodiscard]] constexpr core::CanFrame encode_sync() noexcept {
  core::CanFrame f;
  f.id = kSyncId;
  f.len = 0;
  return f;
}
[[nodiscard]] constexpr bool is_sync(const core::CanFrame& f) noexcept {
  return f.is_standard_data() && f.id == kSyncId && f.len <= 1;
}

}  // namespace nbvscout::canopen
