// The full system in a real headless Chromium: nbvscout-sim, nbvscout-onboard
// and nbvscout-nbv run as in tests/e2e's HIL test, and Chromium (through
// chromedriver, tests/browser) opens the monitor nbvscout-nbv serves. The
// page draws the model (solid edges after the first view); the robot marker
// follows the simulator's ground truth (its `state` lines, moved into the
// layout frame) within 0.3 m at two moments with the robot elsewhere; with
// exploration paused on the page, a click outside the safe region is
// refused on the page, and a click on a free point inside it sends the
// robot there once exploration is resumed (ground truth within 0.3 m).
#include <gtest/gtest.h>
#include <httplib.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
#include <regex>
#include <thread>

#include "sim/world/floor_plan.hpp"
#include "tests/browser/chromedriver_process.hpp"
#include "tests/browser/temp_dir.hpp"
#include "tests/browser/webdriver.hpp"
#include "tests/e2e/hil_rig.hpp"
#include "sim/explore_bench/wall_deviation.hpp"

namespace {

using namespace std::chrono_literals;
using nbvscout::e2e_test::HilRig;
using nbvscout::core::Vec2;
using nlohmann::json;
namespace fs = std::filesystem;
namespace bt = nbvscout::browser_test;

const fs::path kChromium = "/usr/bin/chromium";
const fs::path kChromeDriver = "/usr/bin/chromedriver";
const std::string kMap = std::string(NBVSCOUT_SOURCE_DIR) + "/sim/world/maps/two_rooms.yaml";
const nbvscout::core::Pose2 kStart{1.5, 1.75, 0.0};
constexpr double kMarkerTolerance_m = 0.3;

// Even-odd point-in-polygon over every ring of the state document's region,
// and the distance to the nearest of their edges.
bool inside_region(const json& region, nbvscout::core::Vec2 p) {
  bool in = false;
  for (const json& ring : region) {
    const json& pts = ring["points"];
    for (std::size_t i = 0, n = pts.size(), j = n - 1; i < n; j = i++) {
      const nbvscout::core::Vec2 a{pts[i][0].get<double>(), pts[i][1].get<double>()};
      const nbvscout::core::Vec2 b{pts[j][0].get<double>(), pts[j][1].get<double>()};
      if ((a.y > p.y) != (b.y > p.y) && p.x < (b.x - a.x) * (p.y - a.y) / (b.y - a.y) + a.x) in = !in;
    }
  }
  return in;
}

double distance_to_region_boundary(const json& region, nbvscout::core::Vec2 p) {
  double best = std::numeric_limits<double>::infinity();
  for (const json& ring : region) {
    const json& pts = ring["points"];
    for (std::size_t i = 0, n = pts.size(); i < n; ++i) {
      const nbvscout::core::Vec2 a{pts[i][0].get<double>(), pts[i][1].get<double>()};
      const nbvscout::core::Vec2 b{pts[(i + 1) % n][0].get<double>(), pts[(i + 1) % n][1].get<double>()};
      best = std::min(best, nbvscout::world::point_segment_distance(p, a, b));
    }
  }
  return best;
}

class SystemBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kChromium)) GTEST_SKIP() << kChromium << " is missing (apt-get install chromium)";
    if (!fs::exists(kChromeDriver)) GTEST_SKIP() << kChromeDriver << " is missing (apt-get install chromium-driver)";
    ASSERT_TRUE(rig_.ok());
    std::string error;
    ASSERT_TRUE(rig_.start_sim(error)) << error;
    ASSERT_TRUE(rig_.start_nbv(rig_.nbv(), 0, error)) << error;
    ASSERT_TRUE(rig_.wait_for(rig_.nbv(), "monitor at http://", 10s)) << rig_.nbv().output();
    url_ = HilRig::monitor_url(rig_.nbv());
    ASSERT_FALSE(url_.empty()) << rig_.nbv().output();
    ASSERT_TRUE(rig_.start_onboard(rig_.link_port(), error)) << error;
    profile_ = std::make_unique<bt::TempDir>("nbvscout-chromium-");
    ASSERT_TRUE(profile_->ok());
    ASSERT_TRUE(driver_.start(profile_->path() / "chromedriver.log", 15s, error)) << error;
    web_ = std::make_unique<bt::WebDriver>(driver_.port());
    bt::ChromiumOptions options;
    options.user_data_dir = profile_->path() / "profile";
    ASSERT_TRUE(web_->new_session(options, error)) << error;
    ASSERT_TRUE(web_->navigate(url_, error)) << error;
  }
  void TearDown() override {
    if (::testing::Test::HasFailure() && web_) {
      const fs::path png = fs::path(NBVSCOUT_BROWSER_OUT_DIR) / "system_monitor_failure.png";
      std::string error;
      if (web_->screenshot(png, error)) std::cout << "screenshot at the failure: " << png.string() << "\n";
    }
    web_.reset();
    driver_.stop();
    profile_.reset();
    rig_.stop_all();
    if (::testing::Test::HasFailure()) rig_.print_tails(std::cout);
  }

  json run(const std::string& script, const json& args = json::array()) {
    std::string error;
    const auto v = web_->execute(script, error, args);
    EXPECT_TRUE(v.has_value()) << error;
    return v ? *v : json();
  }
  bool wait_page(const std::string& script, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    std::string error;
    while (std::chrono::steady_clock::now() < end) {
      rig_.pump();
      const auto v = web_->execute(script, error);
      if (v && v->is_boolean() && v->get<bool>()) return true;
      std::this_thread::sleep_for(100ms);
    }
    return false;
  }
  // The robot marker's world (layout-frame) position on the page.
  nbvscout::core::Vec2 marker() {
    const json v = run(
        "const r = document.getElementById('robot'); return [parseFloat(r.dataset.x), parseFloat(r.dataset.y)];");
    if (!v.is_array() || !v[0].is_number()) return {std::nan(""), std::nan("")};
    return {v[0].get<double>(), v[1].get<double>()};
  }
  // The ground truth, in the layout frame.
  nbvscout::core::Vec2 truth() {
    rig_.pump();
    const std::optional<json> s = rig_.latest_sim_state();
    if (!s) return {std::nan(""), std::nan("")};
    return rig_.map_to_layout({(*s)["x"].get<double>(), (*s)["y"].get<double>()});
  }
  // The viewport point of a layout-frame point, through the #world group's matrix.
  nbvscout::core::Vec2 to_viewport(nbvscout::core::Vec2 p) {
    const json v = run(
        "const m = document.getElementById('world').getScreenCTM();"
        "const q = new DOMPoint(arguments[0], arguments[1]).matrixTransform(m); return [q.x, q.y];",
        json::array({p.x, p.y}));
    return {v[0].get<double>(), v[1].get<double>()};
  }
  json api_state() {
    const std::smatch m = [&] {
      std::smatch r;
      std::regex_search(url_, r, std::regex("http://127\\.0\\.0\\.1:([0-9]+)/\\?token=([0-9a-fA-F]+)"));
      return r;
    }();
    if (m.size() < 3) return json();
    httplib::Client c("127.0.0.1", std::stoi(m[1].str()));
    c.set_read_timeout(5, 0);
    const httplib::Result r = c.Get("/api/state", httplib::Headers{{"Authorization", "token " + m[2].str()}});
    if (!r) return json();
    return json::parse(r->body, nullptr, false);
  }
  void expect_marker_on_truth(const char* when) {
    const nbvscout::core::Vec2 page = marker();
    const nbvscout::core::Vec2 real = truth();
    std::cout << when << ": marker (" << page.x << ", " << page.y << "), truth (" << real.x << ", " << real.y
              << ") in the layout frame\n";
    EXPECT_LE(nbvscout::core::norm(page - real), kMarkerTolerance_m) << when;
  }
  void click_on_page(nbvscout::core::Vec2 layout_point) {
    const nbvscout::core::Vec2 px = to_viewport(layout_point);
    ASSERT_GT(px.x, 0.0);
    ASSERT_GT(px.y, 0.0);
    ASSERT_LT(px.x, 1000.0);
    ASSERT_LT(px.y, 800.0);
    std::string error;
    ASSERT_TRUE(web_->click_at(px.x, px.y, error)) << error;
  }

  HilRig rig_{kMap, kStart};
  std::string url_;
  std::unique_ptr<bt::TempDir> profile_;
  bt::ChromeDriverProcess driver_;
  std::unique_ptr<bt::WebDriver> web_;
};

