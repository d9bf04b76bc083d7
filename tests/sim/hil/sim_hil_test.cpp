// HIL: nbvscout-sim as a separate process on the shipped office map, the
// real onboard LMS driver on its pty (LibSerial, the real start-up from
// power-on 9600 baud to streaming at 500000) and the real base controller on
// its virtual CAN bus. The scans are the world ray cast from the true pose,
// the drives move the true pose as commanded, a wall is a collision that
// stops the robot and fails the run, and the stdin fault commands and the
// signals do what they say. Timing assertions state only the requirement,
// with the margins a shared machine needs.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <numbers>
#include <string>
#include <vector>

#include "sim/hil/sim_config.hpp"
#include "sim/hil/sim_process.hpp"
#include "sim/world/floor_plan.hpp"
#include "sim/world/simulated_laser.hpp"
#include "tests/sim/hil/onboard_rig.hpp"

namespace nbvscout::hil {
namespace {

namespace fs = std::filesystem;
using test::OnboardRig;
constexpr double kPi = std::numbers::pi;

const std::string kMap = std::string(NBVSCOUT_SOURCE_DIR) + "/sim/world/maps/office.yaml";
const std::string kConfig = std::string(NBVSCOUT_SOURCE_DIR) + "/config/sim.yaml";

class SimHil : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string id =
        std::to_string(::getpid()) + "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name();
    link_ = (fs::temp_directory_path() / ("nbv-sim-" + id)).string();
    bus_ = "sim-" + std::to_string(::getpid()) + "-" + std::to_string(std::hash<std::string>{}(id) % 100000);
  }

  bool start(const std::string& pose, const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"--map",  kMap,  "--start",   pose,      "--config",    kConfig,
                                  "--link", link_, "--backend", "virtual", "--interface", bus_};
    args.insert(args.end(), extra.begin(), extra.end());
    std::string error;
    const bool ok = sim_.start(NBVSCOUT_SIM, args, 20.0, error);
    EXPECT_TRUE(ok) << error;
    return ok;
  }

  // The latest state line printed from now on.
  nlohmann::json next_state(double timeout_s = 2.0) {
    const auto s = sim_.wait_for("state", timeout_s);
    EXPECT_TRUE(s) << "no state line";
    return s.value_or(nlohmann::json::object());
  }

  // The simulator's own lateness, for failure messages.
  std::string sim_loop() const {
    const auto s = sim_.latest("state");
    return s && s->contains("loop") ? "; simulator loop " + (*s)["loop"].dump() : std::string();
  }

  bool bring_up(OnboardRig& rig) {
    return rig.run_until([&] { return rig.controller.status().state == base::BaseState::kReady; }, 8.0);
  }

  std::string link_;
  std::string bus_;
  SimProcess sim_;
};

