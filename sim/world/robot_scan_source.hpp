// RobotScanSource: the ScanSource of the simulated robot: its laser, mounted
// at a fixed pose on the base, scans from the robot's pose at the time of
// the call. O(beams) per scan through SimulatedLaser::cast_regular; no heap.
#pragma once

#include "core/pose2.hpp"
#include "sim/world/diff_drive_robot.hpp"
#include "sim/world/geometry.hpp"
#include "sim/world/scan_source.hpp"
#include "sim/world/simulated_laser.hpp"

namespace nbvscout::world {

class RobotScanSource final : public ScanSource {
 public:
  // robot and laser must outlive the source; mount: the sensor's pose in the
  // robot frame (metres, radians).
  RobotScanSource(const DiffDriveRobot& robot, SimulatedLaser& laser, const core::Pose2& mount) noexcept
      : robot_(robot), laser_(laser), mount_(mount) {}

  void scan(double angle_min, double angle_increment, std::span<float> ranges) noexcept override {
    laser_.cast_regular(sensor_pose(), angle_min, angle_increment, ranges);
  }
  [[nodiscard]] core::Pose2 sensor_pose() const noexcept { return compose(robot_.pose(), mount_); }

 private:
  const DiffDriveRobot& robot_;
  SimulatedLaser& laser_;
  core::Pose2 mount_;
};

}  // namespace nbvscout::world
