// LocalModel: what the robot sends for every scan, the polylines of the
// local model m = (p, f) of Gonzalez-Banos et al. (1999) with the data the
// planner needs to place them: scan time, odometry pose, the sensing model
// (alpha, r, R, eta), the apexes of detected small objects and the open
// sectors: the bearing intervals whose beams saw no object within the
// laser's range (core/scan.hpp +inf), each the run of such beams widened by
// half a beam spacing either side. The safe region f is not sent: the base
// recomputes it from p, the open sectors and the sensing model. Without the
// open sectors the base could not tell a beam that saw nothing out to the
// laser's range (free up to R) from one that returned nothing usable, and in
// a hall wider than the range f shrank to the spirals around the few
// readings.
//
// Payload layout (field_codec.hpp, quantize.hpp):
//   varint model_seq | varint stamp (us) | zigzag x, y (mm), theta (1e-5 rad)
//   varint alpha, eta (1e-5 rad) and r, R (mm)
//   u8 view_stop (0..4)
//   varint polyline count, then per polyline: varint vertex count (>= 2),
//     its vertices as zig-zag mm deltas (dx, dy) from the previous vertex
//     (the first vertex of the scan from the sensor origin)
//   varint apex count, apexes delta-coded the same way
//   varint open sector count, then per sector: zigzag begin bearing and
//     varint width (1e-5 rad), in increasing bearing
// Vertices and apexes are in the sensor frame, |x|, |y| <= 1000 m; open
// sectors lie within the field of view, [-alpha / 2, alpha / 2], and must
// lie within a turn either side of the x axis, |bearing| <= kMaxSectorBearingRad
// (so a float carries them to well under the 1e-5 rad step).
// (Frame version 2 added the open sectors.)
//
// Memory: a LocalModel is 4.6 KiB inline (kMaxVertices vertices,
// kMaxPolylines counts, kMaxApexes apexes, kMaxOpenSectors sectors); the codecs use the caller's
// spans and never allocate. Both are O(vertices + apexes + sectors).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "core/point2f.hpp"
#include "core/pose2.hpp"
#include "offboard_link/codec_status.hpp"
#include "offboard_link/link_types.hpp"

namespace nbvscout::link {

inline constexpr std::size_t kMaxVertices = 401;  // one per beam of the largest LMS 2xx scan
inline constexpr std::size_t kMaxPolylines = 200;
inline constexpr std::size_t kMaxApexes = 64;
inline constexpr std::size_t kMaxOpenSectors = 64;
inline constexpr double kMaxSectorBearingRad = 2.0 * 3.14159265358979323846;
inline constexpr std::uint8_t kMaxViewStop = 4;  // the stops of a 360-degree view

// Bearings in radians, sensor frame, counter-clockwise: begin_rad < end_rad.
struct OpenSector {
  float begin_rad = 0.0F;
  float end_rad = 0.0F;
};

struct LocalModel {
  std::uint32_t model_seq = 0;  // set by the onboard link client
  double stamp_s = 0.0;         // scan time, onboard monotonic clock (s, >= 0)
  core::Pose2 odometry;               // robot pose at the scan, odometry frame
  SensorParams sensor;
  std::uint8_t view_stop = 0;  // k = 1..4: the scan of the k-th stop of a 360-degree view; 0: any other scan (streamed, batch)
  std::uint16_t polyline_count = 0;
  std::array<std::uint16_t, kMaxPolylines> polyline_vertices{};  // vertices in polyline i
  std::uint16_t vertex_count = 0;  // = sum of polyline_vertices
  std::array<core::Point2f, kMaxVertices> vertices{};  // polyline i follows polyline i-1
  std::uint16_t apex_count = 0;
  std::array<core::Point2f, kMaxApexes> apexes{};
  std::uint16_t open_sector_count = 0;
  std::array<OpenSector, kMaxOpenSectors> open_sectors{};  // increasing, disjoint

  // Appends a polyline; false if it has under 2 vertices or does not fit.
  [[nodiscard]] bool add_polyline(std::span<const core::Point2f> polyline) noexcept;
  [[nodiscard]] bool add_apex(core::Point2f apex) noexcept;
  // Appends an open sector; false if it is empty, beyond kMaxSectorBearingRad,
  // not after the last one, or does not fit.
  [[nodiscard]] bool add_open_sector(OpenSector sector) noexcept;
  // Vertices of polyline i (O(i)).
  [[nodiscard]] std::span<const core::Point2f> polyline(std::size_t i) const noexcept;
};

// Largest payload encode_local_model can produce.
[[nodiscard]] std::size_t max_local_model_bytes() noexcept;

EncodeResult encode_local_model(const LocalModel& model, std::span<std::uint8_t> out) noexcept;
CodecStatus decode_local_model(std::span<const std::uint8_t> in, LocalModel& model) noexcept;

}  // namespace nbvscout::link
