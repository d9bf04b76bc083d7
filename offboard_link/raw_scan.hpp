// RawScan: one LMS scan as measured, sent only when the base asks for it
// (Command kRequestRawScan), e.g. to check the onboard fit.
//
// Payload layout: varint stamp (us) | zigzag odometry x, y (mm), theta
// (1e-5 rad) | angle_min and angle_increment as float32 bit patterns (so
// the beam geometry arrives exactly) | varint count | count ranges in mm,
// 0 = invalid beam (NaN), -1 = no object within range (+inf, core/scan.hpp;
// since frame version 2), each a zig-zag delta from the previous value
// (from 0).
//
// Memory: 1.6 KiB inline; codecs use the caller's spans, O(count).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/pose2.hpp"
#include "offboard_link/codec_status.hpp"
#include "offboard_link/link_types.hpp"

namespace nbvscout::link {

inline constexpr std::size_t kMaxRawBeams = 401;

struct RawScan {
  double stamp_s = 0.0;
  core::Pose2 odometry;
  float angle_min = 0.0F;        // rad, bearing of beam 0
  float angle_increment = 0.0F;  // rad
  std::uint16_t count = 0;
  std::array<float, kMaxRawBeams> range{};  // m; NaN (or <= 0) = invalid beam
};

EncodeResult encode_raw_scan(const RawScan& scan, std::span<std::uint8_t> out) noexcept;
CodecStatus decode_raw_scan(std::span<const std::uint8_t> in, RawScan& scan) noexcept;

}  // namespace nbvscout::link
