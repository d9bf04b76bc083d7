#include "sim/lms_emulator/lms_device.hpp"

#include <array>
#include <cmath>
#include <cstring>
#include <limits>

#include "onboard/sick/lms_commands.hpp"
#include "onboard/sick/lms_status.hpp"
#include "onboard/sick/measured_values.hpp"
#include "onboard/sick/telegram.hpp"

namespace nbvscout::lms_emulator {

namespace {

// Placeholder error pair for DeviceOptions::device_error; the meaning of
// the type and number bytes is not documented in the sources used.
constexpr std::uint8_t kErrorType = 0x04;
constexpr std::uint8_t kErrorNumber = 0x01;

void copy_chars(std::array<char, sick::kVersionChars>& to, const char* from) noexcept {
  for (std::size_t i = 0; i < to.size(); ++i) to[i] = from[i];
}

// NaN (no echo) is "measured value not valid"; +inf (no object within
// range) and ranges past the largest value are "greater than the maximum".
std::uint16_t encode_range(float r, bool mm) noexcept {
  if (std::isinf(r) && r > 0.0F) return sick::kBeyondRangeCode;
  if (!std::isfinite(r) || r <= 0.0F) return sick::kInvalidCode;
  const double units = static_cast<double>(r) * (mm ? 1000.0 : 100.0);
  const long v = std::lround(units);
  if (v <= 0) return sick::kInvalidCode;
  if (v >= sick::kFirstErrorCode) return sick::kBeyondRangeCode;
  return static_cast<std::uint16_t>(v);
}

}  // namespace

LmsDevice::LmsDevice(const DeviceOptions& options)
    : options_(options),
      baud_(options.initial_baud),
      angle_deg_(options.angle_deg),
      resolution_cdeg_(options.resolution_cdeg),
      streaming_(options.initially_streaming),
      op_mode_(options.initially_streaming ? sick::mode::kContinuous : sick::mode::kStopStreaming) {
  config_.fill(0);
  config_[0] = 0x00;  // blanking
  config_[2] = 0x46;  // sensitivity, as shipped
  config_[5] = 0x00;  // measuring mode: 8/80 m, reflector bits
  config_[sick::kConfigUnitsOffset] = sick::kConfigUnitsCentimetres;
}

std::size_t LmsDevice::beams() const noexcept {
  return static_cast<std::size_t>(angle_deg_) * 100U / resolution_cdeg_ + 1U;
}

double LmsDevice::scan_period_s() const noexcept {
  double period = 1.0 / 75.0;
  if (resolution_cdeg_ == 50) period *= 2.0;
  if (resolution_cdeg_ == 25) period *= 4.0;
  return period;
}

void LmsDevice::reply(std::uint8_t command, std::span<const std::uint8_t> data, double not_before_s) {
  std::array<std::uint8_t, sick::kMaxTelegramBytes> buffer{};
  std::vector<std::uint8_t> payload(data.begin(), data.end());
  payload.push_back(options_.status_byte);
  const auto address = static_cast<std::uint8_t>(sick::kLmsToHost | options_.address);
  const std::size_t n = sick::encode_telegram(address, command, payload, buffer);
  queue_.push_back(WireSegment{std::vector<std::uint8_t>(buffer.begin(), buffer.begin() + static_cast<long>(n)),
                               baud_, not_before_s, false});
}

void LmsDevice::ack(double now_s) { queue_.push_back(WireSegment{{sick::kAck}, baud_, now_s, false}); }

void LmsDevice::nak(double now_s) {
  ++counters_.naks;
  queue_.push_back(WireSegment{{sick::kNak}, baud_, now_s, false});
}

void LmsDevice::receive(std::span<const std::uint8_t> bytes, double now_s) {
  for (const std::uint8_t b : bytes) {
    const std::uint64_t bad_before = framer_.counters().bad_crc;
    framer_.feed(std::span<const std::uint8_t>(&b, 1), [&](sick::TelegramFramer::Event e, const sick::TelegramView& t) {
      if (e == sick::TelegramFramer::Event::kTelegram && (t.address & sick::kLmsToHost) == 0) handle(t, now_s);
    });
    if (framer_.counters().bad_crc != bad_before) nak(now_s);
  }
}

void LmsDevice::handle(const sick::TelegramView& t, double now_s) {
  ++counters_.requests;
  const std::uint8_t r = static_cast<std::uint8_t>(t.command | sick::kReplyBit);
  switch (t.command) {
    case sick::command::kStatus:
      ack(now_s);
      status_reply(r, now_s);
      return;
    case sick::command::kErrors: {
      ack(now_s);
      std::vector<std::uint8_t> errors;
      if (options_.device_error) errors = {kErrorType, kErrorNumber};
      reply(r, errors, now_s);
      return;
    }
    case sick::command::kType: {
      ack(now_s);
      std::array<std::uint8_t, sick::kTypeReplyData> type{};
      type.fill(' ');
      const char name[] = "LMS200;30106";
      std::memcpy(type.data(), name, sizeof(name) - 1);
      reply(r, type, now_s);
      return;
    }
    case sick::command::kVariant: {
      if (t.data.size() != 4) {
        nak(now_s);
        return;
      }
      ack(now_s);
      const auto angle = static_cast<std::uint16_t>(t.data[0] | (t.data[1] << 8U));
      const auto res = static_cast<std::uint16_t>(t.data[2] | (t.data[3] << 8U));
      const bool ok = (angle == 180 && (res == 50 || res == 100)) ||
                      (angle == 100 && (res == 25 || res == 50 || res == 100));
      if (ok && (angle != angle_deg_ || res != resolution_cdeg_)) {
        streaming_ = false;  // the LMS stops sending when the variant changes mid-stream
        op_mode_ = sick::mode::kStopStreaming;
        first_beam_ = last_beam_ = 0;
        angle_deg_ = angle;
        resolution_cdeg_ = res;
      }
      const std::array<std::uint8_t, 5> data{static_cast<std::uint8_t>(ok ? 1 : 0),
                                             static_cast<std::uint8_t>(angle_deg_ & 0xFFU),
                                             static_cast<std::uint8_t>(angle_deg_ >> 8U),
                                             static_cast<std::uint8_t>(resolution_cdeg_ & 0xFFU),
                                             static_cast<std::uint8_t>(resolution_cdeg_ >> 8U)};
      reply(r, data, now_s);
      return;
    }
    case sick::command::kReadConfiguration:
      ack(now_s);
      reply(r, config_, now_s);
      return;
    case sick::command::kWriteConfiguration: {
      if (t.data.size() != sick::kConfigBytes) {
        nak(now_s);
        return;
      }
      ack(now_s);
      std::array<std::uint8_t, 1 + sick::kConfigBytes> data{};
      if (installation_) {
        std::memcpy(config_.data(), t.data.data(), sick::kConfigBytes);
        ++counters_.config_writes;
        data[0] = 1;
      }
      std::memcpy(data.data() + 1, config_.data(), sick::kConfigBytes);
      reply(r, data, now_s + (installation_ ? options_.eeprom_write_s : 0.0));
      return;
    }
    case sick::command::kOperatingMode:
      if (t.data.empty()) {
        nak(now_s);
        return;
      }
      ack(now_s);
      mode_change(t.data, now_s);
      return;
    default:
      nak(now_s);
      return;
  }
}

void LmsDevice::mode_change(std::span<const std::uint8_t> data, double now_s) {
  const std::uint8_t m = data[0];
  std::uint8_t result = sick::kModeChangeDone;
  std::uint32_t new_baud = 0;
  switch (m) {
    case sick::mode::kInstallation: {
      const bool password = data.size() == 9 && std::memcmp(data.data() + 1, sick::kInstallationPassword, 8) == 0;
      if (password) {
        installation_ = true;
        streaming_ = false;
        op_mode_ = m;
      } else {
        result = 0x02;
      }
      break;
    }
    case sick::mode::kContinuous:
      installation_ = false;
      streaming_ = true;
      mean_of_ = 0;
      first_beam_ = last_beam_ = 0;
      op_mode_ = m;
      break;
    case sick::mode::kStopStreaming:
      installation_ = false;
      streaming_ = false;
      op_mode_ = m;
      break;
    case sick::mode::kMeanValues:
    case sick::mode::kMeanSubrange: {
      const bool sub = m == sick::mode::kMeanSubrange;
      const std::size_t need = sub ? 6 : 2;
      const std::uint16_t first = sub && data.size() == need ? static_cast<std::uint16_t>(data[2] | (data[3] << 8U)) : 0;
      const std::uint16_t last = sub && data.size() == need ? static_cast<std::uint16_t>(data[4] | (data[5] << 8U)) : 0;
      if (data.size() == need && data[1] >= 2 && data[1] <= 250 && (!sub || subrange_ok(first, last))) {
        installation_ = false;
        streaming_ = true;
        mean_of_ = data[1];
        mean_count_ = 0;
        first_beam_ = first;
        last_beam_ = last;
        op_mode_ = m;
      } else {
        result = 0x01;
      }
      break;
    }
    case sick::mode::kSubrange: {
      const std::uint16_t first = data.size() == 5 ? static_cast<std::uint16_t>(data[1] | (data[2] << 8U)) : 0;
      const std::uint16_t last = data.size() == 5 ? static_cast<std::uint16_t>(data[3] | (data[4] << 8U)) : 0;
      if (subrange_ok(first, last)) {
        installation_ = false;
        streaming_ = true;
        mean_of_ = 0;
        first_beam_ = first;
        last_beam_ = last;
        op_mode_ = m;
      } else {
        result = 0x01;
      }
      break;
    }
    case sick::mode::kBaud9600:
    case sick::mode::kBaud38400:
    case sick::mode::kBaud500000:
      new_baud = sick::baud_of_mode_byte(m);
      break;
    default:
      result = 0x01;
      break;
  }
  const std::array<std::uint8_t, 1> reply_data{result};
  reply(static_cast<std::uint8_t>(sick::command::kOperatingMode | sick::kReplyBit), reply_data, now_s);
  if (new_baud != 0) {
    baud_ = new_baud;  // everything after the reply goes at the new rate
    ++counters_.baud_changes;
  }
}

void LmsDevice::on_wire_idle(double now_s) {
  if (waiting_scan_.bytes.empty() || !queue_.empty()) return;
  waiting_scan_.not_before_s = now_s;
  queue_.push_back(std::move(waiting_scan_));
  waiting_scan_ = WireSegment{};
  ++counters_.scan_telegrams;
}

bool LmsDevice::subrange_ok(std::uint16_t first, std::uint16_t last) const noexcept {
  return first >= 1 && first <= last && last <= beams();
}

void LmsDevice::status_reply(std::uint8_t r, double now_s) {
  sick::LmsStatus st;
  copy_chars(st.software_version, "V02.30 ");
  copy_chars(st.prom_version, "X01.27 ");
  st.operating_mode = op_mode_;
  st.device_status = options_.device_error ? 0x01 : 0x00;
  st.variant = 0x00;  // standard LMS 2xx type 6
  st.measuring_mode = config_[sick::kConfigMeasuringModeOffset];
  st.angle_deg = angle_deg_;
  st.resolution_cdeg = resolution_cdeg_;
  st.baud_word = sick::status_baud_word(baud_);
  st.address = options_.address;
  st.units = config_[sick::kConfigUnitsOffset];
  std::array<std::uint8_t, sick::kStatusReplyData> block{};
  (void)sick::encode_status_block(st, block);
  reply(r, block, now_s);
}

void LmsDevice::send_scan(std::span<const float> ranges_m, std::uint8_t averaged, double now_s) {
  bool busy = false;
  for (const WireSegment& s : queue_) busy = busy || s.scan;
  const bool mm = millimetres();
  const bool sub = first_beam_ != 0 && last_beam_ <= ranges_m.size();
  if (sub) ranges_m = ranges_m.subspan(first_beam_ - 1U, static_cast<std::size_t>(last_beam_ - first_beam_) + 1U);
  std::vector<std::uint8_t> data;
  data.reserve(10 + 2 * ranges_m.size());
  const auto put16 = [&data](std::uint16_t v) {
    data.push_back(static_cast<std::uint8_t>(v & 0xFFU));
    data.push_back(static_cast<std::uint8_t>(v >> 8U));
  };
  if (averaged > 1) data.push_back(averaged);
  if (sub) {
    put16(first_beam_);
    put16(last_beam_);
  }
  put16(static_cast<std::uint16_t>(ranges_m.size() | ((mm ? 1U : 0U) << 14U)));
  for (const float r : ranges_m) put16(encode_range(r, mm));
  if ((config_[sick::kConfigAvailabilityOffset] & sick::kAvailabilityRealTimeIndices) != 0) {
    data.push_back(scan_index_);
    data.push_back(telegram_index_);
  }
  ++scan_index_;
  ++telegram_index_;
  std::uint8_t cmd = averaged > 1 ? sick::reply::kMeanMeasuredValues : sick::reply::kMeasuredValues;
  if (sub) cmd = averaged > 1 ? sick::reply::kMeanSubrangeValues : sick::reply::kSubrangeValues;
  reply(cmd, data, now_s);
  queue_.back().scan = true;
  if (!busy) {
    ++counters_.scan_telegrams;
    return;
  }
  if (!waiting_scan_.bytes.empty()) ++counters_.scans_not_sent;
  waiting_scan_ = std::move(queue_.back());
  queue_.pop_back();
}

void LmsDevice::on_scan(std::span<const float> ranges_m, double now_s) {
  if (!streaming_) return;
  if (mean_of_ < 2) {
    send_scan(ranges_m, 1, now_s);
    return;
  }
  if (mean_count_ == 0) {
    mean_sum_.assign(ranges_m.size(), 0.0);
    mean_valid_.assign(ranges_m.size(), 0);
    mean_beyond_.assign(ranges_m.size(), 0);
  }
  for (std::size_t i = 0; i < ranges_m.size() && i < mean_sum_.size(); ++i) {
    if (std::isfinite(ranges_m[i])) {
      mean_sum_[i] += ranges_m[i];
      ++mean_valid_[i];
    } else if (std::isinf(ranges_m[i]) && ranges_m[i] > 0.0F) {
      ++mean_beyond_[i];
    }
  }
  if (++mean_count_ < mean_of_) return;
  std::vector<float> mean(mean_sum_.size());
  for (std::size_t i = 0; i < mean.size(); ++i) {
    if (mean_valid_[i] > 0) {
      mean[i] = static_cast<float>(mean_sum_[i] / mean_valid_[i]);
    } else {
      mean[i] = mean_beyond_[i] > 0 ? std::numeric_limits<float>::infinity() : std::nanf("");
    }
  }
  mean_count_ = 0;
  send_scan(mean, mean_of_, now_s);
}

}  // namespace nbvscout::lms_emulator
