// nbvscout-sim --print-config: the real program on config/sim.yaml prints
// every effective value with its unit and the file it came from
// (sensing.yaml through world.yaml, base.yaml#kinematics, sim.yaml's own),
// and exits 0 without a map and without making its pty link.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <string>

#include "tests/support/run_command.hpp"

namespace nbvscout {
namespace {

namespace fs = std::filesystem;

const fs::path kConfig = fs::path(NBVSCOUT_SOURCE_DIR) / "config";

using test_support::run_command;

TEST(SimProgramPrintConfig, PrintsEveryValueWithItsUnitAndFileAndOpensNothing) {
  const fs::path link = fs::temp_directory_path() / ("nbv-print-sim-" + std::to_string(::getpid()) + "-lms");
  std::string out;
  ASSERT_EQ(run_command(std::string(NBVSCOUT_SIM) + " --config " + (kConfig / "sim.yaml").string() + " --link " +
                    link.string() + " --print-config",
                out),
            0)
      << out;
  EXPECT_NE(out.find("laser.max_incidence_rad = 1.0471975511965976 rad   (" + (kConfig / "sensing.yaml").string() +
                     ")"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("kinematics.wheel_radius_m = 0.1 m   (" + (kConfig / "base.yaml").string() + ")"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("laser.seed = 1   (" + (kConfig / "world.yaml").string() + ")"), std::string::npos) << out;
  EXPECT_NE(out.find("lms.power_on_baud = 9600 baud   (" + (kConfig / "sim.yaml").string() + ")"), std::string::npos)
      << out;
  EXPECT_FALSE(fs::exists(fs::symlink_status(link))) << "no pty link was made";
  // A bad configuration: the usual error, exit 2.
  EXPECT_EQ(run_command(std::string(NBVSCOUT_SIM) + " --config " + (kConfig / "robot.yaml").string() + " --print-config", out),
            2);
  EXPECT_NE(out.find("robot.yaml: "), std::string::npos) << out;
}

}  // namespace
}  // namespace nbvscout