TEST_F(SimHil, StreamsTheWorldRayCastFromTheStartPoseAt500000Baud) {
  const core::Pose2 pose0{10.0, 7.0, 0.3};  // in the corridor, looking at its north wall
  ASSERT_TRUE(start("10,7,0.3"));
  EXPECT_EQ(sim_.started().value("link", ""), link_);
  std::string error;
  const auto config = load_sim_config(kConfig, error);
  ASSERT_TRUE(config) << error;
  const auto plan = world::FloorPlan::load(kMap, config->world.map, error);
  ASSERT_TRUE(plan) << error;
  const world::LaserParams& laser_params = config->world.laser;
  const world::SimulatedLaser truth(plan->index(), laser_params);
  const core::Pose2 sensor = world::compose(pose0, config->world.sensor_mount);

  OnboardRig rig;
  rig.start_lms(link_);
  const double t0 = test::now_s();
  ASSERT_TRUE(rig.run_until([&] { return rig.driver->session().state() == sick::LinkState::kStreaming; }, 15.0))
      << sick::describe(rig.driver->session().state());
  std::printf("[ figures ] nbvscout-sim LMS: power-on 9600 -> streaming at 500000 in %.3f s\n", test::now_s() - t0);
  EXPECT_EQ(rig.driver->session().baud(), 500000U);
  rig.sink.scans.clear();
  ASSERT_TRUE(rig.run_until([&] { return rig.sink.scans.size() >= 40; }, 10.0)) << rig.sink.scans.size();

  const double cos_eta = std::cos(laser_params.incidence_limit_rad);
  std::size_t checked = 0;
  std::size_t no_return = 0;
  std::size_t mismatches = 0;
  double sum = 0.0;
  double sum2 = 0.0;
  for (const sick::LmsScan& s : rig.sink.scans) {
    ASSERT_EQ(s.scan.count, 361);
    EXPECT_NEAR(s.scan.angle_min, -kPi / 2, 1e-6);
    EXPECT_NEAR(s.scan.angle_increment, kPi / 360, 1e-6);
    for (std::size_t i = 0; i < s.scan.count; ++i) {
      const world::RayHit hit = truth.exact(sensor, s.scan.bearing(i));
      const float r = s.scan.range[i];
      if (!hit.hit || hit.cos_incidence < cos_eta) {
        // Nothing within R, or beyond the incidence limit (dropped with
        // probability 1 in the shipped model): no echo.
        if (std::isfinite(r)) ++mismatches;
        ++no_return;
        continue;
      }
      if (hit.range > laser_params.max_range_m - 0.06) continue;  // noise may push it past R
      ++checked;
      if (!std::isfinite(r) || std::abs(r - hit.range) > 6.0 * laser_params.range_sigma_m) {
        ++mismatches;
        continue;
      }
      sum += r - hit.range;
      sum2 += (r - hit.range) * (r - hit.range);
    }
  }
  const double n = static_cast<double>(checked);
  const double mean = sum / n;
  const double sigma = std::sqrt(sum2 / n - mean * mean);
  std::printf(
      "[ figures ] %zu scans: %zu beams compared with the world, %zu without echo, residual mean %.4f m, "
      "sigma %.4f m (configured %.4f); %llu CRC errors\n",
      rig.sink.scans.size(), checked, no_return, mean, sigma, laser_params.range_sigma_m,
      static_cast<unsigned long long>(rig.driver->framer_counters().bad_crc));
  EXPECT_EQ(mismatches, 0U);
  EXPECT_GT(checked, 40U * 150U);
  EXPECT_GT(no_return, 40U * 10U);
  EXPECT_NEAR(mean, 0.0, 0.002);
  EXPECT_NEAR(sigma, laser_params.range_sigma_m, 0.002);

  const nlohmann::json s = next_state();
  EXPECT_EQ(s["lms"].value("baud", 0U), 500000U);
  EXPECT_TRUE(s["lms"].value("streaming", false));
  EXPECT_NEAR(s["sensor"].value("x", 0.0), 10.0, 1e-9);
  EXPECT_NEAR(s["sensor"].value("yaw", 0.0), 0.3, 1e-9);
  EXPECT_EQ(sim_.stop(SIGTERM, 5.0), 0);
}

TEST_F(SimHil, TheBaseControllerDrivesTheGroundTruthWhereItIsCommanded) {
  ASSERT_TRUE(start("10,7,0"));
  OnboardRig rig;
  std::string error;
  ASSERT_TRUE(rig.start_base(bus_, error)) << error;
  ASSERT_TRUE(bring_up(rig)) << "drives not ready: " << rig.describe() << sim_loop();
  const std::vector<base::Waypoint> path{{1.0, 0.0}, {1.0, 0.5}};
  ASSERT_EQ(rig.controller.command_path(path, kPi, test::monotonic_ns()),
            base::BaseController::CommandResult::kAccepted);
  rig.each_tick = [&] { rig.controller.keep_alive(test::monotonic_ns()); };
  const double t0 = test::now_s();
  ASSERT_TRUE(rig.run_until(
      [&] { return rig.controller.status().state == base::BaseState::kReady && !rig.controller.follower().active(); },
      30.0))
      << "path not finished: " << rig.describe() << sim_loop();
  const double took = test::now_s() - t0;
  rig.run_for(0.5);
  const nlohmann::json s = next_state();
  const core::Pose2 odom = rig.controller.status().pose;
  std::printf(
      "[ figures ] path (10,7) -> (11,7) -> (11,7.5), heading pi: %.1f s; truth (%.4f, %.4f, %.4f), "
      "odometry + start (%.4f, %.4f)\n",
      took, s.value("x", 0.0), s.value("y", 0.0), s.value("yaw", 0.0), odom.x + 10.0, odom.y + 7.0);
  EXPECT_NEAR(s.value("x", 0.0), 11.0, 0.03);
  EXPECT_NEAR(s.value("y", 0.0), 7.5, 0.03);
  EXPECT_NEAR(std::remainder(s.value("yaw", 0.0) - kPi, 2 * kPi), 0.0, 0.03);
  EXPECT_NEAR(odom.x + 10.0, s.value("x", 0.0), 0.01);
  EXPECT_NEAR(odom.y + 7.0, s.value("y", 0.0), 0.01);
  EXPECT_NEAR(s.value("odometer_m", 0.0), 1.5, 0.05);
  EXPECT_EQ(s.value("collisions", 99), 0);
  EXPECT_EQ(sim_.stop(SIGTERM, 5.0), 0);
  const auto stopped = sim_.latest("stopped");
  ASSERT_TRUE(stopped);
  EXPECT_EQ((*stopped)["can"].value("tx_failures", 99), 0);
}

