// The nbvscout-onboard program itself: a configuration error is one line
// naming the key and exit status 2 before any device is touched, and
// SIGTERM while the base turns stops the motors before the program exits.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <cmath>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>

#include "hal/serial/uucp_lock.hpp"
#include "tests/onboard/app/onboard_rig.hpp"

namespace nbvscout::onboard_test {
namespace {

using namespace std::chrono_literals;

std::uint64_t json_number(const std::string& json, const std::string& key) {
  const auto at = json.find("\"" + key + "\":");
  if (at == std::string::npos) return ~0ULL;
  return std::stoull(json.substr(at + key.size() + 3));
}

TEST(OnboardProgram, AConfigErrorNamesTheKeyAndTouchesNoDevice) {
  OnboardRig rig;
  std::string error;
  ASSERT_TRUE(rig.start({}, error)) << error;
  // The last section read is runtime:, after every device's section.
  const std::string bad = rig.dir() + "/bad.yaml";
  {
    std::ifstream in(rig.config_path());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::string good = "  view_settle_s: 0.2\n";
    ASSERT_NE(text.find(good), std::string::npos);
    text.replace(text.find(good), good.size(), "  view_settle_s: 9\n");
    std::ofstream(bad) << text;
  }
  Child program;
  ASSERT_TRUE(program.start({NBVSCOUT_ONBOARD, "--config", bad}, true));
  const std::optional<int> status = program.wait(10.0);
  ASSERT_TRUE(status.has_value());
  EXPECT_EQ(*status, 2);
  EXPECT_NE(program.output().find(bad + ": runtime.view_settle_s: must be in [0, 5] s, got 9"), std::string::npos)
      << program.output();
  // A key file others may read is refused the same way, before any device.
  const std::string key = rig.dir() + "/link.key";
  ASSERT_EQ(::chmod(key.c_str(), 0644), 0);
  Child permissive;
  ASSERT_TRUE(permissive.start({NBVSCOUT_ONBOARD, "--config", rig.config_path()}, true));
  ASSERT_EQ(permissive.wait(10.0).value_or(-1), 2);
  EXPECT_NE(permissive.output().find("link.link.key_file"), std::string::npos) << permissive.output();
  EXPECT_NE(permissive.output().find("chmod 600"), std::string::npos) << permissive.output();

  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(rig.drives.frames_received(), 0U) << "nothing was sent on the CAN bus";
  EXPECT_FALSE(rig.link_base.connected());
  EXPECT_EQ(rig.link_base.counters().sessions_accepted, 0U) << "the link was never dialled";
  const std::string lms = rig.lms.stop();
  EXPECT_EQ(json_number(lms, "requests"), 0U) << "the LMS got no telegram: " << lms;
}

// issue 13: two programs with the same robot.yaml took the link, the drives
// and the LMS from each other. The second now finds the serial device's
// lock file and the CAN node set's lock taken and exits 2 naming the
// first's PID, before it touches a device or dials the link.
TEST(OnboardProgram, ASecondInstanceExits2NamingTheFirst) {
  OnboardRig rig;
  std::string error;
  ASSERT_TRUE(rig.start({}, error)) << error;
  Child first;
  ASSERT_TRUE(first.start({NBVSCOUT_ONBOARD, "--config", rig.config_path()}, true));
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (!rig.link_base.connected() && std::chrono::steady_clock::now() < deadline) {
    ASSERT_FALSE(first.wait(0.0).has_value()) << first.output();
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_TRUE(rig.link_base.connected()) << "the first program never connected: " << first.output();
  const std::uint64_t sessions = rig.link_base.counters().sessions_accepted;
  Child second;
  ASSERT_TRUE(second.start({NBVSCOUT_ONBOARD, "--config", rig.config_path()}, true));
  const std::optional<int> status = second.wait(10.0);
  ASSERT_TRUE(status.has_value()) << "the second program kept running";
  EXPECT_EQ(*status, 2) << second.output();
  const std::string pid = "PID " + std::to_string(first.pid());
  EXPECT_NE(second.output().find(pid), std::string::npos) << second.output();
  EXPECT_NE(second.output().find(rig.dir()), std::string::npos) << "names the lock file: " << second.output();
  std::this_thread::sleep_for(500ms);
  EXPECT_FALSE(first.wait(0.0).has_value()) << "the first program goes on";
  EXPECT_TRUE(rig.link_base.connected());
  EXPECT_EQ(rig.link_base.counters().sessions_accepted, sessions) << "the second never dialled the link";
  first.signal(SIGTERM);
  EXPECT_EQ(first.wait(10.0).value_or(-1), 0) << first.output();
  // A clean exit removes its lock files.
  for (const auto& entry : fs::directory_iterator(rig.dir())) {
    EXPECT_EQ(entry.path().filename().string().find("LCK.."), std::string::npos) << entry.path();
    EXPECT_EQ(entry.path().filename().string().find(".lock"), std::string::npos) << entry.path();
  }
}

// A program killed with SIGKILL leaves its lock file behind; the next one
// takes it over (even before the killed one is reaped) and runs.
TEST(OnboardProgram, AKilledInstanceIsReplacedWithoutHelp) {
  OnboardRig rig;
  std::string error;
  ASSERT_TRUE(rig.start({}, error)) << error;
  Child first;
  ASSERT_TRUE(first.start({NBVSCOUT_ONBOARD, "--config", rig.config_path()}, true));
  auto deadline = std::chrono::steady_clock::now() + 20s;
  while (!rig.link_base.connected() && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_TRUE(rig.link_base.connected()) << first.output();
  const std::uint64_t sessions = rig.link_base.counters().sessions_activated;
  first.signal(SIGKILL);  // not reaped yet: a zombie until first.wait()
  std::this_thread::sleep_for(100ms);
  ASSERT_TRUE(fs::exists(fs::path(rig.dir()) / hal::serial::UucpLock::lock_name(rig.dir() + "/lms")))
      << "the killed program's lock file is left";
  Child second;
  ASSERT_TRUE(second.start({NBVSCOUT_ONBOARD, "--config", rig.config_path()}, true));
  deadline = std::chrono::steady_clock::now() + 20s;
  while (rig.link_base.counters().sessions_activated == sessions && std::chrono::steady_clock::now() < deadline) {
    ASSERT_FALSE(second.wait(0.0).has_value()) << second.output();
    std::this_thread::sleep_for(20ms);
  }
  EXPECT_GT(rig.link_base.counters().sessions_activated, sessions) << second.output();
  EXPECT_TRUE(first.wait(1.0).has_value());
  second.signal(SIGTERM);
  EXPECT_EQ(second.wait(10.0).value_or(-1), 0) << second.output();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

// issue 13: a wrong link key, a missing LMS and missing drives produced no
// message at all. Each is now one line with its reason, however often the
// program retries in the meantime.
TEST(OnboardProgram, AWrongKeyNoLmsAndNoDrivesAreEachSaidOnce) {
  OnboardRig rig;
  std::string error;
  ASSERT_TRUE(rig.start({}, error)) << error;
  (void)rig.lms.stop();
  rig.drives.stop();
  {
    std::ofstream(rig.dir() + "/link.key") << std::string(63, '7') << "1\n";  // not the base's key
  }
  Child program;
  ASSERT_TRUE(program.start({NBVSCOUT_ONBOARD, "--config", rig.config_path(), "--duration", "8"}, true));
  ASSERT_TRUE(program.wait(30.0).has_value()) << program.output();
  const std::string& out = program.output();
  EXPECT_GE(rig.link_base.counters().handshake_failures, 3U) << "the robot kept retrying";
  EXPECT_EQ(count(out, "link: refused: the base at 127.0.0.1:"), 1U) << out;
  EXPECT_EQ(count(out, "most likely a wrong key"), 1U) << out;
  EXPECT_EQ(count(out, "link: authenticated"), 0U) << out;
  EXPECT_EQ(count(out, "LMS: cannot open " + rig.dir() + "/lms"), 1U) << out;
  EXPECT_EQ(count(out, "LMS: "), 1U) << out;
  EXPECT_EQ(count(out, "drives: fault: bring-up failed, node 1 not answering, node 2 not answering"), 1U) << out;
  EXPECT_EQ(count(out, "drives: "), 1U) << out;
}

// The same wrong key seen from both ends: the NBV process refuses each
// connection and says so, once per reason, and so does the robot.
TEST(OnboardProgram, BothEndsSayOnceThatTheKeysDiffer) {
  OnboardRig rig;
  std::string error;
  ASSERT_TRUE(rig.start({}, error)) << error;
  const std::string src = NBVSCOUT_SOURCE_DIR;
  const std::string base_key = rig.dir() + "/base.key";
  {
    std::ofstream(base_key) << std::string(63, '5') << "a\n";
  }
  ASSERT_EQ(::chmod(base_key.c_str(), 0600), 0);
  const std::string offboard = rig.dir() + "/offboard.yaml";
  {
    std::ofstream(offboard) << "link:\n  file: " << src << "/config/link.yaml\n  link:\n    listen_host: 127.0.0.1\n"
                            << "    key_file: " << base_key << "\n"
                            << "layout:\n  file: " << src << "/config/layout.yaml\n"
                            << "planner:\n  file: " << src << "/config/planner.yaml\n"
                            << "journal:\n  path: " << rig.dir() << "/journal\n"
                            << "output:\n  dir: " << rig.dir() << "/out\n";
  }
  Child nbv;
  ASSERT_TRUE(nbv.start({NBVSCOUT_NBV, "--config", offboard, "--link-port", "0", "--no-monitor"}, true));
  const std::string listening = "link listening on 127.0.0.1:";
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (nbv.output().find(listening) == std::string::npos && std::chrono::steady_clock::now() < deadline) {
    ASSERT_FALSE(nbv.wait(0.0).has_value()) << nbv.output();
    std::this_thread::sleep_for(20ms);
  }
  const std::size_t at = nbv.output().find(listening);
  ASSERT_NE(at, std::string::npos) << nbv.output();
  const int port = std::stoi(nbv.output().substr(at + listening.size()));
  // The rig's robot.yaml, dialling the NBV process instead of the rig's base.
  std::string robot;
  {
    std::ifstream in(rig.config_path());
    robot.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  }
  const std::string rig_port = "server_port: " + std::to_string(rig.link_base.port());
  ASSERT_NE(robot.find(rig_port), std::string::npos);
  robot.replace(robot.find(rig_port), rig_port.size(), "server_port: " + std::to_string(port));
  std::ofstream(rig.dir() + "/robot-nbv.yaml") << robot;
  Child program;
  ASSERT_TRUE(program.start({NBVSCOUT_ONBOARD, "--config", rig.dir() + "/robot-nbv.yaml", "--duration", "6"}, true));
  ASSERT_TRUE(program.wait(30.0).has_value()) << program.output();
  nbv.signal(SIGTERM);
  ASSERT_TRUE(nbv.wait(20.0).has_value()) << nbv.output();
  const std::string& base_out = nbv.output();
  EXPECT_EQ(count(base_out, "link: refused a robot (connection 1): the tag check of the robot's Hello failed: most "
                            "likely a wrong key"),
            1U)
      << base_out;
  EXPECT_EQ(count(base_out, "link: refused a robot"), 1U) << "repeats are not logged again: " << base_out;
  EXPECT_EQ(count(base_out, "link: robot authenticated"), 0U) << base_out;
  EXPECT_EQ(count(program.output(), "link: refused: "), 1U) << program.output();
  EXPECT_EQ(count(program.output(), "most likely a wrong key"), 1U) << program.output();
}

// ... and the way back up, then the simulator dying: each change one line.
TEST(OnboardProgram, UpThenTheSimulatorDiesEachChangeSaidOnce) {
  OnboardRig rig;
  std::string error;
  RigOptions o;
  o.drives_in_process = false;  // the drive emulator program, killed below
  ASSERT_TRUE(rig.start(o, error)) << error;
  Child program;
  ASSERT_TRUE(program.start({NBVSCOUT_ONBOARD, "--config", rig.config_path()}, true));
  const auto up = [&] {
    const std::string& out = program.output();
    return count(out, "link: authenticated") > 0 && count(out, "LMS: streaming") > 0 &&
           count(out, "drives: operational") > 0;
  };
  const auto deadline = std::chrono::steady_clock::now() + 25s;
  while (!up() && std::chrono::steady_clock::now() < deadline) {
    ASSERT_FALSE(program.wait(0.0).has_value()) << program.output();
    std::this_thread::sleep_for(50ms);
  }
  ASSERT_TRUE(up()) << program.output();
  std::this_thread::sleep_for(2s);
  (void)rig.lms.stop();
  rig.drive_program.stop(SIGKILL);
  std::this_thread::sleep_for(3s);
  rig.link_base.stop();
  std::this_thread::sleep_for(std::chrono::duration<double>(3.0 + 1.5));  // rx_timeout_s, and a status run
  program.signal(SIGTERM);
  ASSERT_TRUE(program.wait(10.0).has_value()) << program.output();
  const std::string& out = program.output();
  EXPECT_EQ(count(out, "link: authenticated with the base at 127.0.0.1:"), 1U) << out;
  EXPECT_EQ(count(out, "LMS: streaming on " + rig.dir() + "/lms at 500000 baud"), 1U) << out;
  EXPECT_EQ(count(out, "drives: operational (nodes 1 and 2)"), 1U) << out;
  EXPECT_EQ(count(out, "LMS: lost: " + rig.dir() + "/lms vanished"), 1U) << out;
  // issue 14: the start-up's 0x32 error list, empty for a sound LMS.
  EXPECT_EQ(count(out, "LMS: error list (0x32) of " + rig.dir() + "/lms: none"), 1U) << out;
  // On a loaded machine the start-up probe may time out once before the
  // LMS answers: that change is said too, once however often it retries.
  EXPECT_LE(count(out, "LMS: no answer"), 1U) << out;
  EXPECT_EQ(count(out, "LMS: ") - count(out, "LMS: no answer"), 3U) << out;
  EXPECT_EQ(count(out, "drives: halted: a drive's heartbeat was lost"), 1U) << out;
  EXPECT_EQ(count(out, "link: lost: "), 1U) << out;
  EXPECT_LE(count(out, "link: "), 3U) << "lost, then at most one line for the failing reconnects: " << out;
}

// issue 14: the refusal of a sensor whose status reports a device error
// pointed at "its 0x32 error list in the start-up log", and the program
// logged no such list. The list now comes first, once, and the refusal
// after it, once, however often the fault retries (fault_retry_s 5 s).
TEST(OnboardProgram, ADeviceErrorIsRefusedOnceAfterItsErrorList) {
  OnboardRig rig;
  std::string error;
  RigOptions o;
  o.lms_args.push_back("--device-error");  // status device byte 1, and 0x32 lists type 0x04 number 0x01
  ASSERT_TRUE(rig.start(o, error)) << error;
  Child program;
  ASSERT_TRUE(program.start({NBVSCOUT_ONBOARD, "--config", rig.config_path(), "--duration", "8"}, true));
  ASSERT_TRUE(program.wait(30.0).has_value()) << program.output();
  const std::string& out = program.output();
  const std::string list = "LMS: error list (0x32) of " + rig.dir() + "/lms: 1 error(s), type/number: 0x04/0x01\n";
  const std::string refusal = "LMS: fault: the LMS reports a device error in its status";
  EXPECT_EQ(count(out, list), 1U) << out;
  EXPECT_EQ(count(out, "LMS: error list"), 1U) << out;
  EXPECT_EQ(count(out, refusal), 1U) << out;
  EXPECT_LT(out.find("LMS: error list"), out.find(refusal)) << out;
  EXPECT_EQ(count(out, "LMS: streaming"), 0U) << out;
  const std::string lms = rig.lms.stop();
  EXPECT_GE(json_number(lms, "requests"), 4U) << "probed twice (0x31, 0x32 each): " << lms;
  EXPECT_EQ(json_number(lms, "config_writes"), 0U) << lms;
}

TEST(OnboardProgram, SigtermStopsTheMotorsBeforeItExits) {
  OnboardRig rig;
  std::string error;
  ASSERT_TRUE(rig.start({}, error)) << error;
  Child program;
  ASSERT_TRUE(program.start({NBVSCOUT_ONBOARD, "--config", rig.config_path()}));
  // Up: the base reports, and a rotation command turns the wheels.
  const auto deadline = std::chrono::steady_clock::now() + 25s;
  bool turning = false;
  auto last_send = std::chrono::steady_clock::now() - 1s;
  while (std::chrono::steady_clock::now() < deadline && !turning) {
    if (rig.link_base.connected() && std::chrono::steady_clock::now() - last_send > 300ms) {
      link::Command rotate;
      rotate.kind = link::CommandKind::kRotate;
      rotate.angle_rad = 3.0;  // repeated: each one refreshes the motion watchdog
      rotate.rate_rad_s = 1.0;
      rig.link_base.send(rotate);
      last_send = std::chrono::steady_clock::now();
    }
    turning = std::abs(rig.drives.twist().w) > 0.5;
    std::this_thread::sleep_for(5ms);
    ASSERT_FALSE(program.wait(0.0).has_value()) << program.output();
  }
  ASSERT_TRUE(turning) << "the base never turned";
  const auto sigterm = std::chrono::steady_clock::now();
  program.signal(SIGTERM);
  // Keep commanding: while it stops, motion commands are refused.
  double w_at_exit = 1.0;
  double stopped_after_s = -1.0;
  std::optional<int> status;
  while (!(status = program.wait(0.0)) && std::chrono::steady_clock::now() - sigterm < 5s) {
    const double w = std::abs(rig.drives.twist().w);
    if (stopped_after_s < 0.0 && w < 0.01) {
      stopped_after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - sigterm).count();
    }
    w_at_exit = w;
    link::Command rotate;
    rotate.kind = link::CommandKind::kRotate;
    rotate.angle_rad = 3.0;
    rotate.rate_rad_s = 1.0;
    rig.link_base.send(rotate);
    std::this_thread::sleep_for(2ms);
  }
  const double exit_after_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - sigterm).count();
  ASSERT_TRUE(status.has_value()) << "still running 5 s after SIGTERM";
  EXPECT_EQ(*status, 0) << program.output();
  EXPECT_LT(w_at_exit, 0.01) << "the wheels still turned when the program exited";
  EXPECT_GE(stopped_after_s, 0.0);
  EXPECT_LE(stopped_after_s, exit_after_s);
  EXPECT_NE(program.output().find("\"stopped_cleanly\":true"), std::string::npos) << program.output();
  std::this_thread::sleep_for(300ms);
  EXPECT_LT(std::abs(rig.drives.twist().w), 0.01) << "refused commands did not move it again";
  std::printf("[ onboard ] SIGTERM: wheels at rest after %.3f s, program exited after %.3f s\n", stopped_after_s,
              exit_after_s);
}

}  // namespace
}  // namespace nbvscout::onboard_test
