// CANopen predefined connection set (CiA 301): the COB-IDs of each service.
//
// A COB-ID is a function code (upper 4 of the 11 identifier bits) plus the
// node id 1..127. This project uses the pre-defined set as is: NMT 0x000,
// SYNC 0x080, EMCY 0x080+n, TPDO1/2 0x180+n/0x280+n, RPDO1 0x200+n,
// SDO server-to-client 0x580+n, client-to-server 0x600+n, heartbeat 0x700+n.
//
// Complexity: every function is O(1) and constexpr.
#pragma once

#include <cstdint>

namespace nbvscout::canopen {

inline constexpr std::uint32_t kNmtId = 0x000;
inline constexpr std::uint32_t kSyncId = 0x080;
inline constexpr std::uint32_t kEmcyBase = 0x080;
inline constexpr std::uint32_t kTpdo1Base = 0x180;
inline constexpr std::uint32_t kRpdo1Base = 0x200;
inline constexpr std::uint32_t kTpdo2Base = 0x280;
inline constexpr std::uint32_t kSdoTxBase = 0x580;  // server (drive) to client (master)
inline constexpr std::uint32_t kSdoRxBase = 0x600;  // client to server
inline constexpr std::uint32_t kHeartbeatBase = 0x700;
inline constexpr std::uint32_t kFunctionMask = 0x780;
inline constexpr std::uint32_t kNodeMask = 0x07F;

[[nodiscard]] constexpr bool valid_node_id(std::uint8_t node) noexcept { return node >= 1 && node <= 127; }
[[nodiscard]] constexpr std::uint32_t cob_id(std::uint32_t base, std::uint8_t node) noexcept {
  return base + node;
}
[[nodiscard]] constexpr std::uint32_t function_of(std::uint32_t id) noexcept { return id & kFunctionMask; }
[[nodiscard]] constexpr std::uint8_t node_of(std::uint32_t id) noexcept {
  return static_cast<std::uint8_t>(id & kNodeMask);
}

}  // namespace nbvscout::canopen
