// HilSimulator: the emulated robot of a hardware-in-the-loop run, in one
// process: the world (floor plan, SimulatedLaser, DiffDriveRobot with swept-
// disc collision checks), an LMS 200 on a pseudo-terminal (LmsEmulator and
// LmsDevice with the wire's timing and fault options) whose scans the world's
// laser casts from the robot's true sensor pose (WorldLaserSource), and the
// two CiA 402 wheel drives on a CAN bus (DriveEmulator behind an
// EmulatorNode) whose true wheel travel moves the world's robot (RobotBody),
// so the ground-truth pose is the world's and a wall stops the robot.
//
// step(now) is one pass of the simulator's loop: service the bus (frames are
// handled as read; the motors and the robot are integrated to `now` in steps
// of at most 1 ms), then the LMS (a scan due now is cast from the pose just
// integrated; bytes due are written). It returns when it next needs to run;
// the program waits on pty_fd() and bus_fd() until then. A new collision is
// handed out once by take_collision(); a collision fails the run (the
// program's exit status). While the wheels push against the wall, every
// drive in Operation enabled faults (EMCY 0x8611, following error: a wheel
// that cannot turn), so the base controller sees it and stops, and a
// controller that resets the fault and pushes again faults it again.
//
// Motion runs speed_up times faster than the wall clock (the drives' motion
// time scale); the LMS wire and scan rate and the CANopen timing stay real,
// because the onboard program under test runs on the wall clock. So at
// speed_up K the controller sees its wheels turn K times the commanded rate;
// its position feedback still closes, its velocity readings are 1/K of the
// true rate of change of its encoders.
//
// Tool-side: open() allocates (the LMS emulator's queues, the drive
// emulator); step() is O(frames + bytes due + elapsed / 1 ms + beams when a
// scan is due) and allocates only inside the emulators' queues.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "hal/can/can_bus.hpp"
#include "hal/serial/pty_device.hpp"
#include "onboard/canopen/cia402.hpp"
#include "sim/drive_emulator/drive_emulator.hpp"
#include "sim/drive_emulator/emulator_node.hpp"
#include "sim/hil/robot_body.hpp"
#include "sim/hil/sim_command.hpp"
#include "sim/hil/sim_config.hpp"
#include "sim/hil/world_laser_source.hpp"
#include "sim/lms_emulator/fault_options.hpp"
#include "sim/lms_emulator/lms_device.hpp"
#include "sim/lms_emulator/lms_emulator.hpp"
#include "sim/world/diff_drive_robot.hpp"
#include "sim/world/floor_plan.hpp"
#include "sim/world/robot_scan_source.hpp"
#include "sim/world/simulated_laser.hpp"

namespace nbvscout::hil {

struct HilOptions {
  SimConfig config;
  core::Pose2 start;     // the robot's pose at power-on, world frame
  double speed_up = 1.0;  // motion seconds per wall second, (0, 100]
  std::string link;       // path the pty's slave is linked at
  std::string backend;    // "socketcan", "virtual", or "auto" (SocketCAN if it opens, else virtual)
  std::string interface;  // SocketCAN interface or virtual bus name
  lms_emulator::FaultOptions lms_faults;
};

struct HilState {
  double t_s = 0.0;          // wall seconds since open()
  core::Pose2 pose;         // the robot's true pose (yaw wrapped to (-pi, pi])
  core::Pose2 sensor_pose;  // the laser's, at the last scan
  double v_mps = 0.0;        // true speed (motion time)
  double omega_radps = 0.0;
  double odometer_m = 0.0;
  std::uint32_t collisions = 0;
  bool in_contact = false;
  bool lms_plugged = false;
  bool lms_streaming = false;
  std::uint32_t lms_baud = 0;
  std::uint64_t scans_cast = 0;
  std::uint64_t scan_telegrams_sent = 0;
  canopen::cia402::State left = canopen::cia402::State::kUnknown;
  canopen::cia402::State right = canopen::cia402::State::kUnknown;
  bool left_silent = false;
  bool right_silent = false;
};

struct CollisionEvent {
  double t_s = 0.0;
  core::Pose2 pose;  // where the wall stopped the robot
  std::uint32_t count = 0;
};

class HilSimulator {
 public:
  // `plan` must outlive the simulator.
  explicit HilSimulator(const world::FloorPlan& plan) noexcept : plan_(plan) {}
  HilSimulator(const HilSimulator&) = delete;
  HilSimulator& operator=(const HilSimulator&) = delete;

  // Places the robot, opens the pty (linked at options.link) and the bus,
  // powers the drives on. False with `error` set when any of it fails.
  [[nodiscard]] bool open(const HilOptions& options, std::int64_t now_ns, std::string& error);

  // One pass; returns the CLOCK_MONOTONIC time (ns) of the next thing due.
  std::int64_t step(std::int64_t now_ns);
  // Fault injection (kState and kQuit are the caller's business).
  void apply(const SimCommand& command);

  [[nodiscard]] std::optional<CollisionEvent> take_collision();
  [[nodiscard]] HilState state(std::int64_t now_ns) const;

  // Descriptors to wait on (-1 while the LMS is unplugged).
  [[nodiscard]] int pty_fd() const noexcept { return pty_.master_fd(); }
  [[nodiscard]] int bus_fd() const noexcept { return bus_ ? bus_->poll_fd() : -1; }

  [[nodiscard]] const std::string& slave_path() const noexcept { return pty_.slave_path(); }
  [[nodiscard]] const std::string& link_path() const noexcept { return pty_.link_path(); }
  [[nodiscard]] const std::string& backend() const noexcept { return backend_; }
  [[nodiscard]] const std::string& interface() const noexcept { return interface_; }
  [[nodiscard]] const lms_emulator::WireCounters& wire_counters() const noexcept { return lms_->counters(); }
  [[nodiscard]] const lms_emulator::LmsDevice::Counters& lms_counters() const noexcept { return device_->counters(); }
  [[nodiscard]] const hal::can::CanBusCounters& bus_counters() const noexcept { return bus_->counters(); }
  [[nodiscard]] const drive_emulator::EmulatorNode& node() const noexcept { return *node_; }

 private:
  [[nodiscard]] bool open_bus(const HilOptions& options, std::string& error);
  void send(const drive_emulator::DriveEmulator::Frames& frames);

  const world::FloorPlan& plan_;
  std::optional<world::SimulatedLaser> laser_;
  std::optional<world::DiffDriveRobot> robot_;
  std::optional<world::RobotScanSource> robot_laser_;
  std::optional<WorldLaserSource> source_;
  std::optional<RobotBody> body_;
  hal::serial::PtyDevice pty_;
  std::optional<lms_emulator::LmsDevice> device_;
  std::optional<lms_emulator::LmsEmulator> lms_;
  std::unique_ptr<hal::can::CanBus> bus_;
  std::optional<drive_emulator::DriveEmulator> drives_;
  std::optional<drive_emulator::EmulatorNode> node_;
  std::vector<CollisionEvent> collisions_;
  std::string backend_;
  std::string interface_;
  std::int64_t start_ns_ = 0;
  std::int64_t drive_step_ns_ = 1'000'000;
};

}  // namespace nbvscout::hil
