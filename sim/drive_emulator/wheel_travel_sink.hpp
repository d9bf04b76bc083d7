// WheelTravelSink: where the drive emulator's true wheel motion goes when a
// world simulator, not the emulator's own dead reckoning, decides where the
// robot ends up (sim/hil couples it to the world's DiffDriveRobot, whose
// walls can stop the robot). DriveEmulator calls on_wheel_travel() once per
// integration step (at most 1 ms of motion) with each wheel's true travel
// (metres at the rim, forward positive, slip applied) over dt_s seconds of
// motion time. Implementations state their own cost; no memory here.
#pragma once

namespace nbvscout::drive_emulator {

class WheelTravelSink {
 public:
  WheelTravelSink() = default;
  WheelTravelSink(const WheelTravelSink&) = delete;
  WheelTravelSink& operator=(const WheelTravelSink&) = delete;
  virtual ~WheelTravelSink() = default;

  virtual void on_wheel_travel(double left_m, double right_m, double dt_s) noexcept = 0;
};

}  // namespace nbvscout::drive_emulator
