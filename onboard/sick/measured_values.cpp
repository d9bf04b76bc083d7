#include "onboard/sick/measured_values.hpp"

#include <limits>

namespace nbvscout::sick {

DecodeStatus decode_measured_values(const TelegramView& telegram, MeasuredValuesHeader& header,
                                    std::span<float> ranges_m) noexcept {
  std::size_t pos = 0;
  const auto data = telegram.data;
  header = MeasuredValuesHeader{};
  if (telegram.command == reply::kMeanMeasuredValues) {
    if (data.empty()) return DecodeStatus::kTooShort;
    header.averaged_scans = data[pos++];
  } else if (telegram.command != reply::kMeasuredValues) {
    return DecodeStatus::kNotMeasuredValues;
  }
  if (data.size() < pos + 2) return DecodeStatus::kTooShort;
  const auto word = static_cast<std::uint16_t>(data[pos] | (data[pos + 1] << 8U));
  pos += 2;
  header.count = static_cast<std::uint16_t>(word & 0x03FFU);
  header.partial_index = static_cast<std::uint8_t>((word >> 11U) & 0x3U);
  header.partial = ((word >> 13U) & 0x1U) != 0;
  const auto units = static_cast<std::uint8_t>(word >> 14U);
  if (units == 3) return DecodeStatus::kBadUnits;
  header.units = static_cast<Units>(units);
  // count values, then at least the status byte.
  if (data.size() < pos + 2U * header.count + 1U) return DecodeStatus::kTooShort;
  if (header.count > ranges_m.size()) return DecodeStatus::kTooManyValues;
  const float scale = metres_per_unit(header.units);
  for (std::size_t i = 0; i < header.count; ++i) {
    const auto raw = static_cast<std::uint16_t>(data[pos] | (data[pos + 1] << 8U));
    pos += 2;
    const std::uint16_t range = raw & kRangeMask;
    ranges_m[i] = (range == 0 || range >= kFirstErrorCode)
                      ? std::numeric_limits<float>::quiet_NaN()
                      : static_cast<float>(range) * scale;
  }
  header.status = data.back();
  return DecodeStatus::kOk;
}

}  // namespace nbvscout::sick
