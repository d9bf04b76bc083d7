#include "onboard/sick/lms_status.hpp"

namespace nbvscout::sick {

namespace {

std::uint16_t u16(std::span<const std::uint8_t> d, std::size_t i) noexcept {
  return static_cast<std::uint16_t>(d[i] | (d[i + 1] << 8U));
}

void put16(std::span<std::uint8_t> d, std::size_t i, std::uint16_t v) noexcept {
  d[i] = static_cast<std::uint8_t>(v & 0xFFU);
  d[i + 1] = static_cast<std::uint8_t>(v >> 8U);
}

}  // namespace

bool decode_status_block(std::span<const std::uint8_t> data, LmsStatus& out) noexcept {
  namespace o = status_offset;
  if (data.size() != kStatusReplyData + 1) return false;
  for (std::size_t i = 0; i < kVersionChars; ++i) {
    out.software_version[i] = static_cast<char>(data[o::kSoftwareVersion + i]);
    out.prom_version[i] = static_cast<char>(data[o::kPromVersion + i]);
  }
  out.operating_mode = data[o::kOperatingMode];
  out.device_status = data[o::kDeviceStatus];
  out.variant = data[o::kVariant];
  out.motor_revolutions = u16(data, o::kMotorRevolutions);
  out.measuring_mode = data[o::kMeasuringMode];
  out.angle_deg = u16(data, o::kScanAngle);
  out.resolution_cdeg = u16(data, o::kScanResolution);
  out.restart_mode = data[o::kRestartMode];
  out.restart_time = u16(data, o::kRestartTime);
  out.baud_word = u16(data, o::kBaudWord);
  out.permanent_baud = data[o::kPermanentBaud];
  out.address = data[o::kAddress];
  out.field_set = data[o::kFieldSet];
  out.units = data[o::kUnits];
  out.laser_mode = data[o::kLaserMode];
  out.telegram_status = data.back();
  return true;
}

bool encode_status_block(const LmsStatus& s, std::span<std::uint8_t> out) noexcept {
  namespace o = status_offset;
  if (out.size() < kStatusReplyData) return false;
  for (std::size_t i = 0; i < kStatusReplyData; ++i) out[i] = 0;
  for (std::size_t i = 0; i < kVersionChars; ++i) {
    out[o::kSoftwareVersion + i] = static_cast<std::uint8_t>(s.software_version[i]);
    out[o::kPromVersion + i] = static_cast<std::uint8_t>(s.prom_version[i]);
  }
  out[o::kOperatingMode] = s.operating_mode;
  out[o::kDeviceStatus] = s.device_status;
  out[o::kVariant] = s.variant;
  put16(out, o::kMotorRevolutions, s.motor_revolutions);
  out[o::kMeasuringMode] = s.measuring_mode;
  put16(out, o::kScanAngle, s.angle_deg);
  put16(out, o::kScanResolution, s.resolution_cdeg);
  out[o::kRestartMode] = s.restart_mode;
  put16(out, o::kRestartTime, s.restart_time);
  put16(out, o::kBaudWord, s.baud_word);
  out[o::kPermanentBaud] = s.permanent_baud;
  out[o::kAddress] = s.address;
  out[o::kFieldSet] = s.field_set;
  out[o::kUnits] = s.units;
  out[o::kLaserMode] = s.laser_mode;
  return true;
}

int decode_errors(std::span<const std::uint8_t> data, std::span<LmsError> out) noexcept {
  if (data.empty() || (data.size() - 1) % 2 != 0) return -1;
  const std::size_t n = (data.size() - 1) / 2;
  for (std::size_t i = 0; i < n && i < out.size(); ++i) {
    out[i].type = data[2 * i];
    out[i].number = data[2 * i + 1];
  }
  return static_cast<int>(n);
}

}  // namespace nbvscout::sick
