#include "sim/hil/hil_simulator.hpp"

#include <algorithm>
#include <cmath>

#include "core/angle.hpp"
#include "hal/can/socket_can_bus.hpp"
#include "hal/can/virtual_can_bus.hpp"

namespace nbvscout::hil {

namespace {

constexpr std::uint16_t kFollowingError = 0x8611;  // CiA 301 / 402: following error
constexpr std::uint16_t kInjectedFault = 0x5530;   // as nbvscout-drive-emulator's "fault"

const char* describe(world::PlaceStatus s) {
  switch (s) {
    case world::PlaceStatus::kOk:
      return "ok";
    case world::PlaceStatus::kNotFree:
      return "the start is not in the free space";
    case world::PlaceStatus::kTouchesWall:
      return "the robot's disc overlaps a wall at the start";
    case world::PlaceStatus::kBadPose:
      return "the start pose is not finite";
  }
  return "unknown";
}

}  // namespace

bool HilSimulator::open_bus(const HilOptions& options, std::string& error) {
  interface_ = options.interface;
  const bool try_socketcan = options.backend == "socketcan" || options.backend == "auto";
  if (!try_socketcan && options.backend != "virtual") {
    error = "unknown CAN backend '" + options.backend + "' (socketcan, virtual or auto)";
    return false;
  }
  if (try_socketcan) {
    auto s = std::make_unique<hal::can::SocketCanBus>();
    const auto r = s->open(options.interface, {});
    if (r == hal::can::SocketCanBus::OpenStatus::kOk) {
      backend_ = "socketcan";
      bus_ = std::move(s);
      return true;
    }
    if (options.backend == "socketcan") {
      error = "SocketCAN " + options.interface + ": " + hal::can::describe(r);
      return false;
    }
  }
  auto v = std::make_unique<hal::can::VirtualCanBus>();
  const auto r = v->open(options.interface, {});
  if (r != hal::can::VirtualCanBus::OpenStatus::kOk) {
    error = "virtual CAN bus " + options.interface + ": " + hal::can::describe(r);
    return false;
  }
  backend_ = "virtual";
  bus_ = std::move(v);
  return true;
}

bool HilSimulator::open(const HilOptions& options, std::int64_t now_ns, std::string& error) {
  const SimConfig& c = options.config;
  if (!(options.speed_up > 0.0 && options.speed_up <= 100.0)) {
    error = "the speed-up must be in (0, 100]";
    return false;
  }
  laser_.emplace(plan_.index(), c.world.laser);
  robot_.emplace(plan_, c.world.robot_radius_m);
  if (const world::PlaceStatus s = robot_->place(options.start); s != world::PlaceStatus::kOk) {
    error = std::string("cannot place the robot at (") + std::to_string(options.start.x) + ", " +
            std::to_string(options.start.y) + "): " + describe(s);
    return false;
  }
  robot_laser_.emplace(*robot_, *laser_, c.world.sensor_mount);
  source_.emplace(*robot_laser_);
  body_.emplace(*robot_, c.robot.track_width_m);

  if (!open_bus(options, error)) return false;
  if (!pty_.open(options.link, error)) return false;
  lms_emulator::DeviceOptions device;
  device.initial_baud = c.lms_power_on_baud;
  device.eeprom_write_s = c.lms_eeprom_write_s;
  device_.emplace(device);
  lms_.emplace(pty_, *device_, *source_, options.lms_faults);

  drive_emulator::DriveEmulatorOptions d;
  d.base = c.robot;
  d.slip_left = c.slip_left;
  d.slip_right = c.slip_right;
  d.encoder_noise_counts = c.encoder_noise_counts;
  d.seed = c.drive_seed;
  d.time_scale = options.speed_up;
  drives_.emplace(d);
  drives_->set_wheel_travel_sink(&*body_);
  node_.emplace(*bus_, *drives_);
  drive_step_ns_ = static_cast<std::int64_t>(std::llround(c.drive_step_s * 1e9));
  start_ns_ = now_ns;
  node_->power_on(now_ns);
  return true;
}

void HilSimulator::send(const drive_emulator::DriveEmulator::Frames& frames) {
  for (const core::CanFrame& f : frames) (void)bus_->send(f);
}

std::int64_t HilSimulator::step(std::int64_t now_ns) {
  node_->pump(now_ns);
  if (body_->take_new_collision()) {
    collisions_.push_back(
        CollisionEvent{static_cast<double>(now_ns - start_ns_) * 1e-9, robot_->pose(), body_->collisions()});
  }
  if (body_->pushing()) {
    // The wheels are stalled against the wall: each drive that is driving
    // them (again) reports a following error.
    drive_emulator::DriveEmulator::Frames out;
    for (const auto side : {drive_emulator::DriveEmulator::Side::kLeft, drive_emulator::DriveEmulator::Side::kRight}) {
      drive_emulator::EmulatedDrive& d = drives_->drive(side);
      if (d.device().state() == canopen::cia402::State::kOperationEnabled) d.inject_fault(kFollowingError, out);
    }
    send(out);
  }
  const double lms_now = lms_->now_s();
  const double lms_next = lms_->step(lms_now);
  const auto lms_due = now_ns + static_cast<std::int64_t>(std::max(0.0, lms_next - lms_now) * 1e9);
  return std::min(lms_due, now_ns + drive_step_ns_);
}

void HilSimulator::apply(const SimCommand& command) {
  using Verb = SimCommand::Verb;
  if (command.verb == Verb::kUnplugLms) {
    if (lms_->plugged()) lms_->unplug(lms_->now_s());
    return;
  }
  if (command.verb != Verb::kFault && command.verb != Verb::kSilent && command.verb != Verb::kResume) return;
  drive_emulator::DriveEmulator::Frames out;
  for (const auto side : {drive_emulator::DriveEmulator::Side::kLeft, drive_emulator::DriveEmulator::Side::kRight}) {
    const bool chosen = command.drives == SimCommand::Drives::kBoth ||
                        (command.drives == SimCommand::Drives::kLeft && side == drive_emulator::DriveEmulator::Side::kLeft) ||
                        (command.drives == SimCommand::Drives::kRight && side == drive_emulator::DriveEmulator::Side::kRight);
    if (!chosen) continue;
    drive_emulator::EmulatedDrive& drive = drives_->drive(side);
    if (command.verb == Verb::kFault) {
      drive.inject_fault(kInjectedFault, out);
    } else {
      drive.set_silent(command.verb == Verb::kSilent);
    }
  }
  send(out);
}

std::optional<CollisionEvent> HilSimulator::take_collision() {
  if (collisions_.empty()) return std::nullopt;
  const CollisionEvent e = collisions_.front();
  collisions_.erase(collisions_.begin());
  return e;
}

HilState HilSimulator::state(std::int64_t now_ns) const {
  HilState s;
  s.t_s = static_cast<double>(now_ns - start_ns_) * 1e-9;
  s.pose = robot_->pose();
  s.pose.theta = core::wrap_angle_half_open(s.pose.theta);
  s.sensor_pose = source_->last_pose();
  s.sensor_pose.theta = core::wrap_angle_half_open(s.sensor_pose.theta);
  s.v_mps = body_->v();
  s.omega_radps = body_->omega();
  s.odometer_m = robot_->odometer_m();
  s.collisions = body_->collisions();
  s.in_contact = body_->in_contact();
  s.lms_plugged = lms_->plugged();
  s.lms_streaming = device_->streaming();
  s.lms_baud = device_->baud();
  s.scans_cast = source_->scans();
  s.scan_telegrams_sent = lms_->counters().scan_telegrams_sent;
  const drive_emulator::EmulatedDrive& left = drives_->drive(drive_emulator::DriveEmulator::Side::kLeft);
  const drive_emulator::EmulatedDrive& right = drives_->drive(drive_emulator::DriveEmulator::Side::kRight);
  s.left = left.device().state();
  s.right = right.device().state();
  s.left_silent = left.silent();
  s.right_silent = right.silent();
  return s;
}

}  // namespace nbvscout::hil
