#include "onboard/sick/lms_commands.hpp"

#include <array>

#include "onboard/sick/lms_configuration.hpp"

namespace nbvscout::sick {

namespace {
std::size_t request(std::uint8_t cmd, std::span<const std::uint8_t> data, std::span<std::uint8_t> out) noexcept {
  return encode_telegram(kHostToLms, cmd, data, out);
}
}  // namespace

std::size_t encode_status_request(std::span<std::uint8_t> out) noexcept {
  return request(command::kStatus, {}, out);
}

std::size_t encode_error_request(std::span<std::uint8_t> out) noexcept {
  return request(command::kErrors, {}, out);
}

std::size_t encode_type_request(std::span<std::uint8_t> out) noexcept {
  return request(command::kType, {}, out);
}

std::size_t encode_mode(std::uint8_t mode_byte, std::span<std::uint8_t> out) noexcept {
  const std::array<std::uint8_t, 1> data{mode_byte};
  return request(command::kOperatingMode, data, out);
}

std::size_t encode_installation_mode(std::span<std::uint8_t> out) noexcept {
  std::array<std::uint8_t, 9> data{mode::kInstallation};
  for (std::size_t i = 0; i < 8; ++i) data[1 + i] = static_cast<std::uint8_t>(kInstallationPassword[i]);
  return request(command::kOperatingMode, data, out);
}

std::size_t encode_mean_values_mode(std::uint8_t scans, std::span<std::uint8_t> out) noexcept {
  if (scans < 2 || scans > 250) return 0;
  const std::array<std::uint8_t, 2> data{mode::kMeanValues, scans};
  return request(command::kOperatingMode, data, out);
}

std::size_t encode_subrange_mode(std::uint16_t start, std::uint16_t stop, std::span<std::uint8_t> out) noexcept {
  if (start == 0 || stop < start) return 0;
  const std::array<std::uint8_t, 5> data{mode::kSubrange, static_cast<std::uint8_t>(start & 0xFFU),
                                         static_cast<std::uint8_t>(start >> 8U), static_cast<std::uint8_t>(stop & 0xFFU),
                                         static_cast<std::uint8_t>(stop >> 8U)};
  return request(command::kOperatingMode, data, out);
}

std::size_t encode_mean_subrange_mode(std::uint8_t scans, std::uint16_t start, std::uint16_t stop,
                                      std::span<std::uint8_t> out) noexcept {
  if (scans < 2 || scans > 250 || start == 0 || stop < start) return 0;
  const std::array<std::uint8_t, 6> data{mode::kMeanSubrange, scans,
                                         static_cast<std::uint8_t>(start & 0xFFU), static_cast<std::uint8_t>(start >> 8U),
                                         static_cast<std::uint8_t>(stop & 0xFFU), static_cast<std::uint8_t>(stop >> 8U)};
  return request(command::kOperatingMode, data, out);
}

std::size_t encode_variant(std::uint16_t angle_deg, std::uint16_t resolution_cdeg,
                           std::span<std::uint8_t> out) noexcept {
  const std::array<std::uint8_t, 4> data{
      static_cast<std::uint8_t>(angle_deg & 0xFFU), static_cast<std::uint8_t>(angle_deg >> 8U),
      static_cast<std::uint8_t>(resolution_cdeg & 0xFFU), static_cast<std::uint8_t>(resolution_cdeg >> 8U)};
  return request(command::kVariant, data, out);
}

std::size_t encode_read_configuration(std::span<std::uint8_t> out) noexcept {
  return request(command::kReadConfiguration, {}, out);
}

std::size_t encode_write_configuration(std::span<const std::uint8_t> config,
                                       std::span<std::uint8_t> out) noexcept {
  if (config.size() != kConfigBytes) return 0;
  return request(command::kWriteConfiguration, config, out);
}

}  // namespace nbvscout::sick
