// CANopen SDO expedited transfers (CiA 301 section 7.2.4): the frame codec
// for both sides, client (master) and server (drive).
//
// Every object this project reads or writes fits in 4 bytes, so only the
// expedited protocol is spoken; a segmented or block request is answered with
// an abort. Frames are 8 bytes: command specifier, index (u16 LE), subindex,
// up to 4 data bytes (LE). Client to server on 0x600+n:
//   download 0x23/0x27/0x2B/0x2F (4/3/2/1 bytes), upload 0x40.
// Server to client on 0x580+n: download reply 0x60, upload reply
// 0x43/0x47/0x4B/0x4F, abort 0x80 with a 32-bit abort code.
//
// Complexity: O(1), no state.
#pragma once

#include <cstdint>
#include <optional>

#include "core/can_frame.hpp"
#include "onboard/canopen/cob_id.hpp"

namespace nbvscout::canopen {

namespace sdo_abort {
inline constexpr std::uint32_t kCommandInvalid = 0x05040001;
inline constexpr std::uint32_t kTimeout = 0x05040000;
inline constexpr std::uint32_t kReadOnly = 0x06010002;
inline constexpr std::uint32_t kWriteOnly = 0x06010001;
inline constexpr std::uint32_t kNoObject = 0x06020000;
inline constexpr std::uint32_t kLengthMismatch = 0x06070010;
inline constexpr std::uint32_t kNoSubindex = 0x06090011;
inline constexpr std::uint32_t kValueRange = 0x06090030;
inline constexpr std::uint32_t kDeviceState = 0x08000022;
}  // namespace sdo_abort

struct SdoAddress {
  std::uint16_t index = 0;
  std::uint8_t subindex = 0;
  friend constexpr bool operator==(SdoAddress, SdoAddress) = default;
};

// What a server sees: a write (download) of `size` bytes or a read (upload).
struct SdoRequest {
  enum class Kind : std::uint8_t { kDownload, kUpload, kUnsupported };
  Kind kind = Kind::kUnsupported;
  SdoAddress address;
  std::uint32_t value = 0;
  std::uint8_t size = 0;  // 1..4 for a download; 0 when the client left it unspecified
};

// What a client sees in reply.
struct SdoReply {
  enum class Kind : std::uint8_t { kDownloadDone, kUploadData, kAbort, kUnsupported };
  Kind kind = Kind::kUnsupported;
  SdoAddress address;
  std::uint32_t value = 0;  // upload data, or the abort code
  std::uint8_t size = 0;
};

namespace sdo_detail {
constexpr void put_address(core::CanFrame& f, SdoAddress a) noexcept {
  f.data[1] = static_cast<std::uint8_t>(a.index & 0xFFU);
  f.data[2] = static_cast<std::uint8_t>(a.index >> 8U);
  f.data[3] = a.subindex;
}
constexpr void put_u32(core::CanFrame& f, std::uint32_t v) noexcept {
  for (int i = 0; i < 4; ++i) f.data[static_cast<std::size_t>(4 + i)] = static_cast<std::uint8_t>(v >> (8 * i));
}
constexpr SdoAddress get_address(const core::CanFrame& f) noexcept {
  return {static_cast<std::uint16_t>(f.data[1] | (f.data[2] << 8U)), f.data[3]};
}
constexpr std::uint32_t get_u32(const core::CanFrame& f, std::uint8_t size) noexcept {
  std::uint32_t v = 0;
  for (std::uint8_t i = 0; i < size; ++i) v |= static_cast<std::uint32_t>(f.data[4U + i]) << (8U * i);
  return v;
}
constexpr core::CanFrame frame(std::uint32_t id, std::uint8_t cs, SdoAddress a) noexcept {
  core::CanFrame f;
  f.id = id;
  f.len = 8;
  f.data[0] = cs;
  put_address(f, a);
  return f;
}
}  // namespace sdo_detail

// size must be 1..4; other sizes are clamped to 4.
[[nodiscard]] constexpr core::CanFrame encode_sdo_download(std::uint8_t node, SdoAddress a, std::uint32_t value,
                                                     std::uint8_t size) noexcept {
  if (size < 1 || size > 4) size = 4;
  const auto cs = static_cast<std::uint8_t>(0x23U | ((4U - size) << 2U));
  core::CanFrame f = sdo_detail::frame(cob_id(kSdoRxBase, node), cs, a);
  if (size < 4) value &= (1U << (8U * size)) - 1U;
  sdo_detail::put_u32(f, value);
  return f;
}

[[nodiscard]] constexpr core::CanFrame encode_sdo_upload(std::uint8_t node, SdoAddress a) noexcept {
  return sdo_detail::frame(cob_id(kSdoRxBase, node), 0x40, a);
}

[[nodiscard]] constexpr core::CanFrame encode_sdo_download_reply(std::uint8_t node, SdoAddress a) noexcept {
  return sdo_detail::frame(cob_id(kSdoTxBase, node), 0x60, a);
}

[[nodiscard]] constexpr core::CanFrame encode_sdo_upload_reply(std::uint8_t node, SdoAddress a, std::uint32_t value,
                                                         std::uint8_t size) noexcept {
  if (size < 1 || size > 4) size = 4;
  const auto cs = static_cast<std::uint8_t>(0x43U | ((4U - size) << 2U));
  core::CanFrame f = sdo_detail::frame(cob_id(kSdoTxBase, node), cs, a);
  if (size < 4) value &= (1U << (8U * size)) - 1U;
  sdo_detail::put_u32(f, value);
  return f;
}

[[nodiscard]] constexpr core::CanFrame encode_sdo_abort(std::uint8_t node, SdoAddress a, std::uint32_t code) noexcept {
  core::CanFrame f = sdo_detail::frame(cob_id(kSdoTxBase, node), 0x80, a);
  sdo_detail::put_u32(f, code);
  return f;
}

// Server side: a frame on 0x600+node, or nullopt if it is not one.
[[nodiscard]] constexpr std::optional<SdoRequest> decode_sdo_request(const core::CanFrame& f,
                                                                     std::uint8_t node) noexcept {
  if (!f.is_standard_data() || f.id != cob_id(kSdoRxBase, node)) return std::nullopt;
  SdoRequest r;
  if (f.len != 8) return r;  // kUnsupported
  r.address = sdo_detail::get_address(f);
  const std::uint8_t cs = f.data[0];
  if ((cs & 0xE0U) == 0x20U && (cs & 0x02U) != 0) {  // download initiate, expedited
    r.kind = SdoRequest::Kind::kDownload;
    r.size = (cs & 0x01U) != 0 ? static_cast<std::uint8_t>(4U - ((cs >> 2U) & 0x03U)) : 0;
    r.value = sdo_detail::get_u32(f, r.size == 0 ? 4 : r.size);
  } else if ((cs & 0xE0U) == 0x40U) {
    r.kind = SdoRequest::Kind::kUpload;
  }
  return r;
}

// Client side: a frame on 0x580+node, or nullopt if it is not one.
[[nodiscard]] constexpr std::optional<SdoReply> decode_sdo_reply(const core::CanFrame& f, std::uint8_t node) noexcept {
  if (!f.is_standard_data() || f.id != cob_id(kSdoTxBase, node)) return std::nullopt;
  SdoReply r;
  if (f.len != 8) return r;
  r.address = sdo_detail::get_address(f);
  const std::uint8_t cs = f.data[0];
  if (cs == 0x60U) {
    r.kind = SdoReply::Kind::kDownloadDone;
  } else if (cs == 0x80U) {
    r.kind = SdoReply::Kind::kAbort;
    r.value = sdo_detail::get_u32(f, 4);
  } else if ((cs & 0xE0U) == 0x40U && (cs & 0x02U) != 0) {
    r.kind = SdoReply::Kind::kUploadData;
    r.size = (cs & 0x01U) != 0 ? static_cast<std::uint8_t>(4U - ((cs >> 2U) & 0x03U)) : 4;
    r.value = sdo_detail::get_u32(f, r.size);
  }
  return r;
}

}  // namespace nbvscout::canopen