TEST_F(SimHil, SpeedUpRunsTheMotionFasterThanTheWallClock) {
  ASSERT_TRUE(start("5,7,0", {"--speed-up", "3"}));
  EXPECT_DOUBLE_EQ(sim_.started().value("speed_up", 0.0), 3.0);
  OnboardRig rig;
  std::string error;
  ASSERT_TRUE(rig.start_base(bus_, error)) << error;
  ASSERT_TRUE(bring_up(rig)) << "drives not ready: " << rig.describe() << sim_loop();
  // The drives report the commanded wheel speed (counts per second of motion
  // time) while the wheels turn it three times per wall second.
  double reported_m = 0.0;
  std::int64_t last_tick = 0;
  const auto integrate = [&] {
    const std::int64_t now = test::monotonic_ns();
    if (last_tick != 0) reported_m += rig.controller.status().measured.v * static_cast<double>(now - last_tick) * 1e-9;
    last_tick = now;
  };
  rig.each_tick = [&] {
    integrate();
    (void)rig.controller.command_velocity({0.2, 0.0}, test::monotonic_ns());
  };
  rig.run_for(2.0);
  rig.each_tick = [&] {
    integrate();
    rig.controller.command_stop();
  };
  rig.run_for(1.0);
  const nlohmann::json s = next_state();
  const double truth_m = s.value("x", 0.0) - 5.0;
  const double odom_m = rig.controller.status().pose.x;
  std::printf("[ figures ] speed-up 3: true travel %.3f m, odometry %.3f m, reported speed x wall time %.3f m\n",
              truth_m, odom_m, reported_m);
  EXPECT_GT(truth_m, 0.8);
  EXPECT_NEAR(odom_m, truth_m, 0.01);
  EXPECT_NEAR(truth_m / reported_m, 3.0, 0.3);
  EXPECT_EQ(s.value("collisions", 99), 0);
}

TEST_F(SimHil, DrivingIntoAWallIsACollisionThatStopsTheRobotAndFailsTheRun) {
  ASSERT_TRUE(start("19,7,0"));  // the east wall is 0.75 m ahead of the disc
  OnboardRig rig;
  std::string error;
  ASSERT_TRUE(rig.start_base(bus_, error)) << error;
  ASSERT_TRUE(bring_up(rig)) << "drives not ready: " << rig.describe() << sim_loop();
  rig.each_tick = [&] { (void)rig.controller.command_velocity({0.3, 0.0}, test::monotonic_ns()); };
  rig.run_until([&] { return sim_.latest("collision").has_value(); }, 8.0);
  const auto collision = sim_.latest("collision");
  ASSERT_TRUE(collision) << "no collision reported";
  std::printf("[ figures ] collision reported at (%.4f, %.4f)\n", collision->value("x", 0.0),
              collision->value("y", 0.0));
  EXPECT_NEAR(collision->value("x", 0.0), 20.0 - 0.25, 0.01);
  EXPECT_NEAR(collision->value("y", 0.0), 7.0, 0.01);
  EXPECT_EQ(collision->value("count", 0), 1);
  // Commanded on, the stalled drives fault each time the controller re-enables
  // them, and the robot stays at the wall.
  rig.run_for(1.5);
  nlohmann::json s = next_state();
  EXPECT_LE(s.value("x", 99.0), 20.0 - 0.25 + 1e-3);
  EXPECT_EQ(s.value("collisions", 0), 1);
  EXPECT_TRUE(s.value("in_contact", false));
  EXPECT_GE(rig.controller.status().safety.drive_faults, 1U);
  // Stopped: the robot stands where the wall stopped it.
  rig.each_tick = [] {};
  rig.controller.command_stop();
  rig.run_for(1.5);
  s = next_state();
  EXPECT_NE(rig.controller.status().state, base::BaseState::kMoving);
  EXPECT_EQ(s.value("v", 1.0), 0.0);
  EXPECT_LE(s.value("x", 99.0), 20.0 - 0.25 + 1e-3);
  EXPECT_EQ(s.value("collisions", 0), 1);
  EXPECT_EQ(sim_.stop(SIGTERM, 5.0), 3);
  const auto stopped = sim_.latest("stopped");
  ASSERT_TRUE(stopped);
  EXPECT_EQ(stopped->value("collisions", 0), 1);
  EXPECT_EQ(stopped->value("exit_status", 0), 3);
}