TEST_F(SystemBrowserTest, ThePageFollowsTheRobotAndAClickSendsItThere) {
  // The model is drawn: solid edges after the first view's first model.
  ASSERT_TRUE(wait_page("return document.querySelectorAll('#region polyline.edge.solid').length > 0;", 60s))
      << rig_.nbv().output();
  expect_marker_on_truth("during the first view");
  const nbvscout::core::Vec2 first = marker();
  // The robot drives off to its next view; pause it there from the page.
  ASSERT_TRUE(wait_page("return document.getElementById('phase').textContent === 'driving';", 60s))
      << rig_.nbv().output();
  const auto away = std::chrono::steady_clock::now() + 20s;
  while (std::chrono::steady_clock::now() < away && nbvscout::core::norm(truth() - first) < 0.6) rig_.pump_for(50ms);
  std::string error;
  const std::optional<std::string> pause = web_->find_element("#btn-pause", error);
  ASSERT_TRUE(pause) << error;
  ASSERT_TRUE(web_->click(*pause, error)) << error;
  ASSERT_TRUE(wait_page("return document.getElementById('phase').textContent === 'paused';", 5s));
  rig_.pump_for(1500ms);  // the robot brakes to a stop
  expect_marker_on_truth("paused on the way");
  const nbvscout::core::Vec2 second = marker();
  EXPECT_GE(nbvscout::core::norm(second - first), 0.3) << "the marker did not move";

  // A click outside the safe region is refused on the page.
  const json state = api_state();
  ASSERT_TRUE(state.is_object() && state["bounds"].is_array()) << state.dump();
  const json& region = state["region"];
  const nbvscout::core::Vec2 outside{state["bounds"][0].get<double>() - 0.5, state["bounds"][1].get<double>() - 0.5};
  ASSERT_FALSE(inside_region(region, outside));
  click_on_page(outside);
  ASSERT_TRUE(wait_page("return document.getElementById('answer').className === 'refused';", 5s));
  const json refusal = run("return document.getElementById('answer').textContent;");
  std::cout << "refusal on the page: " << refusal << "\n";
  EXPECT_NE(refusal.get<std::string>().find("outside the safe region"), std::string::npos);

  // A free point well inside the safe region (and inside the true free space),
  // about 1.2 m from the robot.
  std::string gt_error;
  const std::optional<nbvscout::world::FloorPlan> plan =
      nbvscout::world::FloorPlan::load(kMap, nbvscout::world::MapLoadParams{}, gt_error);
  ASSERT_TRUE(plan) << gt_error;
  const nbvscout::explore_bench::WallDeviation walls(*plan, kStart, 0.02);
  std::optional<nbvscout::core::Vec2> target;
  double best = std::numeric_limits<double>::infinity();
  const json& b = state["bounds"];
  for (double x = b[0].get<double>(); x <= b[2].get<double>(); x += 0.1) {
    for (double y = b[1].get<double>(); y <= b[3].get<double>(); y += 0.1) {
      const nbvscout::core::Vec2 p{x, y};
      const double from_robot = nbvscout::core::norm(p - second);
      if (from_robot < 0.8 || !inside_region(region, p) || distance_to_region_boundary(region, p) < 0.55) continue;
      const nbvscout::core::Vec2 m = rig_.layout_to_map(p);
      if (!plan->is_free(m) || walls.distance_to_walls(m) < 0.55) continue;
      if (std::abs(from_robot - 1.2) < best) {
        best = std::abs(from_robot - 1.2);
        target = p;
      }
    }
  }
  ASSERT_TRUE(target) << "no free point in " << region.dump();
  std::cout << "goal clicked at (" << target->x << ", " << target->y << ") in the layout frame\n";
  click_on_page(*target);
  ASSERT_TRUE(wait_page("return document.getElementById('answer').className === 'accepted';", 5s))
      << run("return document.getElementById('answer').textContent;");
  ASSERT_TRUE(web_->click(*pause, error)) << error;  // resume: the robot drives to the clicked point
  // Until the robot has come near and stands still (1 s below 1 cm/s), or 45 s.
  double closest = std::numeric_limits<double>::infinity();
  auto still_since = std::chrono::steady_clock::now();
  const auto end = std::chrono::steady_clock::now() + 45s;
  while (std::chrono::steady_clock::now() < end) {
    rig_.pump_for(50ms);
    closest = std::min(closest, nbvscout::core::norm(truth() - *target));
    const std::optional<json> s = rig_.latest_sim_state();
    if (!s || std::abs((*s)["v"].get<double>()) > 0.01) still_since = std::chrono::steady_clock::now();
    if (closest <= kMarkerTolerance_m && std::chrono::steady_clock::now() - still_since > 1s) break;
  }
  std::cout << "ground truth came within " << closest << " m of the clicked point\n";
  EXPECT_LE(closest, kMarkerTolerance_m);
  expect_marker_on_truth("at the clicked point");
  const fs::path png = fs::path(NBVSCOUT_BROWSER_OUT_DIR) / "system_monitor.png";
  ASSERT_TRUE(web_->screenshot(png, error)) << error;
  EXPECT_GT(fs::file_size(png), 1000U);
  std::cout << "screenshot: " << png.string() << "\n";
  EXPECT_EQ(HilRig::count_type(rig_.sim().output(), "collision"), 0U);
}

}  // namespace
