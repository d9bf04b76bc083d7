// nbvscout-nbv --print-config: the real program on config/offboard.yaml
// prints every effective value with its unit and the file it came from
// (sensing.yaml through layout.yaml, an override beside planner's file:,
// a command-line override), and exits 0 without opening the link's socket,
// the journal or the output directory; a bad configuration exits 2.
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

class NbvProgramPrintConfig : public ::testing::Test {
 protected:
  journal_test::TempDir temp_;
  const fs::path dir_ = temp_.path();
};

TEST_F(NbvProgramPrintConfig, PrintsEveryValueWithItsUnitAndFileAndOpensNothing) {
  const fs::path journal = dir_ / "j.journal";
  const fs::path out_dir = dir_ / "out";
  std::string out;
  ASSERT_EQ(run_command(std::string(NBVSCOUT_NBV) + " --config " + (kConfig / "offboard.yaml").string() +
                    " --print-config --max-views 7 --journal " + journal.string() + " --out " + out_dir.string(),
                out),
            0)
      << out;
  const std::string offboard = (kConfig / "offboard.yaml").string();
  const std::string sensing = (kConfig / "sensing.yaml").string();
  EXPECT_NE(out.find("layout.sensing.max_incidence_rad = 1.0471975511965976 rad   (" + sensing + ")"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("planner.sensing.max_range_m = 8 m   (" + sensing + ")"), std::string::npos) << out;
  EXPECT_NE(out.find("planner.path.clearance_m = 0.1 m   (" + (kConfig / "planner.yaml").string() + ")"), std::string::npos)
      << out;
  EXPECT_NE(out.find("planner.strategy = nbv   (" + (kConfig / "planner.yaml").string() + ")"), std::string::npos) << out;
  EXPECT_NE(out.find("planner.path.robot_radius_m = 0.25 m   (" + (kConfig / "robot_geometry.yaml").string() + ")"),
            std::string::npos)
      << out;
  EXPECT_NE(out.find("link.link.listen_host = 127.0.0.1   (" + offboard + ")"), std::string::npos) << out;
  EXPECT_NE(out.find("link.link.server_port = 47800   (" + (kConfig / "link.yaml").string() + ")"), std::string::npos)
      << out;
  EXPECT_NE(out.find("explorer.max_views = 7   (--max-views)"), std::string::npos) << out;
  EXPECT_NE(out.find("journal.path = " + journal.string() + "   (--journal)"), std::string::npos) << out;
  EXPECT_NE(out.find("monitor.port = 8080   (" + offboard + ")"), std::string::npos) << out;
  EXPECT_NE(out.find("layout.alignment.samples = 40   ("), std::string::npos) << out;
  std::size_t lines = 0;
  for (std::size_t at = 0, end; (end = out.find('\n', at)) != std::string::npos; at = end + 1, ++lines) {
    EXPECT_NE(out.substr(at, end - at).find("   ("), std::string::npos) << out.substr(at, end - at);
  }
  EXPECT_GT(lines, 100U);
  // Nothing was opened: no journal, no output directory.
  EXPECT_FALSE(fs::exists(journal));
  EXPECT_FALSE(fs::exists(out_dir));
}

TEST_F(NbvProgramPrintConfig, ABadConfigIsTheUsualErrorAndExit2) {
  const fs::path bad = dir_ / "offboard.yaml";
  std::ofstream(bad) << "file_missing: 1\n";
  std::string out;
  EXPECT_EQ(run_command(std::string(NBVSCOUT_NBV) + " --config " + bad.string() + " --print-config", out), 2) << out;
  EXPECT_NE(out.find(bad.string() + ": file_missing: unknown key"), std::string::npos) << out;
}

}  // namespace
}  // namespace nbvscout
