// Hostile inputs to the programs, run as separate processes the way a user
// runs them (issue 13): floor plans that would exhaust memory or crash
// (nbvscout-bench-explore and nbvscout-sim, under a 1 GiB address-space limit so a
// regression fails fast), and --link paths that are the user's own files
// (nbvscout-sim and nbvscout-lms-emulator must refuse them and leave them
// alone). No input may end a program by a signal; each gets its documented
// exit status and a message that says what is wrong.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include "tests/sim/hil/program_run.hpp"

namespace nbvscout::test {
namespace {

namespace fs = std::filesystem;
constexpr std::uint64_t kAddressSpace = std::uint64_t{1} << 30;
const std::string kSource = NBVSCOUT_SOURCE_DIR;

class TempDir {
 public:
  TempDir() {
    std::string templ = (fs::temp_directory_path() / "nbvscout-inputs-XXXXXX").string();
    path_ = ::mkdtemp(templ.data());
  }
  ~TempDir() { fs::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] std::string operator/(const std::string& name) const { return (path_ / name).string(); }

 private:
  fs::path path_;
};

void write_file(const std::string& path, const std::string& data) {
  std::ofstream out(path, std::ios::binary);
  out << data;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::string ros_yaml(const std::string& image, const std::string& resolution = "0.05") {
  return "image: " + image + "\nresolution: " + resolution +
         "\norigin: [-0.5, -0.5, 0.0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.196\n";
}

// One bad floor plan and the words its message must contain.
struct BadMap {
  std::string name;
  std::string map;
  std::string says;
};

std::vector<BadMap> bad_maps(const TempDir& dir) {
  std::vector<BadMap> maps;
  // 40 bytes whose header claims 10^10 pixels (the issue's case) ...
  std::string huge = "P5\n100000 100000\n255\n";
  huge.resize(40, '\0');
  write_file(dir / "huge.pgm", huge);
  write_file(dir / "huge.yaml", ros_yaml("huge.pgm"));
  maps.push_back({"a PGM header of 100000 x 100000 in 40 bytes", dir / "huge.yaml", "1..65535"});
  // ... and one within 1..65535 a side whose raster the file cannot hold.
  std::string wide = "P5\n60000 60000\n255\n";
  wide.resize(40, '\0');
  write_file(dir / "wide.pgm", wide);
  write_file(dir / "wide.yaml", ros_yaml("wide.pgm"));
  maps.push_back({"a PGM header of 60000 x 60000 in 40 bytes", dir / "wide.yaml", "truncated"});
  fs::create_directory(dir / "folder");
  write_file(dir / "folder.yaml", ros_yaml("folder"));
  maps.push_back({"image: naming a directory", dir / "folder.yaml", "not a regular file"});
  write_file(dir / "far.json", R"({"verts": [[0, 0], [1e308, 0], [1e308, 1e308], [0, 1e308]]})");
  maps.push_back({"HouseExpo vertices of 1e308", dir / "far.json", "cells"});
  fs::copy_file(kSource + "/sim/world/maps/two_rooms.pgm", dir / "rooms.pgm");
  write_file(dir / "coarse.yaml", ros_yaml("rooms.pgm", "1e30"));
  maps.push_back({"a resolution of 1e30 m per pixel", dir / "coarse.yaml", "resolution"});
  return maps;
}

void expect_clear_failure(const ProgramRun& run, int status, const BadMap& map) {
  EXPECT_EQ(run.signal, 0) << map.name << ": the program must not abort\n" << run.describe();
  EXPECT_EQ(run.exit_status, status) << map.name << "\n" << run.describe();
  EXPECT_NE(run.output.find(map.says), std::string::npos) << map.name << ": the message must say '" << map.says
                                                           << "'\n" << run.describe();
  EXPECT_NE(run.output.find(map.map.substr(map.map.rfind('/') + 1, 4)), std::string::npos)
      << map.name << ": the message must name the file\n" << run.describe();
}

TEST(ProgramInputs, BenchExploreRefusesHostileMapsWithStatus1) {
  TempDir dir;
  for (const BadMap& map : bad_maps(dir)) {
    const ProgramRun run = run_program({NBVSCOUT_BENCH_EXPLORE, "--map", map.map, "--max-views", "1"},
                                       dir / "out.txt", kAddressSpace);
    expect_clear_failure(run, 1, map);
  }
}

TEST(ProgramInputs, BenchExploreRefusesOutputsThatAreInputs) {
  TempDir dir;
  const std::string map = dir / "two_rooms.yaml";
  fs::copy_file(kSource + "/sim/world/maps/two_rooms.yaml", map);
  fs::copy_file(kSource + "/sim/world/maps/two_rooms.pgm", dir / "two_rooms.pgm");
  const std::uintmax_t size = fs::file_size(map);
  for (const std::string option : {"--out", "--svg"}) {
    const ProgramRun run =
        run_program({NBVSCOUT_BENCH_EXPLORE, "--map", map, "--max-views", "1", option, map}, dir / "out.txt");
    EXPECT_EQ(run.exit_status, 2) << option << "\n" << run.describe();
    EXPECT_NE(run.output.find(option + " is the same file as --map"), std::string::npos) << run.describe();
    EXPECT_EQ(fs::file_size(map), size);
  }
}

std::vector<std::string> sim_args(const std::string& map, const std::string& link, const std::string& start,
                                  const std::string& duration = "0.1") {
  return {NBVSCOUT_SIM, "--map", map, "--start", start, "--config", kSource + "/config/sim.yaml", "--link", link,
          "--backend", "virtual", "--interface", "inputs-" + std::to_string(::getpid()), "--duration", duration};
}

TEST(ProgramInputs, SimRefusesHostileMapsWithStatus2) {
  TempDir dir;
  for (const BadMap& map : bad_maps(dir)) {
    const ProgramRun run = run_program(sim_args(map.map, dir / "lms", "1,1,0"), dir / "out.txt", kAddressSpace);
    expect_clear_failure(run, 2, map);
  }
}

// The --link targets the programs must not replace, with what the message says.
struct UserPath {
  std::string name;
  std::string says;
};

// Makes `path` one of the things a user may have there; returns its description.
UserPath make_user_path(int kind, const std::string& path, const std::string& elsewhere) {
  switch (kind) {
    case 0:
      write_file(path, "x\n");
      return {"a regular file", "regular file"};
    case 1:
      fs::create_directory(path);
      return {"a directory", "directory"};
    default:
      write_file(elsewhere, "x\n");
      fs::create_symlink(elsewhere, path);
      return {"a symlink to a user's file", "symlink to " + elsewhere};
  }
}

void expect_untouched(int kind, const std::string& path, const std::string& elsewhere) {
  if (kind == 0) {
    EXPECT_EQ(read_file(path), "x\n") << path << " must be left as it was";
  } else if (kind == 1) {
    EXPECT_TRUE(fs::is_directory(path));
  } else {
    EXPECT_TRUE(fs::is_symlink(path)) << path << " must be left as it was";
    EXPECT_EQ(read_file(elsewhere), "x\n");
  }
}

const std::vector<std::string> kEmulatorRoom{"--room", "6x4", "--pose", "2,1.5,0.3"};

std::vector<std::string> emulator_args(const std::string& link, const std::string& duration) {
  std::vector<std::string> a{NBVSCOUT_LMS_EMULATOR};
  a.insert(a.end(), kEmulatorRoom.begin(), kEmulatorRoom.end());
  a.insert(a.end(), {"--link", link, "--duration", duration});
  return a;
}

TEST(ProgramInputs, LinkPathThatIsNotAnEarlierRunsPtyLinkIsRefused) {
  const std::string map = kSource + "/sim/world/maps/two_rooms.yaml";
  for (int kind = 0; kind < 3; ++kind) {
    for (const bool emulator : {false, true}) {
      TempDir dir;
      const std::string f = dir / "f";
      const std::string elsewhere = dir / "mine.txt";
      const UserPath what = make_user_path(kind, f, elsewhere);
      const ProgramRun run = run_program(emulator ? emulator_args(f, "1") : sim_args(map, f, "1.5,1.75,0", "1"),
                                         dir / "out.txt");
      const std::string who = std::string(emulator ? "nbvscout-lms-emulator" : "nbvscout-sim") + " --link at " +
                              what.name;
      EXPECT_EQ(run.exit_status, 2) << who << "\n" << run.describe();
      EXPECT_NE(run.output.find("refusing to replace " + f), std::string::npos) << who << "\n" << run.describe();
      EXPECT_NE(run.output.find(what.says), std::string::npos) << who << "\n" << run.describe();
      expect_untouched(kind, f, elsewhere);
    }
  }
}

TEST(ProgramInputs, TheLinksTemporaryNameIsNotDeletedEither) {
  for (const bool emulator : {false, true}) {
    TempDir dir;
    const std::string f = dir / "f";
    write_file(f + ".tmp", "x\n");
    const ProgramRun run = run_program(
        emulator ? emulator_args(f, "1") : sim_args(kSource + "/sim/world/maps/two_rooms.yaml", f, "1.5,1.75,0", "1"),
        dir / "out.txt");
    EXPECT_EQ(run.exit_status, 2) << run.describe();
    EXPECT_NE(run.output.find("refusing to replace " + f + ".tmp"), std::string::npos) << run.describe();
    EXPECT_EQ(read_file(f + ".tmp"), "x\n");
  }
}

bool wait_for_symlink(const std::string& path, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (std::chrono::steady_clock::now() < deadline) {
    std::error_code ec;
    if (fs::is_symlink(path, ec)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST(ProgramInputs, AnEarlierRunsPtyLinkIsReplacedAndRemovedAtExit) {
  for (const bool emulator : {false, true}) {
    TempDir dir;
    const std::string f = dir / "lms";
    fs::create_symlink("/dev/pts/999999", f);  // what a killed earlier run leaves
    ProgramRun run;
    ASSERT_TRUE(run.start(emulator ? emulator_args(f, "0.5")
                                   : sim_args(kSource + "/sim/world/maps/two_rooms.yaml", f, "1.5,1.75,0", "0.5"),
                          dir / "out.txt"));
    ASSERT_TRUE(run.wait(30.0)) << run.describe();
    EXPECT_EQ(run.exit_status, 0) << run.describe();
    std::error_code ec;
    EXPECT_FALSE(fs::exists(fs::symlink_status(f, ec))) << "the program's own link is removed at exit";
  }
}

TEST(ProgramInputs, ALinkReplacedByTheUserDuringTheRunIsLeftAtExit) {
  for (const bool emulator : {false, true}) {
    TempDir dir;
    const std::string f = dir / "lms";
    ProgramRun run;
    ASSERT_TRUE(run.start(emulator ? emulator_args(f, "2")
                                   : sim_args(kSource + "/sim/world/maps/two_rooms.yaml", f, "1.5,1.75,0", "2"),
                          dir / "out.txt"));
    ASSERT_TRUE(wait_for_symlink(f, 10.0));
    fs::remove(f);
    write_file(f, "x\n");  // the user's file now
    ASSERT_TRUE(run.wait(30.0)) << run.describe();
    EXPECT_EQ(run.exit_status, 0) << run.describe();
    EXPECT_EQ(read_file(f), "x\n") << "only the program's own symlink may be removed at exit";
  }
}

TEST(ProgramInputs, EmulatorHelpListsTheChoicesAsWords) {
  TempDir dir;
  const ProgramRun run = run_program({NBVSCOUT_LMS_EMULATOR, "--help"}, dir / "out.txt");
  EXPECT_EQ(run.exit_status, 0) << run.describe();
  EXPECT_NE(run.output.find("{start,centred}"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("{sensor,recorded}"), std::string::npos) << run.output;
  EXPECT_EQ(run.output.find("->"), std::string::npos) << run.output;
}

}  // namespace
}  // namespace nbvscout::test
