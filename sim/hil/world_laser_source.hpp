// WorldLaserSource: the LMS emulator's ScanSource (sim/lms_emulator) filled
// by the world simulator's laser: each scan the emulator takes is ray cast
// by SimulatedLaser (range noise, range and incidence limits, field of view
// as configured) from the sensor pose of the world's robot at the moment of
// the call, through world::RobotScanSource. The caller advances the robot to
// the scan's time before the emulator asks (HilSimulator::step pumps the
// drives first), so a scan shows where the robot truly is when it is taken.
// The emulator's beam geometry (angle_min, increment, beams of the LMS
// variant the driver chose) is passed through unchanged.
//
// Memory: the last scan's time and sensor pose. scan_at() is O(beams) ray
// casts, allocates nothing and throws nothing.
#pragma once

#include <cstdint>
#include <span>

#include "core/pose2.hpp"
#include "sim/lms_emulator/scan_source.hpp"
#include "sim/world/geometry.hpp"
#include "sim/world/robot_scan_source.hpp"

namespace nbvscout::hil {

class WorldLaserSource final : public lms_emulator::ScanSource {
 public:
  // `laser` must outlive the source.
  explicit WorldLaserSource(world::RobotScanSource& laser) noexcept : laser_(laser) {}

  bool scan_at(double t_s, const lms_emulator::BeamGeometry& g, std::span<float> ranges_m) override {
    if (g.beams == 0 || g.beams > ranges_m.size()) {
      ++bad_requests_;
      return false;
    }
    last_pose_ = laser_.sensor_pose();
    last_t_s_ = t_s;
    laser_.scan(g.angle_min, g.increment, ranges_m.first(g.beams));
    ++scans_;
    return true;
  }

  [[nodiscard]] std::uint64_t scans() const noexcept { return scans_; }
  [[nodiscard]] std::uint64_t bad_requests() const noexcept { return bad_requests_; }
  // Sensor pose (world frame) and emulator time of the last scan.
  [[nodiscard]] const core::Pose2& last_pose() const noexcept { return last_pose_; }
  [[nodiscard]] double last_t_s() const noexcept { return last_t_s_; }

 private:
  world::RobotScanSource& laser_;
  core::Pose2 last_pose_;
  double last_t_s_ = 0.0;
  std::uint64_t scans_ = 0;
  std::uint64_t bad_requests_ = 0;
};

}  // namespace nbvscout::hil
