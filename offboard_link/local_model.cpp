#include "offboard_link/local_model.hpp"

#include "offboard_link/field_codec.hpp"

namespace nbvscout::link {

namespace {

bool put_pose(ByteWriter& w, const core::Pose2& p) noexcept {
  return put_signed(w, p.x, kOdometryLength) && put_signed(w, p.y, kOdometryLength) &&
         put_signed(w, p.theta, kAngle);
}

bool get_pose(ByteReader& r, core::Pose2& p) noexcept {
  return get_signed(r, kOdometryLength, p.x) && get_signed(r, kOdometryLength, p.y) &&
         get_signed(r, kAngle, p.theta);
}

bool put_sensor(ByteWriter& w, const SensorParams& s) noexcept {
  return put_unsigned(w, s.fov_rad, kAngle) && put_unsigned(w, s.min_range_m, kRange) &&
         put_unsigned(w, s.max_range_m, kRange) && put_unsigned(w, s.max_incidence_rad, kAngle);
}

bool get_sensor(ByteReader& r, SensorParams& s) noexcept {
  return get_unsigned(r, kAngle, s.fov_rad) && get_unsigned(r, kRange, s.min_range_m) &&
         get_unsigned(r, kRange, s.max_range_m) && get_unsigned(r, kAngle, s.max_incidence_rad);
}

}  // namespace

bool LocalModel::add_polyline(std::span<const core::Point2f> polyline) noexcept {
  if (polyline.size() < 2 || polyline_count >= kMaxPolylines ||
      polyline.size() > kMaxVertices - vertex_count) {
    return false;
  }
  for (const core::Point2f& v : polyline) vertices[vertex_count++] = v;
  polyline_vertices[polyline_count++] = static_cast<std::uint16_t>(polyline.size());
  return true;
}

bool LocalModel::add_apex(core::Point2f apex) noexcept {
  if (apex_count >= kMaxApexes) return false;
  apexes[apex_count++] = apex;
  return true;
}

bool LocalModel::add_open_sector(OpenSector sector) noexcept {
  if (open_sector_count >= kMaxOpenSectors || !(sector.begin_rad < sector.end_rad) ||
      !(sector.begin_rad >= -kMaxSectorBearingRad) || !(sector.end_rad <= kMaxSectorBearingRad)) {
    return false;
  }
  if (open_sector_count > 0 && sector.begin_rad < open_sectors[open_sector_count - 1].end_rad) return false;
  open_sectors[open_sector_count++] = sector;
  return true;
}

std::span<const core::Point2f> LocalModel::polyline(std::size_t i) const noexcept {
  std::size_t begin = 0;
  for (std::size_t k = 0; k < i && k < polyline_count; ++k) begin += polyline_vertices[k];
  if (i >= polyline_count) return {};
  return std::span<const core::Point2f>(vertices.data() + begin, polyline_vertices[i]);
}

std::size_t max_local_model_bytes() noexcept {
  constexpr std::size_t kVarint64 = 10;
  constexpr std::size_t kVarint32 = 5;
  // Deltas are bounded by 2 x 1e6 steps: 4 varint bytes each.
  const std::size_t point = 2 * varint_bytes(zigzag_encode(-2 * kLocalLength.max_steps()));
  return kVarint32 + kVarint64 + 3 * kVarint64 + 4 * kVarint64 + 1 + varint_bytes(kMaxPolylines) +
         kMaxPolylines * varint_bytes(kMaxVertices) + kMaxVertices * point + varint_bytes(kMaxApexes) +
         kMaxApexes * point + varint_bytes(kMaxOpenSectors) + kMaxOpenSectors * 2 * kVarint64;
}

EncodeResult encode_local_model(const LocalModel& m, std::span<std::uint8_t> out) noexcept {
  if (m.polyline_count > kMaxPolylines || m.vertex_count > kMaxVertices || m.apex_count > kMaxApexes) {
    return {CodecStatus::kTooMany, 0};
  }
  std::size_t total = 0;
  for (std::size_t i = 0; i < m.polyline_count; ++i) {
    if (m.polyline_vertices[i] < 2) return {CodecStatus::kInconsistent, 0};
    total += m.polyline_vertices[i];
  }
  if (total != m.vertex_count) return {CodecStatus::kInconsistent, 0};
  if (m.view_stop > kMaxViewStop) return {CodecStatus::kUnencodable, 0};
  if (m.open_sector_count > kMaxOpenSectors) return {CodecStatus::kTooMany, 0};
  for (std::size_t i = 0; i < m.open_sector_count; ++i) {
    const OpenSector& o = m.open_sectors[i];
    if (!(o.begin_rad < o.end_rad) || (i > 0 && o.begin_rad < m.open_sectors[i - 1].end_rad)) {
      return {CodecStatus::kInconsistent, 0};
    }
    if (!(o.begin_rad >= -kMaxSectorBearingRad) || !(o.end_rad <= kMaxSectorBearingRad)) {
      return {CodecStatus::kUnencodable, 0};
    }
  }

  ByteWriter w(out);
  w.varint(m.model_seq);
  bool values_ok = put_unsigned(w, m.stamp_s, kTime) && put_pose(w, m.odometry) && put_sensor(w, m.sensor);
  w.u8(m.view_stop);
  w.varint(m.polyline_count);
  StepPoint prev;
  std::size_t v = 0;
  for (std::size_t i = 0; values_ok && i < m.polyline_count; ++i) {
    w.varint(m.polyline_vertices[i]);
    for (std::size_t k = 0; values_ok && k < m.polyline_vertices[i]; ++k, ++v) {
      values_ok = put_point_delta(w, m.vertices[v].x, m.vertices[v].y, kLocalLength, prev);
    }
  }
  w.varint(m.apex_count);
  prev = StepPoint{};
  for (std::size_t i = 0; values_ok && i < m.apex_count; ++i) {
    values_ok = put_point_delta(w, m.apexes[i].x, m.apexes[i].y, kLocalLength, prev);
  }
  w.varint(m.open_sector_count);
  for (std::size_t i = 0; values_ok && i < m.open_sector_count; ++i) {
    const OpenSector& o = m.open_sectors[i];
    values_ok = put_signed(w, o.begin_rad, kAngle) &&
                put_unsigned(w, static_cast<double>(o.end_rad) - static_cast<double>(o.begin_rad), kAngle);
  }
  if (!values_ok) return {CodecStatus::kUnencodable, 0};
  if (!w.ok()) return {CodecStatus::kBufferTooSmall, 0};
  return {CodecStatus::kOk, w.size()};
}

CodecStatus decode_local_model(std::span<const std::uint8_t> in, LocalModel& m) noexcept {
  ByteReader r(in);
  const std::uint64_t seq = r.varint();
  if (seq > UINT32_MAX) return CodecStatus::kOutOfRange;
  m.model_seq = static_cast<std::uint32_t>(seq);
  if (!get_unsigned(r, kTime, m.stamp_s) || !get_pose(r, m.odometry) || !get_sensor(r, m.sensor)) {
    return r.ok() ? CodecStatus::kOutOfRange : reader_status(r);
  }
  m.view_stop = r.u8();
  if (!r.ok()) return reader_status(r);
  if (m.view_stop > kMaxViewStop) return CodecStatus::kOutOfRange;
  const std::uint64_t polylines = r.varint();
  if (polylines > kMaxPolylines) return r.ok() ? CodecStatus::kTooMany : reader_status(r);
  m.polyline_count = static_cast<std::uint16_t>(polylines);
  m.vertex_count = 0;
  StepPoint prev;
  for (std::size_t i = 0; i < m.polyline_count && r.ok(); ++i) {
    const std::uint64_t n = r.varint();
    if (!r.ok()) break;
    if (n < 2) return CodecStatus::kInconsistent;
    if (n > kMaxVertices - m.vertex_count) return CodecStatus::kTooMany;
    m.polyline_vertices[i] = static_cast<std::uint16_t>(n);
    for (std::size_t k = 0; k < n && r.ok(); ++k) {
      double x = 0.0;
      double y = 0.0;
      if (!get_point_delta(r, kLocalLength, prev, x, y)) return r.ok() ? CodecStatus::kOutOfRange : reader_status(r);
      m.vertices[m.vertex_count++] = core::Point2f{static_cast<float>(x), static_cast<float>(y)};
    }
  }
  const std::uint64_t apexes = r.varint();
  if (apexes > kMaxApexes) return r.ok() ? CodecStatus::kTooMany : reader_status(r);
  m.apex_count = static_cast<std::uint16_t>(apexes);
  prev = StepPoint{};
  for (std::size_t i = 0; i < m.apex_count && r.ok(); ++i) {
    double x = 0.0;
    double y = 0.0;
    if (!get_point_delta(r, kLocalLength, prev, x, y)) return r.ok() ? CodecStatus::kOutOfRange : reader_status(r);
    m.apexes[i] = core::Point2f{static_cast<float>(x), static_cast<float>(y)};
  }
  if (!r.ok()) return reader_status(r);
  const std::uint64_t sectors = r.varint();
  if (sectors > kMaxOpenSectors) return r.ok() ? CodecStatus::kTooMany : reader_status(r);
  m.open_sector_count = 0;
  for (std::size_t i = 0; i < sectors && r.ok(); ++i) {
    double begin = 0.0;
    double width = 0.0;
    if (!get_signed(r, kAngle, begin) || !get_unsigned(r, kAngle, width)) {
      return r.ok() ? CodecStatus::kOutOfRange : reader_status(r);
    }
    const OpenSector o{static_cast<float>(begin), static_cast<float>(begin + width)};
    if (!m.add_open_sector(o)) return CodecStatus::kInconsistent;
  }
  return reader_status(r);
}

}  // namespace nbvscout::link
