// DriveEmulator: the robot base's two wheel drives (EmulatedDrive) and the
// ground truth of where their wheels take the robot.
//
// Time comes in as an argument. advance() integrates both motors and the
// ground-truth pose in steps of at most 1 ms (midpoint rule on the true wheel
// travel), then lets the drives send due heartbeats; on_frame() first
// advances to the frame's time, so a SYNC samples both encoders at the same
// instant. The true wheel travel is the motor's travel converted with the
// configured kinematics times (1 - slip) per wheel: slip is what makes the
// master's odometry wrong, encoder noise what makes it noisy. The world
// simulator either reads ground_truth() or takes every step's wheel travel
// through a WheelTravelSink (set_wheel_travel_sink) and keeps its own truth.
// time_scale > 1 runs the motion faster than the wall clock (motion seconds
// per wall second: the motors integrate, and ramp, over scaled time) while
// the protocol's timing (heartbeats, the master's heartbeat watch) stays on
// the wall clock the bus runs on.
//
// This is simulation code: it may allocate. Complexity: O(elapsed / 1 ms) per advance.
#pragma once

#include <cstdint>
#include <vector>

#include "core/pose2.hpp"
#include "onboard/base/base_config.hpp"
#include "onboard/base/diff_drive_kinematics.hpp"
#include "onboard/base/twist2d.hpp"
#include "sim/drive_emulator/emulated_drive.hpp"
#include "sim/drive_emulator/wheel_travel_sink.hpp"

namespace nbvscout::drive_emulator {

struct DriveEmulatorOptions {
  base::BaseConfig base;              // node ids, kinematics, mounting
  double slip_left = 0.0;             // fraction of motor travel lost at the left wheel, 0..1
  double slip_right = 0.0;
  double encoder_noise_counts = 0.0;  // standard deviation, counts
  std::uint32_t seed = 1;
  double time_scale = 1.0;            // motion seconds per wall second, > 0
};

class DriveEmulator {
 public:
  using Frames = EmulatedDrive::Frames;
  enum class Side : std::uint8_t { kLeft, kRight };

  explicit DriveEmulator(const DriveEmulatorOptions& options);

  void power_on(std::int64_t now_ns, Frames& out);
  void on_frame(const core::CanFrame& f, std::int64_t now_ns, Frames& out);
  void advance(std::int64_t now_ns, Frames& out);

  [[nodiscard]] EmulatedDrive& drive(Side s) { return s == Side::kLeft ? left_ : right_; }
  [[nodiscard]] const EmulatedDrive& drive(Side s) const { return s == Side::kLeft ? left_ : right_; }
  [[nodiscard]] const core::Pose2& ground_truth() const { return truth_; }
  [[nodiscard]] base::Twist2D ground_truth_twist() const { return twist_; }
  void reset_ground_truth(core::Pose2 pose) { truth_ = pose; }
  // Every later integration step's wheel travel goes to `sink` (nullptr: none).
  void set_wheel_travel_sink(WheelTravelSink* sink) { sink_ = sink; }

 private:
  DriveEmulatorOptions options_;
  base::DiffDriveKinematics kinematics_;
  EmulatedDrive left_;
  EmulatedDrive right_;
  core::Pose2 truth_{};
  base::Twist2D twist_{};
  WheelTravelSink* sink_ = nullptr;
  std::int64_t now_ns_ = 0;
  bool started_ = false;
};

}  // namespace nbvscout::drive_emulator
