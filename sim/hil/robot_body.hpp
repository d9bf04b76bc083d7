// RobotBody: the drive emulator's wheels moving the world's robot. Each
// integration step's true wheel travel (sim/drive_emulator WheelTravelSink)
// becomes the unicycle command of a differential drive,
//   v = (left + right) / (2 dt),   omega = (right - left) / (track dt),
// which world::DiffDriveRobot integrates as an exact arc and sweeps against
// the walls; so the ground-truth pose comes from the world, and a wall stops
// the robot at the contact pose. A collision event is a contact of
// DiffDriveRobot (the steps that keep pushing against the same wall, and
// creeping steps that do not leave it, are one event); take_new_collision() hands each
// event out once, for the simulator to report it; pushing() says the last
// step drove into the wall (the wheels are stalled), for the simulator to
// fault the drives whenever they push.
//
// Memory: a few scalars. on_wheel_travel() is one DiffDriveRobot::step
// (O(chords * capsule query)); it allocates nothing and throws nothing.
#pragma once

#include <cstdint>

#include "sim/drive_emulator/wheel_travel_sink.hpp"
#include "sim/world/diff_drive_robot.hpp"

namespace nbvscout::hil {

class RobotBody final : public drive_emulator::WheelTravelSink {
 public:
  // `robot` must outlive the body; track_m: the true distance between the wheels.
  RobotBody(world::DiffDriveRobot& robot, double track_m) noexcept : robot_(robot), track_(track_m) {}

  void on_wheel_travel(double left_m, double right_m, double dt_s) noexcept override {
    if (left_m == 0.0 && right_m == 0.0) {
      v_ = omega_ = 0.0;
      pushing_ = false;
      return;
    }
    const double v = 0.5 * (left_m + right_m) / dt_s;
    const double omega = (right_m - left_m) / (track_ * dt_s);
    switch (robot_.step(v, omega, dt_s)) {
      case world::MoveStatus::kMoved:
        v_ = v;
        omega_ = omega;
        pushing_ = false;
        break;
      case world::MoveStatus::kCollision:
        v_ = omega_ = 0.0;
        if (robot_.contacts() != reported_) {
          reported_ = robot_.contacts();
          pending_ = true;
        }
        pushing_ = true;
        break;
      case world::MoveStatus::kBadCommand:
        ++bad_steps_;
        break;
    }
  }

  // True once for every new collision event.
  [[nodiscard]] bool take_new_collision() noexcept {
    const bool p = pending_;
    pending_ = false;
    return p;
  }
  [[nodiscard]] std::uint32_t collisions() const noexcept { return robot_.contacts(); }
  // Touching a wall since the last collision (until the robot has left it).
  [[nodiscard]] bool in_contact() const noexcept { return robot_.in_contact(); }
  // The last step drove into the wall.
  [[nodiscard]] bool pushing() const noexcept { return pushing_; }
  [[nodiscard]] std::uint64_t bad_steps() const noexcept { return bad_steps_; }
  // The robot's true speed over the last step (m/s, rad/s of motion time); 0 against a wall.
  [[nodiscard]] double v() const noexcept { return v_; }
  [[nodiscard]] double omega() const noexcept { return omega_; }

 private:
  world::DiffDriveRobot& robot_;
  double track_;
  double v_ = 0.0;
  double omega_ = 0.0;
  std::uint32_t reported_ = 0;
  std::uint64_t bad_steps_ = 0;
  bool pending_ = false;
  bool pushing_ = false;
};

}  // namespace nbvscout::hil
