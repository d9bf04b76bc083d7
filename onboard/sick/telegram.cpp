#include "onboard/sick/telegram.hpp"

#include "onboard/sick/crc16.hpp"

namespace nbvscout::sick {

std::size_t encode_telegram(std::uint8_t address, std::uint8_t command,
                            std::span<const std::uint8_t> data,
                            std::span<std::uint8_t> out) noexcept {
  const std::size_t payload = 1 + data.size();
  const std::size_t total = kHeaderBytes + payload + kCrcBytes;
  if (payload > kMaxPayload || out.size() < total) return 0;
  out[0] = kStx;
  out[1] = address;
  out[2] = static_cast<std::uint8_t>(payload & 0xFFU);
  out[3] = static_cast<std::uint8_t>(payload >> 8U);
  out[4] = command;
  for (std::size_t i = 0; i < data.size(); ++i) out[5 + i] = data[i];
  const std::uint16_t crc = lms_crc16(out.first(kHeaderBytes + payload));
  out[kHeaderBytes + payload] = static_cast<std::uint8_t>(crc & 0xFFU);
  out[kHeaderBytes + payload + 1] = static_cast<std::uint8_t>(crc >> 8U);
  return total;
}

}  // namespace nbvscout::sick
