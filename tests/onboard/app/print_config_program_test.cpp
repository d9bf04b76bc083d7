// nbvscout-onboard --print-config: the real program on config/robot.yaml
// prints every effective value with its unit and the file it came from,
// and exits 0 without opening a device (the serial port it names does not
// exist); a bad configuration is the usual one-line error and exit 2.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "tests/support/run_command.hpp"
#include "tests/support/temp_dir.hpp"

namespace nbvscout {
namespace {

namespace fs = std::filesystem;

const fs::path kConfig = fs::path(NBVSCOUT_SOURCE_DIR) / "config";

using test_support::run_command;

class OnboardProgramPrintConfig : public ::testing::Test {
 protected:
  journal_test::TempDir temp_;
  const fs::path dir_ = temp_.path();
};

TEST_F(OnboardProgramPrintConfig, PrintsEveryValueWithItsUnitAndFile) {
  std::string out;
  ASSERT_EQ(run_command(std::string(NBVSCOUT_ONBOARD) + " --config " + (kConfig / "robot.yaml").string() + " --print-config",
                out),
            0)
      << out;
  const std::string robot = (kConfig / "robot.yaml").string();
  const std::string sensing = (kConfig / "sensing.yaml").string();
  const std::string base = (kConfig / "base.yaml").string();
  EXPECT_NE(out.find("sensing.max_incidence_rad = 1.0471975511965976 rad   (" + sensing + ")"), std::string::npos)
      << out;
  EXPECT_NE(out.find("sensing.max_range_m = 8 m   (" + sensing + ")"), std::string::npos) << out;
  EXPECT_NE(out.find("base.kinematics.wheel_radius_m = 0.1 m   (" + base + ")   # wheel radius\n"), std::string::npos)
      << out;
  // The override beside base's file: is robot.yaml's.
  EXPECT_NE(out.find("base.control.command_timeout_s = 1 s   (" + robot + ")"), std::string::npos) << out;
  EXPECT_NE(out.find("runtime.tick_period_s = 0.005 s   (" + robot + ")"), std::string::npos) << out;
  EXPECT_NE(out.find("link.limits.motion_timeout_s = 1 s   (" + (kConfig / "link.yaml").string() + ")"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("sick.sick.probe_bauds = [9600, 500000, 38400] baud"), std::string::npos) << out;
  // One line per value, each naming a file; every section is there.
  std::size_t lines = 0;
  for (std::size_t at = 0, end; (end = out.find('\n', at)) != std::string::npos; at = end + 1, ++lines) {
    EXPECT_NE(out.substr(at, end - at).find(" = "), std::string::npos) << out.substr(at, end - at);
    EXPECT_NE(out.substr(at, end - at).find("   ("), std::string::npos) << out.substr(at, end - at);
  }
  EXPECT_GT(lines, 80U);
  for (const char* section : {"\nsick.", "\nbase.", "\nlink.", "\nsensing.", "\nruntime."}) {
    EXPECT_NE(out.find(section), std::string::npos) << section;
  }
}

TEST_F(OnboardProgramPrintConfig, OpensNoDeviceAndABadConfigExits2) {
  const fs::path robot = dir_ / "robot.yaml";
  const std::string tty = (dir_ / "no-such-tty").string();
  std::ofstream(robot) << "file: " << (kConfig / "robot.yaml").string() << "\nsick:\n  sick:\n    device: " << tty
                       << "\nlink:\n  link:\n    key_file: " << (dir_ / "no-such.key").string() << "\n";
  std::string out;
  ASSERT_EQ(run_command(std::string(NBVSCOUT_ONBOARD) + " --config " + robot.string() + " --print-config", out), 0) << out;
  EXPECT_NE(out.find("sick.sick.device = " + tty + "   (" + robot.string() + ")"), std::string::npos) << out;
  EXPECT_NE(out.find("sick.sick.baud = 500000 baud   (" + (kConfig / "sick.yaml").string() + ")"), std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(tty));
  std::ofstream(robot) << "file: " << (kConfig / "robot.yaml").string() << "\nruntime:\n  view_settle_s: 9\n";
  EXPECT_EQ(run_command(std::string(NBVSCOUT_ONBOARD) + " --config " + robot.string() + " --print-config", out), 2);
  EXPECT_EQ(out, "nbvscout-onboard: " + robot.string() + ": runtime.view_settle_s: must be in [0, 5] s, got 9\n");
}

}  // namespace
}  // namespace nbvscout
