#include "onboard/sick/measured_values.hpp"

#include <limits>

namespace nbvscout::sick {

DecodeStatus decode_measured_values(const TelegramView& telegram, MeasuredValuesHeader& header,
                                    std::span<float> ranges_m) noexcept {
  std::size_t pos = 0;
  const auto data = telegram.data;
  header = MeasuredValuesHeader{};
  const std::uint8_t c = telegram.command;
  if (c != reply::kMeasuredValues && c != reply::kMeanMeasuredValues && c != reply::kSubrangeValues &&
      c != reply::kMeanSubrangeValues) {
    return DecodeStatus::kNotMeasuredValues;
  }
  if (c == reply::kMeanMeasuredValues || c == reply::kMeanSubrangeValues) {
    if (data.empty()) return DecodeStatus::kTooShort;
    header.averaged_scans = data[pos++];
  }
  if (c == reply::kSubrangeValues || c == reply::kMeanSubrangeValues) {
    if (data.size() < pos + 4) return DecodeStatus::kTooShort;
    header.first_beam = static_cast<std::uint16_t>(data[pos] | (data[pos + 1] << 8U));
    header.last_beam = static_cast<std::uint16_t>(data[pos + 2] | (data[pos + 3] << 8U));
    pos += 4;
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
    if (range == kBeyondRangeCode) {
      ranges_m[i] = std::numeric_limits<float>::infinity();
    } else if (range == 0 || range > kFirstErrorCode) {
      ranges_m[i] = std::numeric_limits<float>::quiet_NaN();
    } else {
      ranges_m[i] = static_cast<float>(range) * scale;
    }
  }
  const std::size_t trailer = data.size() - pos;
  if (trailer == 3) {
    header.has_indices = true;
    header.scan_index = data[pos];
    header.telegram_index = data[pos + 1];
  } else if (trailer != 1) {
    return DecodeStatus::kBadTrailer;
  }
  header.status = data.back();
  return DecodeStatus::kOk;
}

}  // namespace nbvscout::sick
