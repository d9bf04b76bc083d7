// Helpers shared by the link tests: keys, deterministic sample messages and
// their comparison at the wire format's resolution.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <cstdint>
#include <vector>

#include "offboard_link/command.hpp"
#include "offboard_link/link_key.hpp"
#include "offboard_link/local_model.hpp"
#include "offboard_link/raw_scan.hpp"
#include "offboard_link/status.hpp"

namespace nbvscout::link::test {

inline LinkKey key_of(std::uint8_t seed) {
  std::array<std::uint8_t, LinkKey::kBytes> b{};
  for (std::size_t i = 0; i < b.size(); ++i) b[i] = static_cast<std::uint8_t>(seed * 31U + i * 7U + 1U);
  return LinkKey(b);
}

// A model shaped like a room corner seen from inside, varied by `i`.
inline LocalModel sample_model(std::uint32_t i) {
  LocalModel m;
  m.stamp_s = 100.0 + 0.033 * i;
  m.odometry = core::Pose2{0.1 * i, -0.05 * i, 0.01 * i - 1.0};
  m.sensor = SensorParams{3.14159, 0.05, 8.0, 1.0};
  m.view_stop = static_cast<std::uint8_t>(i % 5);
  const float d = 0.001F * static_cast<float>(i % 50);
  const std::array<core::Point2f, 3> wall{core::Point2f{2.0F + d, -1.5F}, core::Point2f{2.0F + d, 1.0F}, core::Point2f{-0.7F, 1.25F - d}};
  const std::array<core::Point2f, 2> box{core::Point2f{0.8F, -0.4F}, core::Point2f{1.1F + d, -0.45F}};
  EXPECT_TRUE(m.add_polyline(wall));
  EXPECT_TRUE(m.add_polyline(box));
  EXPECT_TRUE(m.add_apex(core::Point2f{1.5F, 0.2F + d}));
  EXPECT_TRUE(m.add_open_sector(OpenSector{-1.2F, -0.9F + d}));
  EXPECT_TRUE(m.add_open_sector(OpenSector{0.4F, 0.4125F}));
  return m;
}

inline void expect_same_model(const LocalModel& a, const LocalModel& b) {
  EXPECT_EQ(a.model_seq, b.model_seq);
  EXPECT_NEAR(a.stamp_s, b.stamp_s, 0.5e-6);
  EXPECT_NEAR(a.odometry.x, b.odometry.x, 0.5e-3);
  EXPECT_NEAR(a.odometry.y, b.odometry.y, 0.5e-3);
  EXPECT_NEAR(a.odometry.theta, b.odometry.theta, 0.5e-5);
  EXPECT_NEAR(a.sensor.fov_rad, b.sensor.fov_rad, 0.5e-5);
  EXPECT_NEAR(a.sensor.min_range_m, b.sensor.min_range_m, 0.5e-3);
  EXPECT_NEAR(a.sensor.max_range_m, b.sensor.max_range_m, 0.5e-3);
  EXPECT_NEAR(a.sensor.max_incidence_rad, b.sensor.max_incidence_rad, 0.5e-5);
  EXPECT_EQ(a.view_stop, b.view_stop);
  ASSERT_EQ(a.polyline_count, b.polyline_count);
  ASSERT_EQ(a.vertex_count, b.vertex_count);
  for (std::size_t i = 0; i < a.polyline_count; ++i) EXPECT_EQ(a.polyline_vertices[i], b.polyline_vertices[i]);
  for (std::size_t i = 0; i < a.vertex_count; ++i) {
    EXPECT_NEAR(a.vertices[i].x, b.vertices[i].x, 0.5e-3 + 1e-6);
    EXPECT_NEAR(a.vertices[i].y, b.vertices[i].y, 0.5e-3 + 1e-6);
  }
  ASSERT_EQ(a.apex_count, b.apex_count);
  for (std::size_t i = 0; i < a.apex_count; ++i) {
    EXPECT_NEAR(a.apexes[i].x, b.apexes[i].x, 0.5e-3 + 1e-6);
    EXPECT_NEAR(a.apexes[i].y, b.apexes[i].y, 0.5e-3 + 1e-6);
  }
  ASSERT_EQ(a.open_sector_count, b.open_sector_count);
  for (std::size_t i = 0; i < a.open_sector_count; ++i) {
    EXPECT_NEAR(a.open_sectors[i].begin_rad, b.open_sectors[i].begin_rad, 0.5e-5 + 1e-6);
    EXPECT_NEAR(a.open_sectors[i].end_rad, b.open_sectors[i].end_rad, 1e-5 + 1e-6);
  }
}

inline RawScan sample_raw_scan() {
  RawScan s;
  s.stamp_s = 12.5;
  s.odometry = core::Pose2{1.0, 2.0, 0.5};
  s.angle_min = -1.5707964F;
  s.angle_increment = 0.017453292F;
  s.count = 181;
  for (std::size_t i = 0; i < s.count; ++i) s.range[i] = 1.0F + 0.01F * static_cast<float>(i);
  s.range[7] = std::nanf("");
  s.range[8] = std::numeric_limits<float>::infinity();  // no object within range
  s.range[180] = std::numeric_limits<float>::infinity();
  return s;
}

inline Status sample_status() {
  Status s;
  s.stamp_s = 42.25;
  s.odometry = core::Pose2{3.0, -1.0, 0.25};
  s.speed_m_s = 0.2;
  s.turn_rate_rad_s = -0.1;
  s.state = RobotState::kMoving;
  s.faults = fault::kLaserReconnecting;
  return s;
}

// One command of every kind, with values inside the default limits.
inline std::vector<Command> sample_commands() {
  std::vector<Command> out;
  Command c;
  c.kind = CommandKind::kStop;
  out.push_back(c);
  c = Command{};
  c.kind = CommandKind::kWaypointPath;
  c.waypoint_count = 3;
  c.waypoints[0] = Waypoint{1.0, 0.0, 0.2};
  c.waypoints[1] = Waypoint{2.0, 1.0, 0.25};
  c.waypoints[2] = Waypoint{2.0, 3.0, 0.1};
  out.push_back(c);
  c = Command{};
  c.kind = CommandKind::kRotate;
  c.angle_rad = -1.2;
  c.rate_rad_s = 0.5;
  out.push_back(c);
  c = Command{};
  c.kind = CommandKind::kView360;
  c.rate_rad_s = 0.6;
  out.push_back(c);
  c = Command{};
  c.kind = CommandKind::kSetSpeedMode;
  c.scans_per_s = 5;
  out.push_back(c);
  c = Command{};
  c.kind = CommandKind::kSetBatch;
  c.batch = 10;
  out.push_back(c);
  c = Command{};
  c.kind = CommandKind::kSetAveraging;
  c.averaging = 4;
  out.push_back(c);
  c = Command{};
  c.kind = CommandKind::kSetContinuous;
  c.continuous = true;
  out.push_back(c);
  c = Command{};
  c.kind = CommandKind::kRequestRawScan;
  out.push_back(c);
  return out;
}

inline void expect_same_command(const Command& a, const Command& b) {
  EXPECT_EQ(a.command_id, b.command_id);
  ASSERT_EQ(a.kind, b.kind);
  switch (a.kind) {
    case CommandKind::kWaypointPath:
      ASSERT_EQ(a.waypoint_count, b.waypoint_count);
      for (std::size_t i = 0; i < a.waypoint_count; ++i) {
        EXPECT_NEAR(a.waypoints[i].x_m, b.waypoints[i].x_m, 0.5e-3);
        EXPECT_NEAR(a.waypoints[i].y_m, b.waypoints[i].y_m, 0.5e-3);
        EXPECT_NEAR(a.waypoints[i].speed_m_s, b.waypoints[i].speed_m_s, 0.5e-3);
      }
      break;
    case CommandKind::kRotate:
      EXPECT_NEAR(a.angle_rad, b.angle_rad, 0.5e-5);
      EXPECT_NEAR(a.rate_rad_s, b.rate_rad_s, 0.5e-5);
      break;
    case CommandKind::kView360:
      EXPECT_NEAR(a.rate_rad_s, b.rate_rad_s, 0.5e-5);
      break;
    case CommandKind::kSetSpeedMode:
      EXPECT_EQ(a.scans_per_s, b.scans_per_s);
      break;
    case CommandKind::kSetBatch:
      EXPECT_EQ(a.batch, b.batch);
      break;
    case CommandKind::kSetAveraging:
      EXPECT_EQ(a.averaging, b.averaging);
      break;
    case CommandKind::kSetContinuous:
      EXPECT_EQ(a.continuous, b.continuous);
      break;
    case CommandKind::kStop:
    case CommandKind::kRequestRawScan:
      break;
  }
}

}  // namespace nbvscout::link::test
