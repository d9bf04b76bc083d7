#include "offboard_link/status.hpp"

#include "offboard_link/field_codec.hpp"

namespace nbvscout::link {

void Status::set(StatusCounter c, std::uint64_t v) noexcept {
  const auto i = static_cast<std::size_t>(c);
  if (i >= kMaxStatusCounters) return;
  counters[i] = v;
  if (counter_count <= i) counter_count = static_cast<std::uint8_t>(i + 1);
}

std::uint64_t Status::get(StatusCounter c) const noexcept {
  const auto i = static_cast<std::size_t>(c);
  return i < counter_count ? counters[i] : 0;
}

EncodeResult encode_status(const Status& s, std::span<std::uint8_t> out) noexcept {
  if (s.counter_count > kMaxStatusCounters) return {CodecStatus::kTooMany, 0};
  if (s.state > RobotState::kFault) return {CodecStatus::kBadEnum, 0};
  ByteWriter w(out);
  const bool values_ok = put_unsigned(w, s.stamp_s, kTime) && put_signed(w, s.odometry.x, kOdometryLength) &&
                         put_signed(w, s.odometry.y, kOdometryLength) &&
                         put_signed(w, s.odometry.theta, kAngle) && put_signed(w, s.speed_m_s, kSpeed) &&
                         put_signed(w, s.turn_rate_rad_s, kAngularRate);
  if (!values_ok) return {CodecStatus::kUnencodable, 0};
  w.u8(static_cast<std::uint8_t>(s.state));
  w.varint(s.faults);
  w.varint(s.counter_count);
  for (std::size_t i = 0; i < s.counter_count; ++i) w.varint(s.counters[i]);
  if (!w.ok()) return {CodecStatus::kBufferTooSmall, 0};
  return {CodecStatus::kOk, w.size()};
}

CodecStatus decode_status(std::span<const std::uint8_t> in, Status& s) noexcept {
  ByteReader r(in);
  const bool values_ok = get_unsigned(r, kTime, s.stamp_s) && get_signed(r, kOdometryLength, s.odometry.x) &&
                         get_signed(r, kOdometryLength, s.odometry.y) &&
                         get_signed(r, kAngle, s.odometry.theta) && get_signed(r, kSpeed, s.speed_m_s) &&
                         get_signed(r, kAngularRate, s.turn_rate_rad_s);
  if (!values_ok) return r.ok() ? CodecStatus::kOutOfRange : reader_status(r);
  const std::uint8_t state = r.u8();
  if (r.ok() && state > static_cast<std::uint8_t>(RobotState::kFault)) return CodecStatus::kBadEnum;
  s.state = static_cast<RobotState>(state);
  const std::uint64_t faults = r.varint();
  if (faults > UINT32_MAX) return CodecStatus::kOutOfRange;
  s.faults = static_cast<std::uint32_t>(faults);
  const std::uint64_t n = r.varint();
  if (n > kMaxStatusCounters) return r.ok() ? CodecStatus::kTooMany : reader_status(r);
  s.counter_count = static_cast<std::uint8_t>(n);
  for (std::size_t i = 0; i < n && r.ok(); ++i) s.counters[i] = r.varint();
  return reader_status(r);
}

}  // namespace nbvscout::link
