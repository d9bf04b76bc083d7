#include "offboard_link/command.hpp"

#include "offboard_link/field_codec.hpp"

namespace nbvscout::link {

std::string_view describe(CommandKind k) noexcept {
  switch (k) {
    case CommandKind::kStop:
      return "stop";
    case CommandKind::kWaypointPath:
      return "waypoint path";
    case CommandKind::kRotate:
      return "rotate";
    case CommandKind::kView360:
      return "360 deg view";
    case CommandKind::kSetSpeedMode:
      return "set speed mode";
    case CommandKind::kSetBatch:
      return "set batch";
    case CommandKind::kSetAveraging:
      return "set averaging";
    case CommandKind::kSetContinuous:
      return "set continuous";
    case CommandKind::kRequestRawScan:
      return "request raw scan";
  }
  return "unknown";
}

EncodeResult encode_command(const Command& c, std::span<std::uint8_t> out) noexcept {
  ByteWriter w(out);
  w.varint(c.command_id);
  w.u8(static_cast<std::uint8_t>(c.kind));
  bool values_ok = true;
  switch (c.kind) {
    case CommandKind::kStop:
    case CommandKind::kRequestRawScan:
      break;
    case CommandKind::kWaypointPath: {
      if (c.waypoint_count == 0 || c.waypoint_count > kMaxWaypoints) return {CodecStatus::kTooMany, 0};
      w.varint(c.waypoint_count);
      StepPoint prev;
      for (std::size_t i = 0; values_ok && i < c.waypoint_count; ++i) {
        const Waypoint& p = c.waypoints[i];
        values_ok = put_point_delta(w, p.x_m, p.y_m, kOdometryLength, prev) &&
                    put_unsigned(w, p.speed_m_s, kSpeed);
      }
      break;
    }
    case CommandKind::kRotate:
      values_ok = put_signed(w, c.angle_rad, kAngle) && put_unsigned(w, c.rate_rad_s, kAngularRate);
      break;
    case CommandKind::kView360:
      values_ok = put_unsigned(w, c.rate_rad_s, kAngularRate);
      break;
    case CommandKind::kSetSpeedMode:
      w.u8(c.scans_per_s);
      break;
    case CommandKind::kSetBatch:
      w.varint(c.batch);
      break;
    case CommandKind::kSetAveraging:
      w.u8(c.averaging);
      break;
    case CommandKind::kSetContinuous:
      w.u8(c.continuous ? 1 : 0);
      break;
    default:
      return {CodecStatus::kBadEnum, 0};
  }
  if (!values_ok) return {CodecStatus::kUnencodable, 0};
  if (!w.ok()) return {CodecStatus::kBufferTooSmall, 0};
  return {CodecStatus::kOk, w.size()};
}

CodecStatus decode_command(std::span<const std::uint8_t> in, Command& c) noexcept {
  ByteReader r(in);
  const std::uint64_t id = r.varint();
  if (id > UINT32_MAX) return CodecStatus::kOutOfRange;
  c.command_id = static_cast<std::uint32_t>(id);
  const std::uint8_t kind = r.u8();
  if (!r.ok()) return reader_status(r);
  if (kind > static_cast<std::uint8_t>(CommandKind::kRequestRawScan)) return CodecStatus::kBadEnum;
  c.kind = static_cast<CommandKind>(kind);
  bool values_ok = true;
  switch (c.kind) {
    case CommandKind::kStop:
    case CommandKind::kRequestRawScan:
      break;
    case CommandKind::kWaypointPath: {
      const std::uint64_t n = r.varint();
      if (!r.ok()) return reader_status(r);
      if (n == 0 || n > kMaxWaypoints) return CodecStatus::kTooMany;
      c.waypoint_count = static_cast<std::uint8_t>(n);
      StepPoint prev;
      for (std::size_t i = 0; values_ok && r.ok() && i < n; ++i) {
        Waypoint& p = c.waypoints[i];
        values_ok = get_point_delta(r, kOdometryLength, prev, p.x_m, p.y_m) &&
                    get_unsigned(r, kSpeed, p.speed_m_s);
      }
      break;
    }
    case CommandKind::kRotate:
      values_ok = get_signed(r, kAngle, c.angle_rad) && get_unsigned(r, kAngularRate, c.rate_rad_s);
      break;
    case CommandKind::kView360:
      values_ok = get_unsigned(r, kAngularRate, c.rate_rad_s);
      break;
    case CommandKind::kSetSpeedMode:
      c.scans_per_s = r.u8();
      break;
    case CommandKind::kSetBatch: {
      const std::uint64_t b = r.varint();
      if (b > UINT16_MAX) return CodecStatus::kOutOfRange;
      c.batch = static_cast<std::uint16_t>(b);
      break;
    }
    case CommandKind::kSetAveraging:
      c.averaging = r.u8();
      break;
    case CommandKind::kSetContinuous: {
      const std::uint8_t v = r.u8();
      if (v > 1) return CodecStatus::kOutOfRange;
      c.continuous = v == 1;
      break;
    }
  }
  if (!values_ok && r.ok()) return CodecStatus::kOutOfRange;
  return reader_status(r);
}

}  // namespace nbvscout::link
