// nbvscout-onboard's loop (OnboardLoop, in this process, configured from a
// robot.yaml composed of the shipped config/ files) against the real LMS
// emulator on a pty, the drive emulator on the virtual CAN bus and the base's
// end of the link over loopback TCP: models and status reach the base, and
// each kind of command does what it says (rotate, speed mode, batch,
// continuous off, raw scan, 360-degree view, averaging).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>

#include "onboard/app/onboard_loop.hpp"
#include "tests/onboard/app/onboard_rig.hpp"

namespace nbvscout::onboard_test {
namespace {

using app::OnboardLoop;

struct Running {
  OnboardRig rig;
  std::unique_ptr<OnboardLoop> loop;

  bool start(const RigOptions& o, std::string& error) {
    if (!rig.start(o, error)) return false;
    const auto config = app::load_robot_config(rig.config_path(), error);
    if (!config) return false;
    loop = std::make_unique<OnboardLoop>(*config);
    hal::os::RealtimeOutcome rt;
    return loop->configure(error) && loop->activate({false}, rt, error);
  }
  void step() {
    loop->read();
    loop->update();
    loop->write();
  }
  bool run_until(const std::function<bool()>& done, double timeout_s) {
    return onboard_test::run_until([this] { step(); }, done, timeout_s);
  }
  void run_for(double s) { (void)run_until([] { return false; }, s); }
  bool ready() const {
    return loop->sick_driver().session().streaming() && loop->base().status().state == base::BaseState::kReady &&
           loop->link_client().state() == link::LinkClient::State::kConnected;
  }
};

link::Command command(link::CommandKind kind) {
  link::Command c;
  c.kind = kind;
  return c;
}

// issue 14: the status byte ending every LMS telegram is the sensor's
// health. An emulator whose trailer reports pollution (0x90: bit 7, severity
// 0) must reach the base as the Status fault kLaserUnhealthy, while the
// scans still stream and are fitted (a dirty window is not a stop).
TEST(OnboardSystem, ATrailerStatusByteReportingPollutionIsTheLaserUnhealthyFault) {
  Running r;
  std::string error;
  RigOptions o;
  o.lms_args.insert(o.lms_args.end(), {"--status-byte", "144"});
  ASSERT_TRUE(r.start(o, error)) << error;
  ASSERT_TRUE(r.run_until(
      [&] {
        const auto s = r.rig.link_base.last_status();
        return r.ready() && r.rig.link_base.model_count() >= 5 && s &&
               s->get(link::StatusCounter::kScansReceived) > 5;
      },
      25.0))
      << "LMS " << sick::describe(r.loop->sick_driver().session().state()) << ", models "
      << r.rig.link_base.model_count();
  const sick::SensorHealth& health = r.loop->sick_driver().session().health();
  EXPECT_EQ(health.last_status_byte, 0x90);
  EXPECT_FALSE(health.healthy());
  EXPECT_GE(health.unhealthy_telegrams, 5U);
  const link::Status s = *r.rig.link_base.last_status();
  EXPECT_NE(s.faults & link::fault::kLaserUnhealthy, 0U) << "faults 0x" << std::hex << s.faults;
  EXPECT_EQ(s.faults & (link::fault::kLaserNoData | link::fault::kLaserReconnecting), 0U)
      << "streaming: only the health bit; faults 0x" << std::hex << s.faults;
}

TEST(OnboardSystem, ServesTheLinkAndCarriesOutItsCommands) {
  Running r;
  std::string error;
  ASSERT_TRUE(r.start({}, error)) << error;
  ASSERT_TRUE(r.run_until([&] { return r.ready() && r.rig.link_base.model_count() >= 20; }, 25.0))
      << "LMS " << sick::describe(r.loop->sick_driver().session().state()) << ", base state "
      << static_cast<int>(r.loop->base().status().state) << ", models " << r.rig.link_base.model_count();

  // Continuous mode: every scan, in order, each with the LMS's field of view,
  // the configured range and the room's walls as polylines (seen from
  // inside, one polyline round the corners in view).
  {
    const auto models = r.rig.link_base.models();
    for (std::size_t i = 1; i < models.size(); ++i) EXPECT_EQ(models[i].seq, models[i - 1].seq + 1);
    for (const auto& m : models) {
      EXPECT_NEAR(m.fov_rad, std::numbers::pi, 1e-4);
      EXPECT_NEAR(m.max_range_m, 8.0, 1e-3);
      EXPECT_GE(m.polylines, 1U);
      EXPECT_GE(m.vertices, 3U);
    }
  }
  ASSERT_TRUE(r.run_until(
      [&] {
        const auto s = r.rig.link_base.last_status();
        return s && s->get(link::StatusCounter::kScansReceived) > 10;
      },
      3.0));
  {
    const link::Status s = *r.rig.link_base.last_status();
    EXPECT_GE(s.counter_count, static_cast<std::size_t>(link::StatusCounter::kCount));
    EXPECT_EQ(s.state, link::RobotState::kIdle);
    EXPECT_EQ(s.faults & link::fault::kLaserUnhealthy, 0U) << "the emulator's trailer is 0x10, sound";
  }

  // Rotate 0.4 rad: the odometry, and the emulator's ground truth, turn by it.
  const double theta0 = r.loop->base().status().pose.theta;
  const double truth0 = r.rig.drives.truth().theta;
  link::Command rotate = command(link::CommandKind::kRotate);
  rotate.angle_rad = 0.4;
  rotate.rate_rad_s = 0.8;
  r.rig.link_base.send(rotate);
  ASSERT_TRUE(r.run_until([&] { return r.loop->base().status().state == base::BaseState::kMoving; }, 3.0));
  ASSERT_TRUE(r.run_until([&] { return r.loop->at_rest(); }, 5.0));
  EXPECT_NEAR(r.loop->base().status().pose.theta - theta0, 0.4, 0.02);
  EXPECT_NEAR(r.rig.drives.truth().theta - truth0, 0.4, 0.03);

  // Speed mode 5 scans/s.
  r.rig.link_base.send([] {
    link::Command c = command(link::CommandKind::kSetSpeedMode);
    c.scans_per_s = 5;
    return c;
  }());
  r.run_for(0.5);
  std::size_t before = r.rig.link_base.model_count();
  r.run_for(2.0);
  const std::size_t at_5 = r.rig.link_base.model_count() - before;
  EXPECT_GE(at_5, 8U);
  EXPECT_LE(at_5, 12U);

  // Continuous off: nothing streams; a batch of 20 is 20 models, then silence.
  r.rig.link_base.send([] {
    link::Command c = command(link::CommandKind::kSetContinuous);
    c.continuous = false;
    return c;
  }());
  r.run_for(0.5);
  before = r.rig.link_base.model_count();
  r.run_for(0.5);
  EXPECT_EQ(r.rig.link_base.model_count(), before);
  r.rig.link_base.send([] {
    link::Command c = command(link::CommandKind::kSetBatch);
    c.batch = 20;
    return c;
  }());
  ASSERT_TRUE(r.run_until([&] { return r.rig.link_base.model_count() >= before + 20; }, 5.0));
  r.run_for(0.5);
  EXPECT_EQ(r.rig.link_base.model_count(), before + 20);

  // A raw scan comes with the next model sent (a batch of 1 here).
  r.rig.link_base.send(command(link::CommandKind::kRequestRawScan));
  r.rig.link_base.send([] {
    link::Command c = command(link::CommandKind::kSetBatch);
    c.batch = 1;
    return c;
  }());
  ASSERT_TRUE(r.run_until([&] { return r.rig.link_base.raw_scans() == 1; }, 3.0));

  // The 360-degree view: four scans at rest, 90 degrees apart, and back to
  // the heading it started from.
  const std::size_t view_first = r.rig.link_base.model_count();
  const double heading = r.loop->base().status().pose.theta;
  link::Command view = command(link::CommandKind::kView360);
  view.rate_rad_s = 0.8;
  r.rig.link_base.send(view);
  ASSERT_TRUE(r.run_until([&] { return r.loop->view().active(); }, 2.0));
  bool sensing_seen = false;
  ASSERT_TRUE(r.run_until(
      [&] {
        if (const auto s = r.rig.link_base.last_status(); s && s->state == link::RobotState::kSensing) sensing_seen = true;
        return !r.loop->view().active();
      },
      30.0));
  r.run_for(0.3);
  EXPECT_TRUE(sensing_seen);
  EXPECT_EQ(r.loop->view().counters().completed, 1U);
  const auto models = r.rig.link_base.models();
  ASSERT_EQ(models.size(), view_first + 4);
  for (std::size_t i = 0; i < view_first; ++i) EXPECT_EQ(models[i].view_stop, 0U) << "model " << i;
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(models[view_first + static_cast<std::size_t>(k)].view_stop, k + 1) << "stop " << k;
    EXPECT_NEAR(models[view_first + static_cast<std::size_t>(k)].pose.theta - heading, k * std::numbers::pi / 2, 0.03)
        << "stop " << k;
  }
  EXPECT_NEAR(r.loop->base().status().pose.theta - heading, 2 * std::numbers::pi, 0.03);