TEST_F(SimHil, StdinFaultsReachTheOnboardDriversAndSigintStopsCleanly) {
  ASSERT_TRUE(start("10,7,0"));
  OnboardRig rig;
  std::string error;
  ASSERT_TRUE(rig.start_base(bus_, error)) << error;
  rig.start_lms(link_);
  ASSERT_TRUE(rig.run_until(
      [&] {
        return rig.controller.status().state == base::BaseState::kReady &&
               rig.driver->session().state() == sick::LinkState::kStreaming;
      },
      15.0))
      << rig.describe() << sim_loop() << "; LMS " << sick::describe(rig.driver->session().state());

  const std::uint64_t losses = rig.driver->counters().port_losses;
  ASSERT_TRUE(sim_.say("unplug lms"));
  ASSERT_TRUE(rig.run_until([&] { return rig.driver->counters().port_losses > losses; }, 2.0));
  const std::size_t before = rig.sink.scans.size();
  ASSERT_TRUE(rig.run_until([&] { return rig.sink.scans.size() > before; }, 5.0)) << "not streaming after replug";
  EXPECT_EQ(rig.driver->session().counters().reconnects, 1U);

  ASSERT_TRUE(sim_.say("silent right"));
  ASSERT_TRUE(rig.run_until([&] { return rig.controller.status().safety.heartbeat_losses > 0; }, 2.0))
      << rig.describe() << sim_loop();
  EXPECT_EQ(rig.controller.status().state, base::BaseState::kHalted);

  ASSERT_TRUE(sim_.say("no such command"));
  const auto s = sim_.wait_for("state", 2.0, [](const nlohmann::json& j) { return j.value("bad_commands", 0) == 1; });
  ASSERT_TRUE(s);
  EXPECT_TRUE((*s)["drives"]["right"].value("silent", false));
  EXPECT_EQ((*s)["lms"].value("baud", 0U), 500000U);

  const auto t0 = test::monotonic_ns();
  EXPECT_EQ(sim_.stop(SIGINT, 5.0), 0);
  std::printf("[ figures ] SIGINT to exit: %.1f ms\n", static_cast<double>(test::monotonic_ns() - t0) * 1e-6);
  const auto stopped = sim_.latest("stopped");
  ASSERT_TRUE(stopped);
  EXPECT_EQ(stopped->value("reason", ""), "SIGINT");
  EXPECT_EQ((*stopped)["lms"].value("unplugs", 0), 1);
  EXPECT_FALSE(fs::exists(fs::symlink_status(link_))) << "the pty link outlived the simulator";
}

TEST_F(SimHil, QuitOnStdinAndTheDevicesFile) {
  const std::string devices = link_ + ".devices.yaml";
  ASSERT_TRUE(start("10,7,0", {"--devices-out", devices}));
  ASSERT_TRUE(fs::exists(devices));
  std::ifstream in(devices);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("device: " + link_), std::string::npos) << text;
  EXPECT_NE(text.find("backend: virtual"), std::string::npos) << text;
  EXPECT_NE(text.find("interface: " + bus_), std::string::npos) << text;
  ASSERT_TRUE(sim_.say("state"));
  ASSERT_TRUE(sim_.say("quit"));
  EXPECT_EQ(sim_.wait(5.0), 0);
  EXPECT_EQ(sim_.latest("stopped")->value("reason", ""), "quit");
  EXPECT_FALSE(fs::exists(devices));
}

TEST_F(SimHil, AStartInsideAWallAndBadOptionsAreRefused) {
  std::string error;
  EXPECT_FALSE(sim_.start(NBVSCOUT_SIM,
                          {"--map", kMap, "--start", "9,3,0", "--config", kConfig, "--link", link_, "--backend",
                           "virtual", "--interface", bus_},
                          20.0, error));
  EXPECT_NE(error.find("exit status 1"), std::string::npos) << error;
  EXPECT_FALSE(sim_.start(NBVSCOUT_SIM, {"--map", kMap, "--start", "9,3", "--config", kConfig}, 20.0, error));
  EXPECT_NE(error.find("exit status 2"), std::string::npos) << error;
  EXPECT_FALSE(sim_.start(NBVSCOUT_SIM, {"--map", kMap, "--start", "10,7,0", "--speed-up", "0"}, 20.0, error));
  EXPECT_NE(error.find("exit status 2"), std::string::npos) << error;
}

}  // namespace
}  // namespace nbvscout::hil
