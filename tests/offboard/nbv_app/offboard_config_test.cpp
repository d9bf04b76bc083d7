#include "offboard/nbv_app/offboard_config.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

namespace nbvscout::nbv_app {
namespace {

namespace fs = std::filesystem;

const fs::path kConfig = fs::path(NBVSCOUT_SOURCE_DIR) / "config";

TEST(OffboardConfig, TheShippedFileLoads) {
  std::string error;
  const std::optional<OffboardConfig> c = load_offboard_config(kConfig / "offboard.yaml", error);
  ASSERT_TRUE(c.has_value()) << error;
  EXPECT_EQ(c->link.listen_host, "127.0.0.1");  // the override beside link.file
  EXPECT_EQ(c->link.server_port, 47800);        // from link.yaml
  EXPECT_NEAR(c->layout.layout.sensing.max_range_m, 8.0, 1e-12);
  EXPECT_NEAR(c->layout.layout.sensing.max_incidence_rad, 1.0471975511965976, 1e-15);  // config/sensing.yaml via layout.yaml
  EXPECT_EQ(c->explorer.max_views, 200U);  // planner.yaml's exploration.max_views
  EXPECT_NEAR(c->explorer.resend_period_s, 0.4, 1e-12);
  EXPECT_NEAR(c->explorer.relocalise_window_m, 1.5, 1e-12);
  EXPECT_NEAR(c->explorer.relocalise_min_quality, 0.4, 1e-12);
  EXPECT_EQ(c->explorer.relocalise_attempts, 3U);
  EXPECT_NEAR(c->explorer.path_record_m, 0.2, 1e-12);
  EXPECT_EQ(c->journal_path, fs::path("/tmp/nbvscout-nbv.journal"));
  EXPECT_EQ(c->monitor.port, 8080);
}

class BadConfig : public ::testing::Test {
 protected:
  void SetUp() override {
    char tmpl[] = "/tmp/nbv-config-XXXXXX";
    ASSERT_NE(::mkdtemp(tmpl), nullptr);
    dir_ = tmpl;
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string load(const std::string& extra_explorer, const std::string& tail = "") {
    std::ofstream f(dir_ / "offboard.yaml");
    f << "link:\n  file: " << (kConfig / "link.yaml").string() << "\n"
      << "layout:\n  file: " << (kConfig / "layout.yaml").string() << "\n"
      << "planner:\n  file: " << (kConfig / "planner.yaml").string() << "\n"
      << "explorer:\n" << extra_explorer << "journal:\n  path: j.log\noutput:\n  dir: out\n" << tail;
    f.close();
    std::string error;
    const std::optional<OffboardConfig> c = load_offboard_config(dir_ / "offboard.yaml", error);
    if (c) {
      EXPECT_EQ(c->journal_path, dir_ / "j.log");  // relative to the file
      return "";
    }
    return error;
  }
  fs::path dir_;
};

TEST_F(BadConfig, ErrorsNameTheKey) {
  EXPECT_EQ(load("  resend_period_s: 0.3\n"), "");
  EXPECT_NE(load("  resend_period: 0.3\n").find("explorer.resend_period: unknown key"), std::string::npos);
  EXPECT_NE(load("  resend_period_s: fast\n").find("explorer.resend_period_s"), std::string::npos);
  EXPECT_NE(load("  resend_period_s: -1\n").find("explorer.resend_period_s must be > 0"), std::string::npos);
  EXPECT_NE(load("  relocalise_window_m: 0\n").find("explorer.relocalise_window_m must be in (0, 10]"),
            std::string::npos);
  EXPECT_NE(load("  relocalise_attempts: 0\n").find("explorer.relocalise_attempts must be >= 1"), std::string::npos);
  // planner.yaml's clearance_m is 0.1: waypoints may be passed 0.05 m short, not more.
  EXPECT_EQ(load("  waypoint_pass_m: 0.05\n"), "");
  EXPECT_NE(load("  waypoint_pass_m: 0.15\n").find("explorer.waypoint_pass_m (0.150000 m) must be at most half of planner path.clearance_m (0.050000 m)"),
            std::string::npos);
  EXPECT_NE(load("  sensor_mount:\n    z_m: 1\n").find("explorer.sensor_mount.z_m: unknown key"), std::string::npos);
  EXPECT_NE(load("  goal_timeout_s: 10\n", "extra: 1\n").find("extra: unknown key"), std::string::npos);
  EXPECT_NE(load("  goal_timeout_s: 10\n", "monitor:\n  port: many\n").find("monitor"), std::string::npos);
}

TEST_F(BadConfig, AFileThatIsNotAPathIsAnError) {
  std::ofstream(dir_ / "offboard.yaml") << "link:\n  file: [a, b]\n";
  std::string error;
  EXPECT_NO_THROW(EXPECT_FALSE(load_offboard_config(dir_ / "offboard.yaml", error)));
  EXPECT_NE(error.find("link.file: must be a path"), std::string::npos) << error;
}

// Issue 13: a mistake in an included section file is named with that file,
// as robot_config does ("robot.yaml: base (config/base.yaml): ...").
TEST_F(BadConfig, ErrorsNameTheIncludedFileTheKeySitsIn) {
  const auto copy_with = [&](const char* name, const std::string& from, const std::string& to) {
    std::ifstream in(kConfig / name);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const std::size_t at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
    std::ofstream(dir_ / name) << text;
  };
  const struct {
    const char* name;
    std::string from;
    std::string to;
  } cases[] = {{"planner.yaml", "max_views: 200", "max_views: many"},
               {"layout.yaml", "samples: 40", "samples: many"},
               {"link.yaml", "server_port: 47800", "server_port: 0"}};
  for (const auto& c : cases) {
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    for (const char* name : {"planner.yaml", "layout.yaml", "link.yaml", "sensing.yaml", "robot_geometry.yaml"}) {
      fs::copy_file(kConfig / name, dir_ / name);
    }
    copy_with(c.name, c.from, c.to);
    std::ofstream(dir_ / "offboard.yaml") << "link:\n  file: link.yaml\nlayout:\n  file: layout.yaml\n"
                                          << "planner:\n  file: planner.yaml\njournal:\n  path: j.log\n"
                                          << "output:\n  dir: out\n";
    std::string error;
    EXPECT_FALSE(load_offboard_config(dir_ / "offboard.yaml", error)) << c.name;
    const std::string section = std::string(c.name).substr(0, std::string(c.name).find('.'));
    const std::string expected =
        (dir_ / "offboard.yaml").string() + ": " + section + " (" + (dir_ / c.name).string() + "): ";
    EXPECT_EQ(error.rfind(expected, 0), 0U) << "expected it to start with '" << expected << "', got: " << error;
  }
}

}  // namespace
}  // namespace nbvscout::nbv_app
