// Floor plans from files: PGM (P5, P2, 16-bit) and PNG bitmaps, the ROS
// map_server YAML fields and thresholds (negate, modes, missing fields),
// HouseExpo contours, and the wall tracer on hand-made grids: exact room
// areas, a diagonal wall traced as one straight segment with its true
// normal, a one-cell wall kept. Also: the shipped office map is exactly its
// generator's output and loads with the rooms it promises.
#include <gtest/gtest.h>
#include <png.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>
#include <vector>

#include "sim/world/floor_plan.hpp"
#include "sim/world/houseexpo_map.hpp"
#include "sim/world/image_file.hpp"
#include "sim/world/reachable_area.hpp"
#include "sim/world/ros_map.hpp"
#include "sim/world/simulated_laser.hpp"
#include "sim/world/wall_tracer.hpp"

namespace nbvscout::world {
namespace {

namespace fs = std::filesystem;
constexpr double kPi = std::numbers::pi;

class TempDir {
 public:
  TempDir() {
    std::string templ = (fs::temp_directory_path() / "nbvscout-world-XXXXXX").string();
    path_ = mkdtemp(templ.data());
  }
  ~TempDir() { fs::remove_all(path_); }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] fs::path operator/(const std::string& name) const { return path_ / name; }
  [[nodiscard]] const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

void write_file(const fs::path& path, const std::string& data) {
  std::ofstream out(path, std::ios::binary);
  out << data;
}

std::string yaml(const std::string& image, const std::string& extra = "negate: 0\n") {
  return "image: " + image + "\nresolution: 0.1\norigin: [-1.0, 2.0, 0.0]\n" + extra +
         "occupied_thresh: 0.65\nfree_thresh: 0.196\n";
}

TEST(Images, BinaryTextAndSixteenBitPgm) {
  TempDir dir;
  write_file(dir / "a.pgm", std::string("P5\n# comment\n3 2\n255\n") + std::string("\x00\x80\xff\x10\x20\x30", 6));
  write_file(dir / "b.pgm", "P2\n3 2\n15\n0 15 7\n1 2 3\n");
  write_file(dir / "c.pgm", std::string("P5 2 1 65535\n") + std::string("\xff\xff\x80\x00", 4));
  std::string error;
  const auto a = read_image(dir / "a.pgm", error);
  ASSERT_TRUE(a) << error;
  EXPECT_EQ(a->width, 3);
  EXPECT_EQ(a->height, 2);
  EXPECT_EQ(a->at(1, 0, 0), 0x80);
  EXPECT_EQ(a->at(2, 1, 0), 0x30);
  const auto b = read_image(dir / "b.pgm", error);
  ASSERT_TRUE(b) << error;
  EXPECT_EQ(b->at(1, 0, 0), 255);
  EXPECT_EQ(b->at(2, 0, 0), 119);  // 7 / 15 of 255, rounded
  const auto c = read_image(dir / "c.pgm", error);
  ASSERT_TRUE(c) << error;
  EXPECT_EQ(c->at(0, 0, 0), 255);
  EXPECT_EQ(c->at(1, 0, 0), 128);
}

TEST(Images, BadFilesAreClearErrors) {
  TempDir dir;
  std::string error;
  EXPECT_FALSE(read_image(dir / "missing.pgm", error));
  EXPECT_NE(error.find("cannot open"), std::string::npos);
  write_file(dir / "short.pgm", "P5\n4 4\n255\nabc");
  EXPECT_FALSE(read_image(dir / "short.pgm", error));
  EXPECT_NE(error.find("truncated"), std::string::npos);
  write_file(dir / "junk.bin", "hello world");
  EXPECT_FALSE(read_image(dir / "junk.bin", error));
  EXPECT_NE(error.find("neither PNG nor PGM"), std::string::npos);
  write_file(dir / "hdr.pgm", "P5\n-3 2\n255\n");
  EXPECT_FALSE(read_image(dir / "hdr.pgm", error));
  write_file(dir / "bad.png", std::string("\x89PNG\r\n\x1a\n", 8) + "garbage");
  EXPECT_FALSE(read_image(dir / "bad.png", error));
}

bool write_png(const fs::path& path, int w, int h, png_uint_32 format, const std::vector<std::uint8_t>& px) {
  png_image png{};
  png.version = PNG_IMAGE_VERSION;
  png.width = static_cast<png_uint_32>(w);
  png.height = static_cast<png_uint_32>(h);
  png.format = format;
  return png_image_write_to_file(&png, path.c_str(), 0, px.data(), 0, nullptr) != 0;
}

TEST(RosMap, PngThresholdsNegateAndOrigin) {
  TempDir dir;
  // 4 x 1 grey: white, light grey (p = 0.1), mid grey (p = 0.5), black.
  ASSERT_TRUE(write_png(dir / "m.png", 4, 1, PNG_FORMAT_GRAY, {255, 230, 128, 0}));
  write_file(dir / "m.yaml", yaml("m.png"));
  write_file(dir / "n.yaml", yaml("m.png", "negate: 1\n"));
  std::string error;
  const auto m = load_ros_map(dir / "m.yaml", error);
  ASSERT_TRUE(m) << error;
  EXPECT_EQ(m->at(0, 0), Cell::kFree);
  EXPECT_EQ(m->at(1, 0), Cell::kFree);
  EXPECT_EQ(m->at(2, 0), Cell::kUnknown);
  EXPECT_EQ(m->at(3, 0), Cell::kOccupied);
  EXPECT_NEAR(m->resolution(), 0.1, 1e-12);
  EXPECT_NEAR(m->to_world(1.0, 1.0).x, -0.9, 1e-12);
  EXPECT_NEAR(m->to_world(1.0, 1.0).y, 2.1, 1e-12);
  const auto n = load_ros_map(dir / "n.yaml", error);
  ASSERT_TRUE(n) << error;
  EXPECT_EQ(n->at(0, 0), Cell::kOccupied);
  EXPECT_EQ(n->at(1, 0), Cell::kOccupied);
  EXPECT_EQ(n->at(2, 0), Cell::kUnknown);
  EXPECT_EQ(n->at(3, 0), Cell::kFree);
}

TEST(RosMap, ImageRowZeroIsTheTopAndColourIsAveraged) {
  TempDir dir;
  // 1 x 2 RGB: top pixel red (average 85: p = 0.67, occupied), bottom white.
  ASSERT_TRUE(write_png(dir / "c.png", 1, 2, PNG_FORMAT_RGB, {255, 0, 0, 255, 255, 255}));
  write_file(dir / "c.yaml", yaml("c.png"));
  std::string error;
  const auto g = load_ros_map(dir / "c.yaml", error);
  ASSERT_TRUE(g) << error;
  EXPECT_EQ(g->at(0, 1), Cell::kOccupied);
  EXPECT_EQ(g->at(0, 0), Cell::kFree);
}

TEST(RosMap, ModesAndRotatedOrigin) {
  TempDir dir;
  write_file(dir / "r.pgm", std::string("P5 3 1 255\n") + std::string("\x00\x64\x32", 3));
  write_file(dir / "r.yaml", yaml("r.pgm", "negate: 0\nmode: raw\n"));
  std::string error;
  const auto raw = load_ros_map(dir / "r.yaml", error);
  ASSERT_TRUE(raw) << error;
  EXPECT_EQ(raw->at(0, 0), Cell::kFree);
  EXPECT_EQ(raw->at(1, 0), Cell::kOccupied);
  EXPECT_EQ(raw->at(2, 0), Cell::kUnknown);
  write_file(dir / "y.yaml",
             "image: r.pgm\nresolution: 1.0\norigin: [1.0, 0.0, 1.5707963267948966]\nnegate: 0\n"
             "occupied_thresh: 0.65\nfree_thresh: 0.196\nmode: scale\n");
  const auto rotated = load_ros_map(dir / "y.yaml", error);
  ASSERT_TRUE(rotated) << error;
  EXPECT_NEAR(rotated->to_world(2.0, 0.0).x, 1.0, 1e-12);
  EXPECT_NEAR(rotated->to_world(2.0, 0.0).y, 2.0, 1e-12);
}

TEST(RosMap, MissingOrMalformedFieldsAreNamed) {
  TempDir dir;
  write_file(dir / "i.pgm", "P5 1 1 255\n\xff");
  std::string error;
  const std::vector<std::pair<std::string, std::string>> cases{
      {"image: i.pgm\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n", "'resolution'"},
      {"image: i.pgm\nresolution: 0.1\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n", "'origin'"},
      {"image: i.pgm\nresolution: 0.1\norigin: [0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n",
       "'origin'"},
      {"image: i.pgm\nresolution: abc\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n",
       "'resolution'"},
      {"image: i.pgm\nresolution: 0.1\norigin: [0, 0, 0]\noccupied_thresh: 0.65\nfree_thresh: 0.2\n", "'negate'"},
      {"image: i.pgm\nresolution: 0.1\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.1\nfree_thresh: 0.2\n",
       "thresholds"},
      {yaml("i.pgm", "negate: 0\nmode: fancy\n"), "'mode'"},
      {yaml("nothere.pgm"), "nothere.pgm"},
      {"[1, 2", "yaml"},
  };
  for (const auto& [text, expected] : cases) {
    write_file(dir / "x.yaml", text);
    EXPECT_FALSE(load_ros_map(dir / "x.yaml", error)) << text;
    EXPECT_NE(error.find(expected), std::string::npos) << error;
  }
  MapLoadParams params;
  EXPECT_FALSE(FloorPlan::load(dir / "x.txt", params, error));
  EXPECT_NE(error.find("unknown map type"), std::string::npos);
}

TEST(HouseExpo, ContourRasterisedAndTraced) {
  TempDir dir;
  // An L-shaped flat: 6 x 4 with a 2 x 2 bite out of its top-right corner.
  write_file(dir / "l.json",
             R"({"verts": [[0, 0], [6, 0], [6, 2], [4, 2], [4, 4], [0, 4]], "id": "l", "room_num": 1})");
  std::string error;
  const auto grid = load_houseexpo(dir / "l.json", 0.05, error);
  ASSERT_TRUE(grid) << error;
  EXPECT_NEAR(static_cast<double>(grid->count(Cell::kFree)) * 0.05 * 0.05, 20.0, 1e-9);
  const auto plan = FloorPlan::load(dir / "l.json", MapLoadParams{0.05, 0.5, {}}, error);
  ASSERT_TRUE(plan) << error;
  EXPECT_EQ(plan->wall_count(), 6U);
  EXPECT_NEAR(plan->free_area_m2(), 20.0, 0.01);
  EXPECT_TRUE(plan->is_free({5.0, 1.0}));
  EXPECT_FALSE(plan->is_free({5.0, 3.0}));
  const std::vector<std::pair<std::string, std::string>> bad{
      {R"({"verts": [[0, 0], [1, 0]]})", "at least 3"},
      {R"({"verts": [[0, 0], [1, "a"], [1, 1]]})", "verts[1]"},
      {R"({"verts": [[0, 0], [1, 0], [2, 0]]})", "no area"},
      {R"({"nothing": 1})", "'verts'"},
      {"{not json", "not a JSON object"},
  };
  for (const auto& [text, expected] : bad) {
    write_file(dir / "b.json", text);
    EXPECT_FALSE(load_houseexpo(dir / "b.json", 0.05, error)) << text;
    EXPECT_NE(error.find(expected), std::string::npos) << error;
  }
}

// Issue 13: hostile map files are errors that say what is wrong, checked
// before anything is allocated for them, never exceptions. (The programs'
// side, under an address-space limit: tests/sim/hil/program_inputs_test.cpp.)
TEST(HostileMaps, ImageSidesOver65535AreRefusedAsTheMessageSays) {
  TempDir dir;
  std::string error;
  write_file(dir / "wide.pgm", "P5\n65536 1\n255\n" + std::string(65536, '\xff'));
  EXPECT_FALSE(read_image(dir / "wide.pgm", error)) << "65536 pixels wide";
  EXPECT_NE(error.find("1..65535"), std::string::npos) << error;
  write_file(dir / "ok.pgm", "P5\n65535 1\n255\n" + std::string(65535, '\xff'));
  EXPECT_TRUE(read_image(dir / "ok.pgm", error)) << error;
  ASSERT_TRUE(write_png(dir / "wide.png", 70000, 1, PNG_FORMAT_GRAY, std::vector<std::uint8_t>(70000, 255)));
  error.clear();
  EXPECT_FALSE(read_image(dir / "wide.png", error)) << "70000 pixels wide";
  EXPECT_NE(error.find("1..65535"), std::string::npos) << error;
}

TEST(HostileMaps, ARasterTheFileCannotHoldIsTruncatedAndAPixelCapHolds) {
  TempDir dir;
  std::string error;
  // Small enough to be harmless if it were allocated, far more than 40 bytes hold.
  std::string text = "P2\n3000 3000\n255\n1 2 3";
  write_file(dir / "t.pgm", text);
  EXPECT_FALSE(read_image(dir / "t.pgm", error));
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
  // Within every limit, but 25 MB more than the file holds.
  std::string header = "P5\n5000 5000\n255\n";
  write_file(dir / "big.pgm", header + std::string(1024, '\0'));
  EXPECT_FALSE(read_image(dir / "big.pgm", error));
  EXPECT_NE(error.find("truncated"), std::string::npos) << error;
  // A PNG holds many pixels in few bytes: the cap of 2^26 pixels bounds it.
  ASSERT_TRUE(write_png(dir / "many.png", 8193, 8192, PNG_FORMAT_GRAY,
                        std::vector<std::uint8_t>(std::size_t{8193} * 8192, 255)));
  EXPECT_LT(fs::file_size(dir / "many.png"), 1U << 20);
  EXPECT_FALSE(read_image(dir / "many.png", error));
  EXPECT_NE(error.find("67108864"), std::string::npos) << error;
}

TEST(HostileMaps, ADirectoryIsNotAnImageOrAMap) {
  TempDir dir;
  fs::create_directory(dir / "folder");
  std::string error;
  EXPECT_NO_THROW(EXPECT_FALSE(read_image(dir / "folder", error)));
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
  write_file(dir / "m.yaml", yaml("folder"));
  error.clear();
  EXPECT_NO_THROW(EXPECT_FALSE(load_ros_map(dir / "m.yaml", error)));
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
  fs::create_directory(dir / "d.json");
  error.clear();
  EXPECT_NO_THROW(EXPECT_FALSE(load_houseexpo(dir / "d.json", 0.05, error)));
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
  fs::create_directory(dir / "d.yaml");
  error.clear();
  EXPECT_NO_THROW(EXPECT_FALSE(load_ros_map(dir / "d.yaml", error)));
  EXPECT_NE(error.find("not a regular file"), std::string::npos) << error;
}

TEST(HostileMaps, AResolutionOutOfRangeIsABadResolution) {
  TempDir dir;
  write_file(dir / "i.pgm", "P5 2 2 255\n\xff\xff\xff\xff");
  std::string error;
  for (const std::string res : {"1e30", "1e-9", "1000", "-0.1", "0"}) {
    write_file(dir / "m.yaml", "image: i.pgm\nresolution: " + res +
                                   "\norigin: [0, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
    error.clear();
    EXPECT_FALSE(read_ros_map_yaml(dir / "m.yaml", error)) << res;
    EXPECT_NE(error.find("'resolution' must be in [0.0001, 100]"), std::string::npos) << res << ": " << error;
  }
  write_file(dir / "far.yaml",
             "image: i.pgm\nresolution: 0.1\norigin: [1e300, 0, 0]\nnegate: 0\noccupied_thresh: 0.65\nfree_thresh: 0.2\n");
  EXPECT_FALSE(read_ros_map_yaml(dir / "far.yaml", error));
  EXPECT_NE(error.find("'origin'"), std::string::npos) << error;
}

TEST(HostileMaps, ContoursWhoseRasterIsTooLargeAreRefusedBeforeRasterising) {
  TempDir dir;
  std::string error;
  for (const std::string far : {"1e308", "1e6", "700"}) {
    write_file(dir / "far.json", "{\"verts\": [[0, 0], [" + far + ", 0], [" + far + ", " + far + "], [0, " + far + "]]}");
    error.clear();
    EXPECT_NO_THROW(EXPECT_FALSE(load_houseexpo(dir / "far.json", 0.01, error)) << far);
    EXPECT_NE(error.find("cells"), std::string::npos) << far << ": " << error;
    EXPECT_NE(error.find("far.json"), std::string::npos) << error;
  }
  write_file(dir / "near.json", R"({"verts": [[0, 0], [600, 0], [600, 1], [0, 1]]})");
  EXPECT_TRUE(load_houseexpo(dir / "near.json", 0.01, error)) << error;
}

OccupancyGrid blank(int w, int h, double res) {
  OccupancyGrid g(w, h, res, {0.0, 0.0, 0.0});
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) g.set(x, y, Cell::kFree);
  }
  return g;
}

TEST(WallTracer, RectangleRoomIsFourWallsAtTheGridEdge) {
  OccupancyGrid g = blank(40, 30, 0.1);
  std::string error;
  const auto plan = FloorPlan::from_grid(g, "box", MapLoadParams{}, error);
  ASSERT_TRUE(plan) << error;
  EXPECT_EQ(plan->wall_count(), 4U);
  EXPECT_NEAR(plan->free_area_m2(), 12.0, 1e-9);
  EXPECT_NEAR(plan->raster_free_area_m2(), 12.0, 1e-9);
  EXPECT_NEAR(plan->min_corner().x, 0.0, 1e-9);
  EXPECT_NEAR(plan->min_corner().y, 0.0, 1e-9);
  EXPECT_NEAR(plan->max_corner().x, 4.0, 1e-9);
  EXPECT_NEAR(plan->max_corner().y, 3.0, 1e-9);
}

// A one-cell feature is below the tracer's resolution: potrace may smooth a
// one-cell bite out of a corner into the adjoining walls, but the walls stay
// within a cell of the raster boundary.
TEST(WallTracer, OneCellBiteStaysWithinACell) {
  OccupancyGrid g = blank(40, 30, 0.1);
  g.set(0, 0, Cell::kUnknown);
  std::string error;
  const auto plan = FloorPlan::from_grid(g, "bite", MapLoadParams{}, error);
  ASSERT_TRUE(plan) << error;
  EXPECT_LE(plan->wall_count(), 6U);
  for (const Segment& s : plan->walls()) {
    const core::Vec2 p = s.a;
    const double to_boundary = std::min({std::abs(p.x), std::abs(p.y), std::abs(p.x - 4.0), std::abs(p.y - 3.0)});
    EXPECT_LE(to_boundary, 0.1) << p.x << ", " << p.y;
  }
  EXPECT_NEAR(plan->free_area_m2(), 11.99, 0.2);
}

// A diagonal wall at 30 deg drawn in pixels must come out as one long
// straight edge at 30 deg (its normal then gives the right incidence), not
// as a staircase of axis-aligned steps.
TEST(WallTracer, DiagonalWallBecomesOneStraightSegment) {
  const double res = 0.05;
  OccupancyGrid g = blank(200, 120, res);
  const double slope = std::tan(30.0 * kPi / 180.0);
  for (int y = 0; y < g.height(); ++y) {
    for (int x = 0; x < g.width(); ++x) {
      // Everything below the line y = 1 + x tan 30 deg is wall.
      if ((y + 0.5) * res < 1.0 + (x + 0.5) * res * slope) g.set(x, y, Cell::kOccupied);
    }
  }
  std::string error;
  const auto plan = FloorPlan::from_grid(g, "diagonal", MapLoadParams{}, error);
  ASSERT_TRUE(plan) << error;
  double longest = 0.0;
  Segment best;
  for (const Segment& s : plan->walls()) {
    const double l = norm(s.b - s.a);
    if (l > longest) {
      longest = l;
      best = s;
    }
  }
  // The diagonal runs from (0, 1) to the top of the 10 m x 6 m grid at
  // (5 / tan 30 deg, 6): 10 m.
  EXPECT_GT(longest, 9.0);
  const double angle = std::atan2(best.b.y - best.a.y, best.b.x - best.a.x);
  EXPECT_NEAR(std::abs(std::remainder(angle, kPi)), 30.0 * kPi / 180.0, 0.3 * kPi / 180.0);
  EXPECT_LE(plan->wall_count(), 6U);
  // A beam straight down hits the diagonal at 30 deg incidence, at the
  // distance the line gives.
  LaserParams p;
  p.range_sigma_m = 0.0;
  SimulatedLaser laser(plan->index(), p);
  const RayHit hit = laser.exact({5.0, 5.5, -kPi / 2}, 0.0);
  ASSERT_TRUE(hit.hit);
  EXPECT_NEAR(hit.range, 5.5 - (1.0 + 5.0 * slope), 0.5 * res);
  EXPECT_NEAR(std::acos(hit.cos_incidence), 30.0 * kPi / 180.0, 0.3 * kPi / 180.0);
}

TEST(WallTracer, OneCellWallsStayWalls) {
  OccupancyGrid g = blank(60, 40, 0.05);
  for (int y = 0; y < 30; ++y) g.set(30, y, Cell::kOccupied);  // vertical, from the floor
  for (int i = 0; i < 20; ++i) g.set(5 + i, 10 + i, Cell::kOccupied);  // 8-connected 45 deg line
  std::string error;
  const auto plan = FloorPlan::from_grid(g, "thin", MapLoadParams{}, error);
  ASSERT_TRUE(plan) << error;
  const WallIndex& walls = plan->index();
  // Horizontal beam across the vertical wall at x = 1.5 .. 1.55.
  const RayHit h = walls.raycast({0.2, 0.3}, {1.0, 0.0}, 10.0);
  ASSERT_TRUE(h.hit);
  EXPECT_NEAR(h.range, 1.3, 0.03);
  // Beams across the diagonal line, through its pixels' centres and through
  // the corners where two pixels meet, must not slip through the joints.
  for (int k = 0; k < 39; ++k) {
    const core::Vec2 on_line{0.275 + 0.025 * k, 0.525 + 0.025 * k};
    const core::Vec2 from = on_line + core::Vec2{-0.3, 0.3};
    const core::Vec2 dir{std::sqrt(0.5), -std::sqrt(0.5)};
    const RayHit d = walls.raycast(from, dir, 1.0);
    ASSERT_TRUE(d.hit) << k;
    EXPECT_LT(d.range, norm(on_line - from) + 0.01) << k;
  }
  // The region right of the wall and the region left of it are one free
  // space joined above the wall.
  EXPECT_NEAR(plan->free_area_m2(), plan->raster_free_area_m2(), 0.02 * plan->raster_free_area_m2());
}

TEST(OfficeMap, CommittedFilesAreTheGeneratorsOutput) {
  TempDir dir;
  const std::string cmd = std::string(NBVSCOUT_MAKE_OFFICE_MAP) + " " + dir.path().string();
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  for (const char* name : {"office.pgm", "office.yaml"}) {
    std::ifstream a(dir / name, std::ios::binary);
    std::ifstream b(fs::path(NBVSCOUT_SOURCE_DIR) / "sim/world/maps" / name, std::ios::binary);
    const std::string sa((std::istreambuf_iterator<char>(a)), std::istreambuf_iterator<char>());
    const std::string sb((std::istreambuf_iterator<char>(b)), std::istreambuf_iterator<char>());
    EXPECT_FALSE(sa.empty());
    EXPECT_TRUE(sa == sb) << name << " differs from its generator's output: rerun make_office_map";
  }
}

TEST(OfficeMap, LoadsWithItsRoomsCorridorAndDoors) {
  std::string error;
  const auto plan = FloorPlan::load(fs::path(NBVSCOUT_SOURCE_DIR) / "sim/world/maps/office.yaml", MapLoadParams{}, error);
  ASSERT_TRUE(plan) << error;
  // 20 x 14 m inside; walls 0.1 m: two corridor walls, three partitions,
  // the chamfer, the diagonal partition and the table.
  EXPECT_NEAR(plan->min_corner().x, 0.0, 0.03);
  EXPECT_NEAR(plan->max_corner().x, 20.0, 0.03);
  EXPECT_NEAR(plan->max_corner().y, 14.0, 0.03);
  EXPECT_NEAR(plan->free_area_m2(), plan->raster_free_area_m2(), 0.003 * plan->raster_free_area_m2());
  EXPECT_GT(plan->free_area_m2(), 260.0);
  EXPECT_LT(plan->free_area_m2(), 280.0);
  // A 0.25 m robot reaches every room from the corridor through the doors:
  // one component with all the free area but the corners.
  const auto area = ReachableArea::compute(*plan, {10.0, 7.0}, 0.25, error);
  ASSERT_TRUE(area) << error;
  EXPECT_GT(area->area_m2(), 0.99 * plan->free_area_m2());
  for (const core::Vec2 room : {core::Vec2{2, 2}, core::Vec2{15, 3}, core::Vec2{3, 11}, core::Vec2{10, 11}, core::Vec2{18, 13}}) {
    EXPECT_TRUE(area->contains(room)) << room.x << ", " << room.y;
  }
  // The diagonal partition is one straight wall at 30 deg.
  bool diagonal = false;
  for (const Segment& s : plan->walls()) {
    const double l = norm(s.b - s.a);
    const double a = std::abs(std::remainder(std::atan2(s.b.y - s.a.y, s.b.x - s.a.x), kPi));
    diagonal = diagonal || (l > 2.8 && std::abs(a - kPi / 6) < 0.01);
  }
  EXPECT_TRUE(diagonal);
}

// "Explorable in a handful of views": eight 360 deg views (two in the
// corridor, one per room, one behind the diagonal partition) of the
// noise-free laser with R = 8 m see at least 95 % of
// the area a 0.25 m robot reaches. Each view's visible region is the polygon
// of its 720 beam end points (a hit, or the point at R).
TEST(OfficeMap, EightViewsSeeNinetyFivePercent) {
  std::string error;
  const auto plan = FloorPlan::load(fs::path(NBVSCOUT_SOURCE_DIR) / "sim/world/maps/office.yaml", MapLoadParams{}, error);
  ASSERT_TRUE(plan) << error;
  const auto area = ReachableArea::compute(*plan, {10.0, 7.0}, 0.25, error);
  ASSERT_TRUE(area) << error;
  LaserParams p;
  p.range_sigma_m = 0.0;
  p.max_range_m = 8.0;
  p.field_of_view_rad = 2.0 * kPi;
  p.incidence_limit_rad = kPi / 2;
  SimulatedLaser laser(plan->index(), p);
  const std::vector<core::Vec2> views{{5, 7}, {15, 7}, {5.0, 4.0}, {14.5, 3}, {3.25, 11}, {10, 11}, {17.5, 12.5}, {7.5, 0.8}};
  std::vector<Ring> seen;
  double previous = 0.0;
  for (const core::Vec2 v : views) {
    Ring fan;
    for (int i = 0; i < 720; ++i) {
      const double b = -kPi + i * kPi / 360.0;
      const RayHit hit = laser.exact({v.x, v.y, 0.0}, b);
      const double r = hit.hit ? hit.range : p.max_range_m;
      fan.push_back({v.x + r * std::cos(b), v.y + r * std::sin(b)});
    }
    seen.push_back(std::move(fan));
    const double coverage = area->fraction_inside(seen, PolygonFill::kNonZero);
    EXPECT_GT(coverage, previous);  // every view adds area
    previous = coverage;
  }
  std::printf("[office] coverage after %zu views: %.4f\n", views.size(), previous);
  EXPECT_GE(previous, 0.95);
}

}  // namespace
}  // namespace nbvscout::world
