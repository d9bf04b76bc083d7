// The composer (yaml_config/compose.hpp): file: plus overrides, nested and
// relative includes, key-path fragments, scalar includes, and its errors.
#include "yaml_config/compose.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <string>

namespace nbvscout::yaml_config {
namespace {

namespace fs = std::filesystem;

class Compose : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("nbv-compose-" + std::to_string(::getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  void write(const std::string& name, const std::string& text) {
    fs::create_directories((dir_ / name).parent_path());
    std::ofstream(dir_ / name) << text;
  }
  std::optional<YAML::Node> load(const std::string& name) { return load_composed(dir_ / name, error_); }

  fs::path dir_;
  std::string error_;
};

TEST_F(Compose, AFileMergedWithItsOverridesKeyByKey) {
  write("base.yaml", "can:\n  backend: socketcan\n  interface: can0\nlimits:\n  v: 1.0\n");
  write("top.yaml", "base:\n  file: base.yaml\n  can:\n    backend: virtual\n");
  const auto n = load("top.yaml");
  ASSERT_TRUE(n) << error_;
  EXPECT_EQ((*n)["base"]["can"]["backend"].as<std::string>(), "virtual");
  EXPECT_EQ((*n)["base"]["can"]["interface"].as<std::string>(), "can0");
  EXPECT_DOUBLE_EQ((*n)["base"]["limits"]["v"].as<double>(), 1.0);
  EXPECT_FALSE((*n)["base"]["file"]);
}

TEST_F(Compose, NestedIncludesAreRelativeToTheFileThatNamesThem) {
  write("sub/sensing.yaml", "max_range_m: 8.0\nmax_incidence_rad: 1.4\n");
  write("sub/layout.yaml", "sensing:\n  file: sensing.yaml\nmerge:\n  k: 1\n");
  write("top.yaml", "layout:\n  file: sub/layout.yaml\n  sensing:\n    max_range_m: 5.0\n");
  const auto n = load("top.yaml");
  ASSERT_TRUE(n) << error_;
  EXPECT_DOUBLE_EQ((*n)["layout"]["sensing"]["max_range_m"].as<double>(), 5.0);  // the outer override wins
  EXPECT_DOUBLE_EQ((*n)["layout"]["sensing"]["max_incidence_rad"].as<double>(), 1.4);
  EXPECT_EQ((*n)["layout"]["merge"]["k"].as<int>(), 1);
}

TEST_F(Compose, AFragmentTakesOneKeyPathAndMayBeAScalar) {
  write("geometry.yaml", "radius_m: 0.25\nsensor_mount:\n  x_m: 0.1\n  y_m: 0.0\n");
  write("top.yaml",
        "path:\n  robot_radius_m:\n    file: geometry.yaml#radius_m\nmount:\n  file: geometry.yaml#sensor_mount\n"
        "  y_m: 0.2\n");
  const auto n = load("top.yaml");
  ASSERT_TRUE(n) << error_;
  EXPECT_DOUBLE_EQ((*n)["path"]["robot_radius_m"].as<double>(), 0.25);
  EXPECT_DOUBLE_EQ((*n)["mount"]["x_m"].as<double>(), 0.1);
  EXPECT_DOUBLE_EQ((*n)["mount"]["y_m"].as<double>(), 0.2);
}

TEST_F(Compose, ATopLevelFileComposesTheWholeFile) {
  write("world.yaml", "laser:\n  seed: 1\nmap:\n  cell: 0.5\n");
  write("sim.yaml", "file: world.yaml\nlaser:\n  seed: 2\ndrives:\n  n: 1\n");
  const auto n = load("sim.yaml");
  ASSERT_TRUE(n) << error_;
  EXPECT_EQ((*n)["laser"]["seed"].as<int>(), 2);
  EXPECT_DOUBLE_EQ((*n)["map"]["cell"].as<double>(), 0.5);
  EXPECT_EQ((*n)["drives"]["n"].as<int>(), 1);
}

TEST_F(Compose, ErrorsNameTheFileAndTheKeyPath) {
  write("top.yaml", "base:\n  file: missing.yaml\n");
  EXPECT_FALSE(load("top.yaml"));
  EXPECT_EQ(error_.rfind((dir_ / "top.yaml").string() + ": base.file: cannot read " +
                             (dir_ / "missing.yaml").string(),
                         0),
            0U)
      << error_;
  write("g.yaml", "radius_m: 0.25\n");
  write("frag.yaml", "robot:\n  r:\n    file: g.yaml#radius\n");
  EXPECT_FALSE(load("frag.yaml"));
  EXPECT_NE(error_.find("robot.r.file: " + (dir_ / "g.yaml").string() + " has no key radius"), std::string::npos)
      << error_;
  write("scalar.yaml", "robot:\n  file: g.yaml#radius_m\n  extra: 1\n");
  EXPECT_FALSE(load("scalar.yaml"));
  EXPECT_NE(error_.find("robot.file: " + (dir_ / "g.yaml").string() + "#radius_m is not a mapping"),
            std::string::npos)
      << error_;
  write("inner.yaml", "a:\n  file: nowhere.yaml\n");
  write("outer.yaml", "s:\n  file: inner.yaml\n");
  EXPECT_FALSE(load("outer.yaml"));
  EXPECT_NE(error_.find(": s (" + (dir_ / "inner.yaml").string() + "): a.file: cannot read"), std::string::npos)
      << error_;
  EXPECT_FALSE(load("absent.yaml"));
  EXPECT_NE(error_.find("cannot read"), std::string::npos) << error_;
}

TEST_F(Compose, ACycleIsAnErrorNotAHang) {
  write("a.yaml", "x:\n  file: b.yaml\n");
  write("b.yaml", "y:\n  file: a.yaml\n");
  EXPECT_FALSE(load("a.yaml"));
  EXPECT_NE(error_.find("nest deeper than"), std::string::npos) << error_;
}

TEST_F(Compose, ASectionNamesItsFile) {
  write("base.yaml", "can:\n  backend: socketcan\n");
  const YAML::Node root = YAML::Load("base:\n  file: base.yaml\n  can:\n    backend: virtual\nlink:\n  a: 1\n");
  Section s;
  ASSERT_TRUE(compose_section(root, "base", dir_, s, error_)) << error_;
  EXPECT_EQ(s.where, "base (" + (dir_ / "base.yaml").string() + ")");
  EXPECT_EQ(s.node["can"]["backend"].as<std::string>(), "virtual");
  ASSERT_TRUE(compose_section(root, "link", dir_, s, error_)) << error_;
  EXPECT_EQ(s.where, "link");
  EXPECT_FALSE(compose_section(root, "sick", dir_, s, error_));
  EXPECT_EQ(error_, "sick: section missing");
}

// Provenance: each leaf is attributed to the file its value came from; an
// override beside file: wins and is attributed to the file holding it.
TEST_F(Compose, EveryLeafNamesTheFileItCameFrom) {
  write("sub/sensing.yaml", "max_range_m: 8.0\nmax_incidence_rad: 1.4\n");
  write("sub/layout.yaml", "sensing:\n  file: sensing.yaml\nmerge:\n  k: 1\n  list: [1, 2]\n");
  write("geometry.yaml", "radius_m: 0.25\nsensor_mount:\n  x_m: 0.1\n  y_m: 0.0\n");
  write("top.yaml",
        "layout:\n  file: sub/layout.yaml\n  sensing:\n    max_range_m: 5.0\n  merge: 3\n"
        "robot_radius_m:\n  file: geometry.yaml#radius_m\nmount:\n  file: geometry.yaml#sensor_mount\n  y_m: 0.2\n"
        "own: 1\n");
  Origins o;
  ASSERT_TRUE(load_composed(dir_ / "top.yaml", error_, &o)) << error_;
  const std::string top = (dir_ / "top.yaml").string();
  const Origins expected{
      {"layout.sensing.max_range_m", top},                                      // the override beside file:
      {"layout.sensing.max_incidence_rad", (dir_ / "sub/sensing.yaml").string()},  // a nested include
      {"layout.merge", top},                       // a scalar override replaces the included mapping
      {"robot_radius_m", (dir_ / "geometry.yaml").string()},  // FILE#key, a scalar
      {"mount.x_m", (dir_ / "geometry.yaml").string()},
      {"mount.y_m", top},
      {"own", top},
  };
  EXPECT_EQ(o, expected);
}

TEST_F(Compose, ASectionsOriginsAreRelativeToIt) {
  write("base.yaml", "can:\n  backend: socketcan\n  interface: can0\n");
  const YAML::Node root = YAML::Load("base:\n  file: base.yaml\n  can:\n    backend: virtual\nlink:\n  a: 1\n");
  Section s;
  ASSERT_TRUE(compose_section(root, "base", dir_, s, error_, "robot.yaml")) << error_;
  EXPECT_EQ(s.origins, (Origins{{"can.backend", "robot.yaml"}, {"can.interface", (dir_ / "base.yaml").string()}}));
  ASSERT_TRUE(compose_section(root, "link", dir_, s, error_, "robot.yaml")) << error_;
  EXPECT_EQ(s.origins, (Origins{{"a", "robot.yaml"}}));
  EXPECT_EQ(origins_under(Origins{{"a.b", "x"}, {"ab", "y"}, {"a", "z"}}, "a"), (Origins{{"b", "x"}, {"", "z"}}));
}

TEST(UnknownKey, NamesTheFirstUnknownKey) {
  EXPECT_EQ(unknown_key(YAML::Load("a: 1\nb: 2\n"), "s", {"a", "b"}), "");
  EXPECT_EQ(unknown_key(YAML::Load("a: 1\nc: 2\n"), "s", {"a", "b"}), "s.c: unknown key");
  EXPECT_EQ(unknown_key(YAML::Load("[1]"), "s", {"a"}), "s: must be a mapping");
}

}  // namespace
}  // namespace nbvscout::yaml_config
