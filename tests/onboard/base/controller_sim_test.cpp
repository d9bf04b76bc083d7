// The base controller driving the emulated drives in simulated time:
// bring-up, the 1 m square, the 360 deg view's four rotations, and each
// safety case with its counter.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include "tests/support/sim_harness.hpp"

namespace nbvscout::test {
namespace {

using base::BaseState;
using base::HaltReason;
using canopen::cia402::State;

base::BaseConfig config() { return base::BaseConfig{}; }

bool ready(const base::BaseStatus& s) { return s.state == BaseState::kReady; }

void bring_up(SimHarness& h) {
  h.start();
  h.run(2.0, {}, [&] { return ready(h.status()); });
  ASSERT_EQ(h.status().state, BaseState::kReady);
}

TEST(ControllerSim, BringUpConfiguresBothDrivesOverSdoAndStartsThem) {
  SimHarness h(config());
  bring_up(h);
  for (const auto side : {drive_emulator::DriveEmulator::Side::kLeft, drive_emulator::DriveEmulator::Side::kRight}) {
    const drive_emulator::EmulatedDrive& d = h.emulator().drive(side);
    EXPECT_EQ(d.mode(), 3);
    EXPECT_EQ(d.heartbeat_ms(), 15);
    EXPECT_EQ(d.nmt_state(), canopen::NmtState::kOperational);
    // Not enabled until motion is wanted: shutdown leaves it ready to switch on.
    EXPECT_EQ(d.device().state(), State::kReadyToSwitchOn);
  }
  EXPECT_EQ(h.status().protocol.sdo_aborts, 0U);
  EXPECT_EQ(h.status().protocol.sdo_timeouts, 0U);
  EXPECT_EQ(h.status().left.heartbeat, canopen::HeartbeatConsumer::State::kAlive);
}

TEST(ControllerSim, VelocityCommandMovesTheRobotAndOdometryFollows) {
  SimHarness h(config());
  bring_up(h);
  h.run(2.0, [&] { (void)h.controller().command_velocity({0.2, 0.0}, h.now()); });
  EXPECT_EQ(h.status().state, BaseState::kMoving);
  EXPECT_EQ(h.emulator().drive(drive_emulator::DriveEmulator::Side::kLeft).device().state(), State::kOperationEnabled);
  EXPECT_NEAR(h.status().measured.v, 0.2, 0.01);
  h.controller().command_stop();
  h.run(1.0);
  // At standstill the odometry has caught up with the truth (while moving it
  // lags by the one or two periods between a SYNC sample and its use).
  const core::Pose2& truth = h.emulator().ground_truth();
  EXPECT_GT(truth.x, 0.3);
  EXPECT_NEAR(truth.y, 0.0, 1e-6);
  EXPECT_NEAR(h.status().pose.x, truth.x, 0.001);
  EXPECT_EQ(h.status().state, BaseState::kReady);
}

double square(SimHarness& h) {
  const std::vector<base::Waypoint> path{{1, 0}, {1, 1}, {0, 1}, {0, 0}};
  EXPECT_EQ(h.controller().command_path(path, 0.0, h.now()), base::BaseController::CommandResult::kAccepted);
  return h.run(60.0, [&] { h.controller().keep_alive(h.now()); },
               [&] { return ready(h.status()) && !h.controller().follower().active(); });
}

TEST(ControllerSim, OneMetreSquareOdometryWithinTwoCentimetresOfTruth) {
  SimHarness h(config());
  bring_up(h);
  const double t = square(h);
  EXPECT_LT(t, 30.0);
  h.run(0.5);  // let the drives' last ramp and its TPDO arrive
  const core::Pose2& truth = h.emulator().ground_truth();
  const core::Pose2& odom = h.status().pose;
  std::printf("[figure] square: %.1f s simulated, odometry - truth = (%.2e, %.2e) m, %.2e rad\n", t,
              odom.x - truth.x, odom.y - truth.y, odom.theta - truth.theta);
  EXPECT_NEAR(odom.x, truth.x, 0.02);
  EXPECT_NEAR(odom.y, truth.y, 0.02);
  EXPECT_NEAR(odom.theta, truth.theta, 0.01);
  // And the follower closed the square.
  EXPECT_NEAR(truth.x, 0.0, 0.03);
  EXPECT_NEAR(truth.y, 0.0, 0.03);
  EXPECT_NEAR(core::wrap_angle(truth.theta), 0.0, 0.03);
  EXPECT_EQ(h.status().safety.command_timeouts, 0U);
}

TEST(ControllerSim, WheelSlipMakesOdometryDriftFromTruth) {
  drive_emulator::DriveEmulatorOptions slip;
  slip.slip_left = 0.05;
  SimHarness h(config(), slip);
  bring_up(h);
  (void)square(h);
  const double error = std::hypot(h.status().pose.x - h.emulator().ground_truth().x,
                                  h.status().pose.y - h.emulator().ground_truth().y);
  EXPECT_GT(error, 0.05) << "5 % slip on one wheel must show in the odometry error";
}

TEST(ControllerSim, EncoderNoiseKeepsSquareOdometryWithinTwoCentimetres) {
  drive_emulator::DriveEmulatorOptions noisy;
  noisy.encoder_noise_counts = 20.0;  // ~0.15 mm at the wheel
  noisy.seed = 7;
  SimHarness h(config(), noisy);
  bring_up(h);
  (void)square(h);
  EXPECT_NEAR(h.status().pose.x, h.emulator().ground_truth().x, 0.02);
  EXPECT_NEAR(h.status().pose.y, h.emulator().ground_truth().y, 0.02);
}

TEST(ControllerSim, FourQuarterTurnsMakeAFullTurnInPlace) {
  SimHarness h(config());
  bring_up(h);
  for (int i = 1; i <= 4; ++i) {
    ASSERT_EQ(h.controller().command_rotate(std::numbers::pi / 2, h.now()),
              base::BaseController::CommandResult::kAccepted);
    h.run(10.0, [&] { h.controller().keep_alive(h.now()); },
          [&] { return ready(h.status()) && !h.controller().follower().active(); });
    EXPECT_NEAR(h.emulator().ground_truth().theta, i * std::numbers::pi / 2, 0.03) << "turn " << i;
  }
  EXPECT_NEAR(h.emulator().ground_truth().x, 0.0, 0.005);
  EXPECT_NEAR(h.emulator().ground_truth().y, 0.0, 0.005);
}

TEST(ControllerSim, NoCommandFor500msIsAControlledStop) {
  SimHarness h(config());
  bring_up(h);
  h.run(1.0, [&] { (void)h.controller().command_velocity({0.3, 0.0}, h.now()); });
  const std::int64_t last = h.now();
  h.run(0.48);
  EXPECT_EQ(h.status().state, BaseState::kMoving);
  EXPECT_EQ(h.status().safety.command_timeouts, 0U);
  h.run(0.5, {}, [&] { return h.status().safety.command_timeouts > 0; });
  EXPECT_EQ(h.status().safety.command_timeouts, 1U);
  EXPECT_GE(h.now() - last, 500 * SimHarness::kMs);
  EXPECT_LE(h.now() - last, 540 * SimHarness::kMs);
  h.run(1.0);
  EXPECT_EQ(h.status().state, BaseState::kReady);
  EXPECT_NEAR(h.emulator().ground_truth_twist().v, 0.0, 1e-9);
  // Controlled: the drives stayed enabled and ramped down (no quick stop).
  EXPECT_EQ(h.emulator().drive(drive_emulator::DriveEmulator::Side::kLeft).device().state(), State::kOperationEnabled);
  EXPECT_EQ(h.status().halt_reason, HaltReason::kNone);
}

TEST(ControllerSim, HeartbeatLossQuickStopsBothDrivesWithin100ms) {
  SimHarness h(config());
  bring_up(h);
  h.run(1.0, [&] { (void)h.controller().command_velocity({0.3, 0.0}, h.now()); });
  auto& left = h.emulator().drive(drive_emulator::DriveEmulator::Side::kLeft);
  auto& right = h.emulator().drive(drive_emulator::DriveEmulator::Side::kRight);
  left.arm_quick_stop_watch();
  right.arm_quick_stop_watch();
  right.set_silent(true);
  const std::int64_t silent_at = h.now();
  h.run(0.3, [&] { (void)h.controller().command_velocity({0.3, 0.0}, h.now()); });
  ASSERT_GE(left.quick_stop_ns(), 0);
  ASSERT_GE(right.quick_stop_ns(), 0);
  EXPECT_LE(left.quick_stop_ns() - silent_at, 100 * SimHarness::kMs);
  EXPECT_LE(right.quick_stop_ns() - silent_at, 100 * SimHarness::kMs);
  EXPECT_EQ(h.status().safety.heartbeat_losses, 1U);
  EXPECT_EQ(h.status().state, BaseState::kHalted);
  EXPECT_EQ(h.status().halt_reason, HaltReason::kHeartbeatLoss);
  EXPECT_GT(h.status().safety.rejected_commands, 0U) << "commands while the drive is silent are refused";
  EXPECT_EQ(left.device().state(), State::kQuickStopActive);
  EXPECT_NEAR(left.velocity_counts(), 0.0, 1e-9);

  // Heartbeat back: still halted until a new command, which re-enables.
  right.set_silent(false);
  h.run(0.2);
  EXPECT_EQ(h.status().state, BaseState::kHalted);
  EXPECT_EQ(h.controller().command_velocity({0.1, 0.0}, h.now()), base::BaseController::CommandResult::kAccepted);
  h.run(1.0, [&] { (void)h.controller().command_velocity({0.1, 0.0}, h.now()); });
  EXPECT_EQ(h.status().state, BaseState::kMoving);
  EXPECT_NEAR(h.status().measured.v, 0.1, 0.01);
}

TEST(ControllerSim, DriveFaultStopsAndFaultResetNeedsANewCommand) {
  SimHarness h(config());
  bring_up(h);
  h.run(1.0, [&] { (void)h.controller().command_velocity({0.3, 0.0}, h.now()); });
  std::vector<core::CanFrame> emcy;
  h.emulator().drive(drive_emulator::DriveEmulator::Side::kLeft).inject_fault(0x2310, emcy);
  for (const auto& f : emcy) h.inject(f);
  h.run(0.5, [&] { h.controller().keep_alive(h.now()); });
  EXPECT_EQ(h.status().safety.drive_faults, 1U);
  EXPECT_EQ(h.status().protocol.emergencies, 1U);
  EXPECT_EQ(h.status().state, BaseState::kHalted);
  EXPECT_EQ(h.status().halt_reason, HaltReason::kDriveFault);
  EXPECT_EQ(h.emulator().drive(drive_emulator::DriveEmulator::Side::kLeft).device().state(), State::kFault);
  EXPECT_EQ(h.emulator().drive(drive_emulator::DriveEmulator::Side::kRight).device().state(), State::kQuickStopActive);
  EXPECT_NEAR(h.emulator().ground_truth_twist().v, 0.0, 1e-9);
  h.run(0.5);
  EXPECT_EQ(h.status().state, BaseState::kHalted) << "no re-enable without a command";
  h.run(1.0, [&] { (void)h.controller().command_velocity({0.1, 0.0}, h.now()); });
  EXPECT_EQ(h.status().state, BaseState::kMoving);
  EXPECT_EQ(h.emulator().drive(drive_emulator::DriveEmulator::Side::kLeft).device().state(), State::kOperationEnabled);
}

TEST(ControllerSim, BusOffStopsRecoversAndWaitsForANewCommand) {
  SimHarness h(config());
  bring_up(h);
  h.run(1.0, [&] { (void)h.controller().command_velocity({0.2, 0.0}, h.now()); });
  h.set_bus_off(true);
  h.run(0.3, [&] { (void)h.controller().command_velocity({0.2, 0.0}, h.now()); });
  EXPECT_EQ(h.status().state, BaseState::kBusOff);
  EXPECT_EQ(h.status().safety.bus_offs, 1U);
  EXPECT_EQ(h.status().safety.heartbeat_losses, 0U) << "the bus, not the drives, is at fault";
  // The drives missed the master's heartbeat and stopped themselves.
  EXPECT_NEAR(h.emulator().ground_truth_twist().v, 0.0, 1e-9);
  EXPECT_EQ(h.emulator().drive(drive_emulator::DriveEmulator::Side::kLeft).device().state(), State::kFault);
  EXPECT_EQ(h.emulator().drive(drive_emulator::DriveEmulator::Side::kLeft).master_heartbeat_losses(), 1U);
  h.set_bus_off(false);
  h.run(0.3, [&] { h.controller().keep_alive(h.now()); });
  EXPECT_EQ(h.status().state, BaseState::kHalted);
  EXPECT_EQ(h.status().halt_reason, HaltReason::kBusOff);
  EXPECT_EQ(h.status().safety.drive_faults, 2U);
  EXPECT_NEAR(h.emulator().ground_truth_twist().v, 0.0, 1e-9);
  h.run(1.0, [&] { (void)h.controller().command_velocity({0.2, 0.0}, h.now()); });
  EXPECT_EQ(h.status().state, BaseState::kMoving);
  EXPECT_EQ(h.status().safety.bus_offs, 1U);
}

TEST(ControllerSim, MissingProcessDataIsAControlledStop) {
  SimHarness h(config());
  bring_up(h);
  h.run(1.0, [&] { (void)h.controller().command_velocity({0.2, 0.0}, h.now()); });
  // The drive's TPDOs stop (transmission type set to asynchronous-on-event,
  // which this drive never triggers) but its heartbeat goes on.
  std::vector<core::CanFrame> ignored;
  h.emulator().drive(drive_emulator::DriveEmulator::Side::kRight).on_frame(
      canopen::encode_sdo_download(2, {0x1800, 2}, 254, 1), h.now(), ignored);
  h.run(0.5, [&] { (void)h.controller().command_velocity({0.2, 0.0}, h.now()); });
  EXPECT_EQ(h.status().safety.nodata_events, 1U);
  EXPECT_EQ(h.status().halt_reason, HaltReason::kNoData);
  h.run(1.0);
  EXPECT_NEAR(h.emulator().ground_truth_twist().v, 0.0, 1e-9);
}

}  // namespace
}  // namespace nbvscout::test
