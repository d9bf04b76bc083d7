// `nbvscout fit` run as a user runs it: on a small gzip log made here, with
// one malformed line, checked through its JSON-lines output.
#include <gtest/gtest.h>
#include <zlib.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>

namespace {

struct CliRun {
  int status = -1;
  std::string output;
};

CliRun run_cli(const std::string& args) {
  CliRun r;
  const std::string cmd = std::string(NBVSCOUT_CLI) + " " + args + " 2>&1";
  FILE* pipe = popen(cmd.c_str(), "r");
  if (pipe == nullptr) return r;
  std::array<char, 4096> buf{};
  while (std::fgets(buf.data(), buf.size(), pipe) != nullptr) r.output += buf.data();
  const int status = pclose(pipe);
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

// A scan of a wall 3 m ahead (x = 3), 181 beams; beams beyond 30 m have no return.
std::string wall_scan_line(double stamp) {
  std::ostringstream line;
  line << "FLASER 181";
  for (int i = 0; i < 181; ++i) {
    const double b = -std::numbers::pi / 2 + i * std::numbers::pi / 180.0;
    const double r = std::cos(b) > 0.1 ? 3.0 / std::cos(b) : 81.83;
    line << " " << (r > 30.0 ? 81.83 : r);
  }
  line << " 0 0 0 0 0 0 " << stamp << " host " << stamp << "\n";
  return line.str();
}

class FitCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("nbvscout_fit_cmd_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir_);
    log_ = dir_ / "wall.log.gz";
    const std::string text = wall_scan_line(1.0) + "FLASER 181 1 2 3\n" + wall_scan_line(2.0);
    gzFile f = gzopen(log_.c_str(), "wb");
    ASSERT_NE(f, nullptr);
    gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
    gzclose(f);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
  std::filesystem::path log_;
};

TEST_F(FitCommand, WritesOneJsonObjectPerScanAndNamesTheBadLine) {
  const auto out = dir_ / "fit.jsonl";
  const CliRun r = run_cli("fit --carmen " + log_.string() + " --epsilon 0.025 --out " + out.string());
  EXPECT_EQ(r.status, 3) << "a bad line must make the exit status non-zero\n" << r.output;
  EXPECT_NE(r.output.find("wall.log.gz:2:"), std::string::npos) << r.output;
  std::ifstream in(out);
  std::string line;
  int scans = 0;
  while (std::getline(in, line)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j.at("scan").get<int>(), scans);
    const auto& points = j.at("points");
    ASSERT_EQ(points.size(), 181U);
    EXPECT_TRUE(points[0].is_null()) << "beam 0 looks along the wall: no return";
    ASSERT_TRUE(points[90].is_array());
    EXPECT_NEAR(points[90][0].get<double>(), 3.0, 1e-4);
    EXPECT_NEAR(points[90][1].get<double>(), 0.0, 1e-4);
    const auto& polylines = j.at("polylines");
    ASSERT_EQ(polylines.size(), 1U);
    EXPECT_LT(polylines[0].at("first").get<int>(), 90);
    EXPECT_GT(polylines[0].at("last").get<int>(), 90);
    const auto& v = polylines[0].at("vertices");
    ASSERT_EQ(v.size(), 2U) << "a straight wall is one segment";
    EXPECT_NEAR(v[0][0].get<double>(), 3.0, 1e-3);
    EXPECT_NEAR(v[1][0].get<double>(), 3.0, 1e-3);
    EXPECT_TRUE(j.at("discarded").is_array());
    ++scans;
  }
  EXPECT_EQ(scans, 2);
}

TEST_F(FitCommand, HelpStatesTheBearingConvention) {
  const CliRun r = run_cli("fit --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.output.find("-90 deg + i * 180 deg / n"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("centred"), std::string::npos);
}

// The choices of an option are printed as the words a user types (issue 13:
// CLI11's map transformers printed "{centred->\x01,start->\x00} OR {...}").
bool prints_only_words(const std::string& help, std::string& why) {
  for (const char c : help) {
    if (static_cast<unsigned char>(c) < 0x20 && c != '\n') {
      why = "a control character " + std::to_string(static_cast<int>(c));
      return false;
    }
  }
  if (help.find("->") != std::string::npos) {
    why = "a '->' mapping";
    return false;
  }
  return true;
}

TEST_F(FitCommand, HelpListsTheChoicesAsWords) {
  for (const std::string command : {"fit", "layout"}) {
    const CliRun r = run_cli(command + " --help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.output.find("{start,centred}"), std::string::npos) << r.output;
    std::string why;
    EXPECT_TRUE(prints_only_words(r.output, why)) << command << " --help prints " << why << ":\n" << r.output;
  }
  EXPECT_NE(run_cli("layout --help").output.find("{auto,timestamp,order}"), std::string::npos);
  const CliRun bad = run_cli("fit --carmen " + log_.string() + " --out /dev/null --bearing sideways");
  EXPECT_NE(bad.status, 0);
  EXPECT_NE(bad.output.find("{start,centred}"), std::string::npos) << bad.output;
  std::string why;
  EXPECT_TRUE(prints_only_words(bad.output, why)) << "the error prints " << why << ":\n" << bad.output;
}

TEST_F(FitCommand, AScanWhoseCountDisagreesIsDroppedAndCounted) {
  // Declares 5 readings and carries 181: before issue 13 it became a 5-beam scan.
  std::string bad = wall_scan_line(1.5);
  bad.replace(0, 10, "FLASER 5");
  const auto path = dir_ / "miscount.log";
  std::ofstream(path) << wall_scan_line(1.0) << bad << wall_scan_line(2.0);
  const auto out = dir_ / "fit.jsonl";
  const CliRun r = run_cli("fit --carmen " + path.string() + " --out " + out.string());
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("miscount.log:2: FLASER declares 5 readings"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("2 scans fitted"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 scan dropped"), std::string::npos) << r.output;
}

TEST_F(FitCommand, AMiscountedScanDoesNotChangeHowLayoutPairsOdometry) {
  // Scans whose ODOM lines carry their timestamps (as in intel): paired by
  // timestamp. Before issue 13 the miscounted line became a scan stamped
  // with one of its ranges, which no ODOM line has, so the whole log was
  // paired by file order instead.
  std::string bad = wall_scan_line(1.5);
  bad.replace(0, 10, "FLASER 5");
  std::ostringstream text;
  for (int i = 1; i <= 4; ++i) {
    text << "ODOM 0 0 0 0 0 0 " << i << " host " << i << "\n" << wall_scan_line(i);
    if (i == 2) text << bad;
  }
  const auto path = dir_ / "paired.log";
  std::ofstream(path) << text.str();
  const CliRun r = run_cli("layout --carmen " + path.string());
  EXPECT_EQ(r.status, 3) << r.output;
  EXPECT_NE(r.output.find("paired.log:5: FLASER declares 5 readings"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("4 scans (odometry paired by timestamp, 0 without)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("1 scan dropped"), std::string::npos) << r.output;
}

TEST_F(FitCommand, AnEmptyLogIsAnError) {
  const auto empty = dir_ / "empty.log";
  std::ofstream{empty};
  const auto comments = dir_ / "comments.log.gz";
  gzFile f = gzopen(comments.c_str(), "wb");
  ASSERT_NE(f, nullptr);
  const std::string text = "# no scans here\nPARAM robot_use_laser on 1 b21 1\n";
  gzwrite(f, text.data(), static_cast<unsigned>(text.size()));
  gzclose(f);
  for (const auto& log : {empty, comments}) {
    const CliRun r = run_cli("fit --carmen " + log.string() + " --out " + (dir_ / "fit.jsonl").string());
    EXPECT_EQ(r.status, 3) << log << "\n" << r.output;
    EXPECT_NE(r.output.find("no FLASER scans"), std::string::npos) << r.output;
    const CliRun l = run_cli("layout --carmen " + log.string());
    EXPECT_EQ(l.status, 3) << log << "\n" << l.output;
    EXPECT_NE(l.output.find("no FLASER scans"), std::string::npos) << l.output;
  }
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Issue 13: `fit --out` naming the input log overwrote it. Every output
// option of every command that reads files is checked against its inputs,
// by device and inode, so another path, a symlink or a hard link is caught.
TEST_F(FitCommand, AnOutputThatIsAnInputIsRefusedAndTheInputKept) {
  const std::string original = read_all(log_);
  const auto hard = dir_ / "hard.log.gz";
  std::filesystem::create_hard_link(log_, hard);
  const auto soft = dir_ / "soft.log.gz";
  std::filesystem::create_symlink(log_, soft);
  const std::string dotted = (dir_ / "." / log_.filename()).string();
  for (const std::string& out : {log_.string(), hard.string(), soft.string(), dotted}) {
    const CliRun r = run_cli("fit --carmen " + log_.string() + " --out " + out);
    EXPECT_EQ(r.status, 2) << out << "\n" << r.output;
    EXPECT_NE(r.output.find("--out is the same file as --carmen"), std::string::npos) << r.output;
    EXPECT_EQ(read_all(log_), original) << "the log must be left as it was";
  }
  for (const std::string option : {"--out", "--svg", "--trajectory", "--groundtruth", "--steps"}) {
    const CliRun r = run_cli("layout --carmen " + log_.string() + " " + option + " " + hard.string());
    EXPECT_EQ(r.status, 2) << option << "\n" << r.output;
    EXPECT_NE(r.output.find(option + " is the same file as --carmen"), std::string::npos) << r.output;
    EXPECT_EQ(read_all(log_), original) << "layout " << option << " must leave the log as it was";
  }
  const auto config = dir_ / "layout.yaml";
  std::filesystem::copy_file(NBVSCOUT_SOURCE_DIR "/config/layout.yaml", config);
  for (const char* named : {"sensing.yaml", "robot_geometry.yaml"}) {  // the files layout.yaml names
    std::filesystem::copy_file(std::filesystem::path(NBVSCOUT_SOURCE_DIR "/config") / named, dir_ / named);
  }
  const std::string config_text = read_all(config);
  const CliRun c = run_cli("layout --carmen " + log_.string() + " --config " + config.string() + " --svg " +
                           config.string());
  EXPECT_EQ(c.status, 2) << c.output;
  EXPECT_NE(c.output.find("--svg is the same file as --config"), std::string::npos) << c.output;
  EXPECT_EQ(read_all(config), config_text);
}

TEST_F(FitCommand, RejectsOutOfRangeEpsilonAndMissingFile) {
  EXPECT_NE(run_cli("fit --carmen " + log_.string() + " --epsilon 5 --out /dev/null").status, 0);
  const CliRun missing = run_cli("fit --carmen /nonexistent.log.gz --out /dev/null");
  EXPECT_NE(missing.status, 0);
  EXPECT_NE(missing.output.find("nonexistent"), std::string::npos);
}

}  // namespace
