// Field-level helpers of the payload codecs: one SI value as a zig-zag (or,
// when it cannot be negative, plain) varint of quantum steps (quantize.hpp),
// and point sequences delta-coded against the previous point.
//
// Delta coding: each point is sent as its step difference from the previous
// one (the first from the origin). Neighbouring vertices of a polyline are
// centimetres to metres apart, so a coordinate usually costs 1-2 bytes
// instead of 3. A decoded delta beyond twice the field bound, or a running
// value beyond the bound, is rejected before it is added, so nothing
// overflows.
//
// No memory; every call O(1).
#pragma once

#include <cstdint>

#include "offboard_link/byte_reader.hpp"
#include "offboard_link/byte_writer.hpp"
#include "offboard_link/quantize.hpp"

namespace nbvscout::link {

// Encoders return false (and fail the writer) for NaN, inf or out-of-bound values.
[[nodiscard]] inline bool put_signed(ByteWriter& w, double v, const Quantum& q) noexcept {
  std::int64_t s = 0;
  if (!to_steps(v, q, s)) {
    w.fail();
    return false;
  }
  w.zigzag(s);
  return true;
}

[[nodiscard]] inline bool put_unsigned(ByteWriter& w, double v, const Quantum& q) noexcept {
  std::int64_t s = 0;
  if (!to_steps(v, q, s) || s < 0) {
    w.fail();
    return false;
  }
  w.varint(static_cast<std::uint64_t>(s));
  return true;
}

// Decoders return false when the value read is out of its bound.
[[nodiscard]] inline bool get_signed(ByteReader& r, const Quantum& q, double& v) noexcept {
  const std::int64_t s = r.zigzag();
  if (!steps_in_range(s, q)) return false;
  v = from_steps(s, q);
  return true;
}

[[nodiscard]] inline bool get_unsigned(ByteReader& r, const Quantum& q, double& v) noexcept {
  const std::uint64_t s = r.varint();
  if (s > static_cast<std::uint64_t>(q.max_steps())) return false;
  v = from_steps(static_cast<std::int64_t>(s), q);
  return true;
}

// The previous point of a delta-coded sequence, in steps.
struct StepPoint {
  std::int64_t x = 0;
  std::int64_t y = 0;
};

[[nodiscard]] inline bool put_point_delta(ByteWriter& w, double x, double y, const Quantum& q,
                                          StepPoint& prev) noexcept {
  StepPoint cur;
  if (!to_steps(x, q, cur.x) || !to_steps(y, q, cur.y)) {
    w.fail();
    return false;
  }
  w.zigzag(cur.x - prev.x);
  w.zigzag(cur.y - prev.y);
  prev = cur;
  return true;
}

[[nodiscard]] inline bool get_delta_step(ByteReader& r, const Quantum& q, std::int64_t& value) noexcept {
  const std::int64_t d = r.zigzag();
  const std::int64_t m = q.max_steps();
  if (d > 2 * m || d < -2 * m) return false;
  const std::int64_t next = value + d;
  if (!steps_in_range(next, q)) return false;
  value = next;
  return true;
}

[[nodiscard]] inline bool get_point_delta(ByteReader& r, const Quantum& q, StepPoint& prev, double& x,
                                          double& y) noexcept {
  if (!get_delta_step(r, q, prev.x) || !get_delta_step(r, q, prev.y)) return false;
  x = from_steps(prev.x, q);
  y = from_steps(prev.y, q);
  return true;
}

}  // namespace nbvscout::link
