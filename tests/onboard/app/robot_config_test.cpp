// config/robot.yaml: the shipped files load; each kind of mistake (a missing
// section or key, a wrong unit, a value out of range, sections that do not
// agree) gives one message naming robot.yaml, the section and the key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include "onboard/app/robot_config.hpp"

namespace nbvscout::app {
namespace {

namespace fs = std::filesystem;

const fs::path kConfig = fs::path(NBVSCOUT_SOURCE_DIR) / "config";

// robot.yaml's own sections, complete: every key of sensing: and runtime:.
const std::vector<std::pair<std::string, std::vector<std::pair<std::string, std::string>>>> kOwnSections = {
    {"sensing", {{"min_range_m", "0.0"}, {"max_range_m", "8.0"}, {"max_incidence_rad", "1.0471975511965976"}}},
    {"runtime",
     {{"tick_period_s", "0.005"},
      {"sched_fifo", "false"},
      {"sched_priority", "50"},
      {"mlockall", "false"},
      {"cpu", "-1"},
      {"scan_queue", "8"},
      {"stop_timeout_s", "2.0"},
      {"view_settle_s", "0.2"},
      {"lock_dir", "/run/lock"}}},
    {"protective_stop", {{"file", (kConfig / "protective_stop.yaml").string()}}},
};

// Both sections, with section.key set to `value` (raw YAML text), or left
// out when `value` is empty; a section named `drop_section` is left out.
std::string own_sections(const std::string& section = "", const std::string& key = "", const std::string& value = "x",
                         const std::string& drop_section = "") {
  std::string out;
  for (const auto& [name, keys] : kOwnSections) {
    if (name == drop_section) continue;
    out += name + ":\n";
    bool found = false;
    for (const auto& [k, v] : keys) {
      if (name == section && k == key) {
        found = true;
        if (!value.empty()) out += "  " + k + ": " + value + "\n";
      } else {
        out += "  " + k + ": " + v + "\n";
      }
    }
    if (name == section && !found) out += "  " + key + ": " + value + "\n";
  }
  return out;
}

class RobotYaml : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("nbv-robot-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // A robot.yaml that composes the shipped files, with `extra` appended
  // under the given sections (YAML text, already indented), and `tail`
  // (default: own_sections()) as its sensing: and runtime:.
  std::string load(const std::string& sick_extra, const std::string& base_extra, const std::string& link_extra,
                   const std::string& tail, std::optional<RobotConfig>* out = nullptr) {
    const fs::path p = dir_ / "robot.yaml";
    {
      std::ofstream y(p);
      y << "sick:\n  file: " << (kConfig / "sick.yaml").string() << "\n" << sick_extra
        << "base:\n  file: " << (kConfig / "base.yaml").string() << "\n  control:\n    command_timeout_s: 1.0\n"
        << base_extra << "link:\n  file: " << (kConfig / "link.yaml").string() << "\n" << link_extra
        << (tail.empty() ? own_sections() : tail);
    }
    std::string error;
    auto c = load_robot_config(p, error);
    if (out != nullptr) *out = c;
    if (c) return {};
    EXPECT_EQ(error.rfind(p.string() + ": ", 0), 0U) << "names the file: " << error;
    return error.substr(p.string().size() + 2);
  }

  fs::path dir_;
};

TEST(RobotConfig, TheShippedFilesLoad) {
  for (const char* name : {"robot.yaml", "robot-emulators.yaml"}) {
    std::string error;
    const auto c = load_robot_config(kConfig / name, error);
    ASSERT_TRUE(c) << name << ": " << error;
    EXPECT_EQ(c->sick.driver.device, "/tmp/lms0");
    EXPECT_DOUBLE_EQ(c->base.base.command_timeout_s, 1.0);  // robot.yaml's override of base.yaml
    EXPECT_DOUBLE_EQ(c->base.base.wheel_radius_m, 0.1);     // base.yaml's own value
    EXPECT_DOUBLE_EQ(c->protective_stop.robot_radius_m, 0.25);  // robot_geometry.yaml, through protective_stop.yaml
    EXPECT_DOUBLE_EQ(c->protective_stop.sensor_mount.x, 0.0);
    EXPECT_DOUBLE_EQ(c->protective_stop.margin_m, 0.05);
    EXPECT_DOUBLE_EQ(c->runtime.tick_period_s, 0.005);
    EXPECT_NEAR(c->sensing.max_incidence_rad, 1.0471975511965976, 1e-15);  // config/sensing.yaml
  }
  std::string error;
  const auto robot = load_robot_config(kConfig / "robot.yaml", error);
  const auto emulated = load_robot_config(kConfig / "robot-emulators.yaml", error);
  ASSERT_TRUE(robot && emulated);
  EXPECT_EQ(robot->base.can.backend, "socketcan");
  EXPECT_TRUE(robot->runtime.sched_fifo);
  EXPECT_TRUE(robot->runtime.mlockall);
  EXPECT_EQ(emulated->base.can.backend, "virtual");
  EXPECT_EQ(emulated->base.can.interface, "nbvscout");
  EXPECT_EQ(emulated->link.server_host, "127.0.0.1");
  EXPECT_EQ(emulated->link.key_file, fs::path("/tmp/nbvscout-link.key"));
  EXPECT_EQ(emulated->link.server_port, 47800);  // link.yaml's, not overridden
}

TEST_F(RobotYaml, OverridesMergeIntoTheNamedFile) {
  std::optional<RobotConfig> c;
  ASSERT_EQ(load("  sick:\n    device: /dev/ttyS3\n  server:\n    mode: rate:5\n",
                 "  kinematics:\n    wheel_radius_m: 0.08\n", "  link:\n    server_port: 5000\n",
                 own_sections("runtime", "cpu", "1"), &c),
            "");
  ASSERT_TRUE(c);
  EXPECT_EQ(c->sick.driver.device, "/dev/ttyS3");
  EXPECT_EQ(c->sick.driver.session.target_baud, 500000U);  // the rest of sick.yaml stays
  EXPECT_EQ(c->sick.start.mode, sensor_server::Mode::kRate);
  EXPECT_DOUBLE_EQ(c->base.base.wheel_radius_m, 0.08);
  EXPECT_DOUBLE_EQ(c->base.base.track_width_m, 0.4);
  EXPECT_EQ(c->link.server_port, 5000);
  EXPECT_EQ(c->runtime.cpu, 1);
  EXPECT_EQ(c->runtime.scan_queue, 8U);
  // A relative key file is relative to the section's own file.
  EXPECT_EQ(c->link.key_file, fs::path("/etc/nbvscout/link.key"));
}

TEST_F(RobotYaml, EveryErrorNamesItsKey) {
  // Out of range, with the value found.
  EXPECT_EQ(load("", "  kinematics:\n    wheel_radius_m: 5\n", "", ""),
            "base (" + (kConfig / "base.yaml").string() +
                "): kinematics.wheel_radius_m must be in (0, 2) m and track_width_m in (0, 5) m; "
                "got wheel_radius_m 5, track_width_m 0.4");
  EXPECT_EQ(load("  sick:\n    reply_timeout_s: -0.1\n", "", "", ""),
            "sick (" + (kConfig / "sick.yaml").string() + "): sick.reply_timeout_s: must be > 0 s, got -0.1");
  EXPECT_EQ(load("  sick:\n    baud: 115200\n", "", "", "").substr(0, 4), "sick");
  EXPECT_NE(load("  sick:\n    baud: 115200\n", "", "", "").find("sick.baud: must be 9600, 38400 or 500000 baud, got 115200"),
            std::string::npos);
  EXPECT_NE(load("", "", "  limits:\n    max_speed_m_s: 9\n", "").find("limits.max_speed_m_s must be in (0, 5] m/s, got 9"),
            std::string::npos);
  EXPECT_EQ(load("", "", "", own_sections("runtime", "sched_priority", "120")),
            "runtime.sched_priority: must be in [1, 99], got 120");
  EXPECT_EQ(load("", "", "", own_sections("runtime", "tick_period_s", "0.003")),
            "runtime.tick_period_s: must divide every timer-released task's period (5, 10, 20, 100 ms), got 0.003");
  EXPECT_EQ(load("", "", "", own_sections("sensing", "max_incidence_rad", "2")),
            "sensing.max_incidence_rad: must be in (0, 1.5708] rad, got 2");
  // A wrong unit: a key with another unit's suffix is unknown, a value with a unit is not a number.
  EXPECT_NE(load("", "  kinematics:\n    wheel_radius_mm: 100\n", "", "").find("kinematics.wheel_radius_mm: unknown key"),
            std::string::npos);
  EXPECT_NE(load("  sick:\n    reply_timeout_ms: 150\n", "", "", "").find("sick.reply_timeout_ms: unknown key"),
            std::string::npos);
  EXPECT_NE(load("", "  kinematics:\n    wheel_radius_m: 10cm\n", "", "")
                .find("kinematics.wheel_radius_m: expected a number, got '10cm'"),
            std::string::npos);
  EXPECT_EQ(load("", "", "", own_sections("runtime", "stop_timeout_ms", "2000")), "runtime.stop_timeout_ms: unknown key");
  EXPECT_EQ(load("", "", "", own_sections("runtime", "mlockall", "maybe")), "runtime.mlockall: expected true or false, got 'maybe'");
  EXPECT_EQ(load("", "", "", own_sections("runtime", "cpu", "0\n  cpu: 1")), "runtime.cpu: given twice");
  // Missing.
  EXPECT_NE(load("", "", "  link:\n    rx_timeout_s: ~\n", "").find("link.rx_timeout_s"), std::string::npos);
  EXPECT_NE(load("  sick:\n    device: ''\n", "", "", "").find("sick.device: required"), std::string::npos);
  EXPECT_NE(load("", "", "", own_sections() + "gripper:\n  force_n: 3\n").find("gripper: unknown section"), std::string::npos);
}

// issue 13: a missing runtime: (or sensing:) section was silently defaulted,
// while a missing link: was an error. Now all five sections, and every key
// of robot.yaml's own two, are required, as every key of link: is: a robot
// must not run on defaults nobody wrote down.
TEST_F(RobotYaml, EverySectionAndKeyIsRequired) {
  EXPECT_EQ(load("", "", "", own_sections("", "", "x", "runtime")), "runtime: section missing");
  EXPECT_EQ(load("", "", "", own_sections("", "", "x", "sensing")), "sensing: section missing");
  EXPECT_EQ(load("", "", "", own_sections("", "", "x", "protective_stop")), "protective_stop: section missing");
  EXPECT_NE(load("", "", "", own_sections("protective_stop", "margin_m", "-0.1")).find("margin_m: must be in [0, 1] m"),
            std::string::npos);
  EXPECT_EQ(load("", "", "", own_sections("runtime", "view_settle_s", "")), "runtime.view_settle_s: missing");
  EXPECT_EQ(load("", "", "", own_sections("runtime", "lock_dir", "")), "runtime.lock_dir: missing");
  EXPECT_EQ(load("", "", "", own_sections("sensing", "min_range_m", "")), "sensing.min_range_m: missing");
  EXPECT_EQ(load("", "", "", own_sections("runtime", "lock_dir", "run/lock")),
            "runtime.lock_dir: must be an absolute directory path, got 'run/lock'");
  // The same as a missing link: section.
  const fs::path p = dir_ / "robot.yaml";
  {
    std::ofstream(p) << "sick:\n  file: " << (kConfig / "sick.yaml").string() << "\nbase:\n  file: "
                     << (kConfig / "base.yaml").string() << "\n" << own_sections();
  }
  std::string error;
  EXPECT_FALSE(load_robot_config(p, error));
  EXPECT_EQ(error, p.string() + ": link: section missing");
}

TEST_F(RobotYaml, TheSectionsMustAgree) {
  EXPECT_EQ(load("", "  control:\n    loop_rate_hz: 40\n", "", ""),
            "base.control.loop_rate_hz: must be 50 Hz, the schedule's base-control rate, got 40");
  EXPECT_EQ(load("", "", "  limits:\n    motion_timeout_s: 2.0\n", ""),
            "base.control.command_timeout_s: must equal link limits.motion_timeout_s (2 s): both are the motion "
            "watchdog, got 1");
  EXPECT_EQ(load("", "  follower:\n    cruise_speed_mps: 0.55\n", "", ""),
            "base.follower.cruise_speed_mps: must not exceed link limits.max_speed_m_s (0.5 m/s), got 0.55");
  EXPECT_EQ(load("", "", "  link:\n    server_host: base.local\n", ""),
            "link.link.server_host: must be a numeric IPv4 or IPv6 address (no DNS on the robot), got 'base.local'");
  EXPECT_EQ(load("  server:\n    mode: batch:40\n", "", "", ""), "sick.server.mode: batch:N takes 1..16 scans, got 40");
}

TEST_F(RobotYaml, SectionsMayBeInlineOrMissingFiles) {
  const fs::path p = dir_ / "robot.yaml";
  {
    std::ofstream(p) << "sick:\n  sick:\n    device: /dev/ttyS0\nbase:\n  file: nowhere.yaml\nlink: {}\n";
  }
  std::string error;
  EXPECT_FALSE(load_robot_config(p, error));
  EXPECT_NE(error.find("base.file: cannot read " + (dir_ / "nowhere.yaml").string()), std::string::npos) << error;
  {
    std::ofstream(p) << "sick: [1, 2]\n";
  }
  EXPECT_FALSE(load_robot_config(p, error));
  EXPECT_NE(error.find("sick: must be a mapping"), std::string::npos) << error;
  EXPECT_FALSE(load_robot_config(dir_ / "absent.yaml", error));
  EXPECT_NE(error.find("absent.yaml"), std::string::npos);
}

}  // namespace
}  // namespace nbvscout::app
