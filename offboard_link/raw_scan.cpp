#include "offboard_link/raw_scan.hpp"

#include <bit>
#include <cmath>
#include <limits>

#include "offboard_link/field_codec.hpp"

namespace nbvscout::link {

namespace {

constexpr std::int64_t kBeyondSteps = -1;  // no object within range

}  // namespace

EncodeResult encode_raw_scan(const RawScan& s, std::span<std::uint8_t> out) noexcept {
  if (s.count > kMaxRawBeams) return {CodecStatus::kTooMany, 0};
  if (!std::isfinite(s.angle_min) || !std::isfinite(s.angle_increment)) return {CodecStatus::kUnencodable, 0};
  ByteWriter w(out);
  bool values_ok = put_unsigned(w, s.stamp_s, kTime) && put_signed(w, s.odometry.x, kOdometryLength) &&
                   put_signed(w, s.odometry.y, kOdometryLength) && put_signed(w, s.odometry.theta, kAngle);
  w.u32le(std::bit_cast<std::uint32_t>(s.angle_min));
  w.u32le(std::bit_cast<std::uint32_t>(s.angle_increment));
  w.varint(s.count);
  std::int64_t prev = 0;
  for (std::size_t i = 0; values_ok && i < s.count; ++i) {
    std::int64_t mm = 0;
    const float r = s.range[i];
    if (std::isfinite(r) && r > 0.0F) {
      values_ok = to_steps(r, kRange, mm);
    } else if (std::isinf(r) && r > 0.0F) {
      mm = kBeyondSteps;
    }
    w.zigzag(mm - prev);
    prev = mm;
  }
  if (!values_ok) return {CodecStatus::kUnencodable, 0};
  if (!w.ok()) return {CodecStatus::kBufferTooSmall, 0};
  return {CodecStatus::kOk, w.size()};
}

CodecStatus decode_raw_scan(std::span<const std::uint8_t> in, RawScan& s) noexcept {
  ByteReader r(in);
  if (!get_unsigned(r, kTime, s.stamp_s) || !get_signed(r, kOdometryLength, s.odometry.x) ||
      !get_signed(r, kOdometryLength, s.odometry.y) || !get_signed(r, kAngle, s.odometry.theta)) {
    return r.ok() ? CodecStatus::kOutOfRange : reader_status(r);
  }
  s.angle_min = std::bit_cast<float>(r.u32le());
  s.angle_increment = std::bit_cast<float>(r.u32le());
  if (r.ok() && (!std::isfinite(s.angle_min) || !std::isfinite(s.angle_increment))) {
    return CodecStatus::kOutOfRange;
  }
  const std::uint64_t count = r.varint();
  if (count > kMaxRawBeams) return r.ok() ? CodecStatus::kTooMany : reader_status(r);
  s.count = static_cast<std::uint16_t>(count);
  std::int64_t mm = 0;
  for (std::size_t i = 0; i < s.count && r.ok(); ++i) {
    if (!get_delta_step(r, kRange, mm) || mm < kBeyondSteps) return r.ok() ? CodecStatus::kOutOfRange : reader_status(r);
    if (mm == kBeyondSteps) {
      s.range[i] = std::numeric_limits<float>::infinity();
    } else {
      s.range[i] = mm == 0 ? std::numeric_limits<float>::quiet_NaN() : static_cast<float>(from_steps(mm, kRange));
    }
  }
  return reader_status(r);
}

}  // namespace nbvscout::link