  // Averaging by the sensor: the LMS switches to 0xB6 mean values, streamed.
  r.rig.link_base.send([] {
    link::Command c = command(link::CommandKind::kSetAveraging);
    c.averaging = 4;
    return c;
  }());
  r.rig.link_base.send([] {
    link::Command c = command(link::CommandKind::kSetContinuous);
    c.continuous = true;
    return c;
  }());
  ASSERT_TRUE(r.run_until([&] { return r.loop->sick_driver().session().output_mode().mean_of == 4; }, 5.0));
  before = r.rig.link_base.model_count();
  ASSERT_TRUE(r.run_until([&] { return r.rig.link_base.model_count() >= before + 5; }, 5.0));

  // Every command was acked, none refused by the base, nothing dropped.
  ASSERT_TRUE(r.run_until([&] { return r.rig.link_base.acks().size() == 9; }, 2.0));
  for (const link::Ack& a : r.rig.link_base.acks()) EXPECT_NE(a.result, link::AckResult::kRejected);
  EXPECT_EQ(r.loop->counters().commands, 9U);
  EXPECT_EQ(r.loop->counters().commands_refused, 0U);
  EXPECT_EQ(r.loop->counters().models_dropped, 0U);
  EXPECT_EQ(r.loop->scans_dropped(), 0U);
  EXPECT_EQ(r.rig.link_base.counters().model_gaps, 0U);
  for (const runtime::TaskSpec& s : runtime::kSchedule) {
    const runtime::TaskStats& t = r.loop->stats(s.task);
    std::printf("[ onboard ] %-13.*s runs %6llu  overruns %llu  latency p99.9 %7.1f us  max %7.1f us  run max %7.1f us\n",
                static_cast<int>(s.name.size()), s.name.data(), static_cast<unsigned long long>(t.runs),
                static_cast<unsigned long long>(t.overruns), static_cast<double>(t.latency.quantile_ns(0.999)) * 1e-3,
                static_cast<double>(t.worst_latency_ns) * 1e-3, static_cast<double>(t.worst_run_ns) * 1e-3);
  }
}

}  // namespace
}  // namespace nbvscout::onboard_test
