// The navigation monitor in a real headless Chromium, driven through
// chromedriver's WebDriver API: the page loads and draws the published
// model, follows the robot, and turns clicks and buttons into requests.
#include <gtest/gtest.h>

#include <httplib.h>

#include <chrono>
#include <filesystem>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <thread>

#include "offboard/monitor/monitor_server.hpp"
#include "tests/browser/chromedriver_process.hpp"
#include "tests/browser/temp_dir.hpp"
#include "tests/browser/webdriver.hpp"
#include "tests/offboard/monitor/session_player.hpp"
#include "tests/offboard/monitor/tiny_model.hpp"

namespace nbvscout::browser_test {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;
using monitor::RequestAnswer;
using monitor::RequestKind;
using monitor::UserRequest;

const std::filesystem::path kChromium = "/usr/bin/chromium";
const std::filesystem::path kChromeDriver = "/usr/bin/chromedriver";

RequestAnswer room_rule(const UserRequest& r) {
  if (r.kind == RequestKind::kGoTo) {
    if (r.goal.x > 0.0 && r.goal.x < 4.0 && r.goal.y > 0.0 && r.goal.y < 3.0) return {true, "going there"};
    return {false, "outside the safe region"};
  }
  return {true, std::string(monitor::to_string(r.kind)) + " accepted"};
}

monitor::MonitorView start_view() {
  monitor::MonitorView v;
  v.robot = {1.0, 1.5, 0.0};
  v.trail = {{0.5, 1.5}, {1.0, 1.5}};
  v.sensing_positions = {{0.5, 1.5}};
  v.candidates = {{2.5, 1.0, 3.0, 0.9}, {3.0, 2.5, 1.0, 0.2}};
  v.goal = core::Vec2{2.5, 1.0};
  v.planned_path = {{1.0, 1.5}, {2.5, 1.0}};
  v.views = 1;
  v.path_m = 0.5;
  v.free_edges_left = 1;
  v.longest_free_edge_m = 3.0;
  v.phase = "planning";
  v.robot_connected = true;
  v.continuous = true;
  v.scan = {{{1.0, 2.8}, {2.0, 2.9}, {3.0, 2.8}}};
  return v;
}

class MonitorBrowserTest : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(kChromium)) GTEST_SKIP() << kChromium << " is missing (apt-get install chromium)";
    if (!std::filesystem::exists(kChromeDriver)) {
      GTEST_SKIP() << kChromeDriver << " is missing (apt-get install chromium-driver)";
    }
    monitor::MonitorConfig config;
    config.port = 0;
    config.answer_timeout_s = 2.0;
    config.keepalive_s = 1.0;
    server_ = std::make_unique<monitor::MonitorServer>(hub_, config);
    std::string error;
    ASSERT_TRUE(server_->start(error)) << error;
    view_ = start_view();
    hub_.publish(model_, view_);
    session_ = std::make_unique<monitor::test::SessionPlayer>(hub_, room_rule);

    profile_ = std::make_unique<TempDir>("nbvscout-chromium-");
    ASSERT_TRUE(profile_->ok());
    ASSERT_TRUE(driver_.start(profile_->path() / "chromedriver.log", 15s, error)) << error;
    web_ = std::make_unique<WebDriver>(driver_.port());
    ChromiumOptions options;
    options.binary = kChromium;
    options.user_data_dir = profile_->path() / "profile";
    ASSERT_TRUE(web_->new_session(options, error)) << error;
    ASSERT_TRUE(web_->navigate(server_->url(), error)) << error;
    ASSERT_TRUE(web_->wait_until("return document.body.dataset.seq === '1';", 10s, error)) << error;
  }

  void TearDown() override {
    web_.reset();  // ends the session: Chromium quits
    driver_.stop();
    session_.reset();
    if (server_) server_->stop();
  }

  // Viewport point of world point (x, y): through the map group's matrix.
  [[nodiscard]] std::pair<double, double> screen_of(double x, double y) {
    std::string error;
    const auto v = web_->execute(
        "const m = document.getElementById('world').getScreenCTM();"
        "const p = new DOMPoint(arguments[0], arguments[1]).matrixTransform(m); return [p.x, p.y];",
        error, json::array({x, y}));
    EXPECT_TRUE(v && v->is_array()) << error;
    if (!v || !v->is_array()) return {0.0, 0.0};
    return {(*v)[0].get<double>(), (*v)[1].get<double>()};
  }

  [[nodiscard]] json run(const std::string& script) {
    std::string error;
    const auto v = web_->execute(script, error);
    EXPECT_TRUE(v.has_value()) << error;
    return v ? *v : json();
  }

  void save_screenshot(const std::string& name) {
    const std::filesystem::path png = std::filesystem::path(NBVSCOUT_BROWSER_OUT_DIR) / (name + ".png");
    std::string error;
    ASSERT_TRUE(web_->screenshot(png, error)) << error;
    EXPECT_GT(std::filesystem::file_size(png), 1000U);
    std::cout << "screenshot: " << png.string() << "\n";
  }

  layout::LayoutModel model_ = monitor::test::tiny_model();
  monitor::MonitorView view_;
  monitor::MonitorHub hub_;
  std::unique_ptr<monitor::MonitorServer> server_;
  std::unique_ptr<monitor::test::SessionPlayer> session_;
  std::unique_ptr<TempDir> profile_;
  ChromeDriverProcess driver_{kChromeDriver};
  std::unique_ptr<WebDriver> web_;
};

TEST_F(MonitorBrowserTest, PageLoadsAndDrawsTheModel) {
  // The room's ring "SSSF" from (0,0): one solid run (0,0)-(4,0)-(4,3)-(0,3)
  // and one free edge (0,3)-(0,0).
  const json solid = run(
      "return Array.from(document.querySelectorAll('#region polyline.edge.solid')).map(e => e.getAttribute('points'));");
  ASSERT_EQ(solid.size(), 1U);
  EXPECT_EQ(solid[0], "0,0 4,0 4,3 0,3");
  const json free = run(
      "return Array.from(document.querySelectorAll('#region polyline.edge.free')).map(e => e.getAttribute('points'));");
  ASSERT_EQ(free.size(), 1U);
  EXPECT_EQ(free[0], "0,3 0,0");
  EXPECT_EQ(run("return document.querySelectorAll('#region path.region-fill').length;"), 1);
  EXPECT_EQ(run("return document.querySelectorAll('#objects circle.small-object').length;"), 1);
  EXPECT_EQ(run("return document.querySelectorAll('#objects polyline.transient').length;"), 1);
  EXPECT_EQ(run("return document.querySelectorAll('#candidates circle').length;"), 2);
  EXPECT_EQ(run("return document.querySelectorAll('#sensing circle').length;"), 1);
  EXPECT_EQ(run("return document.getElementById('goal').getAttribute('visibility');"), "visible");
  EXPECT_EQ(run("return document.getElementById('phase').textContent;"), "planning");
  EXPECT_EQ(run("return document.getElementById('free-edges').textContent;"), "1 (longest 3.00 m)");
  EXPECT_EQ(run("return document.getElementById('connection').textContent;"), "connected");
  EXPECT_EQ(run("return Array.from(document.querySelectorAll('#scan polyline.scan')).map(e => e.getAttribute('points'));"),
            json::array({"1,2.8 2,2.9 3,2.8"}));
  EXPECT_EQ(run("return document.getElementById('btn-continuous').textContent;"), "Continuous off");
  // y up: the room's top wall (y = 3) is drawn above its bottom wall (y = 0).
  const auto top = screen_of(2.0, 3.0);
  const auto bottom = screen_of(2.0, 0.0);
  EXPECT_LT(top.second, bottom.second);
  // 1 unit = 1 m, viewBox fitted: the room fills most of the map.
  const json box = run("const r = document.getElementById('map').getBoundingClientRect(); return [r.width, r.height];");
  const double room_px = bottom.second - top.second;
  EXPECT_GT(room_px, 0.4 * box[1].get<double>());
  save_screenshot("monitor_page");
}

TEST_F(MonitorBrowserTest, RobotMarkerFollowsPublishedPose) {
  const auto before = run("const r = document.querySelector('#robot circle').getBoundingClientRect();"
                          "return [r.x + r.width / 2, r.y + r.height / 2];");
  view_.robot = {3.0, 2.0, 1.0};
  view_.trail.push_back({3.0, 2.0});
  view_.phase = "driving";
  hub_.publish(model_, view_);
  std::string error;
  ASSERT_TRUE(web_->wait_until("return document.getElementById('robot').dataset.x === '3';", 5s, error)) << error;
  const auto after = run("const r = document.querySelector('#robot circle').getBoundingClientRect();"
                         "return [r.x + r.width / 2, r.y + r.height / 2];");
  const auto expected = screen_of(3.0, 2.0);
  EXPECT_NEAR(after[0].get<double>(), expected.first, 2.0);
  EXPECT_NEAR(after[1].get<double>(), expected.second, 2.0);
  EXPECT_GT(after[0].get<double>(), before[0].get<double>() + 10.0);  // moved right (x grew)
  EXPECT_LT(after[1].get<double>(), before[1].get<double>() - 10.0);  // and up (y grew)
  EXPECT_EQ(run("return document.getElementById('phase').textContent;"), "driving");
}

TEST_F(MonitorBrowserTest, StatusShowsTheRobotsProtectiveStop) {
  EXPECT_EQ(run("return document.getElementById('protective-stop').textContent;"), "clear");
  view_.protective_stop = true;
  view_.protective_stops = 2;
  hub_.publish(model_, view_);
  std::string error;
  ASSERT_TRUE(web_->wait_until("return document.getElementById('protective-stop').textContent === 'ENGAGED (2 so far)';",
                               5s, error))
      << error;
  EXPECT_EQ(run("return document.getElementById('protective-stop').className;"), "down");
  view_.protective_stop = false;
  hub_.publish(model_, view_);
  ASSERT_TRUE(web_->wait_until("return document.getElementById('protective-stop').textContent === 'clear (2 so far)';",
                               5s, error))
      << error;
}

TEST_F(MonitorBrowserTest, ClosedFreeEdgesAreDrawnWithTheirReason) {
  EXPECT_EQ(run("return document.querySelectorAll('#region line.edge.closed').length;"), 0);
  view_.closed_edges.push_back({{0.0, 3.0}, {0.0, 0.0}, "grazing"});
  hub_.publish(model_, view_);
  std::string error;
  ASSERT_TRUE(web_->wait_until("return document.querySelectorAll('#region line.edge.closed').length === 1;", 5s, error))
      << error;
  EXPECT_EQ(run("return document.querySelector('#region line.edge.closed').dataset.reason;"), "grazing");
  EXPECT_EQ(run("return document.querySelector('#region line.edge.closed').getAttribute('y1');"), "3");
  EXPECT_EQ(run("return document.getElementById('free-edges').textContent;"),
            "1 (longest 3.00 m, 1 closed: unobservable)");
}

TEST_F(MonitorBrowserTest, LoopClosuresAreDrawnAndCounted) {
  EXPECT_EQ(run("return document.querySelectorAll('#loops line.loop-closure').length;"), 0);
  view_.loop_closures.push_back({{0.5, 1.5}, {3.0, 2.5}});
  view_.loop_closures.push_back({{1.0, 1.0}, {3.0, 1.0}});
  view_.optimisations = 3;
  view_.graph_shift_m = 0.042;
  hub_.publish(model_, view_);
  std::string error;
  ASSERT_TRUE(web_->wait_until("return document.querySelectorAll('#loops line.loop-closure').length === 2;", 5s, error))
      << error;
  EXPECT_EQ(run("return document.querySelector('#loops line.loop-closure').getAttribute('x2');"), "3");
  EXPECT_EQ(run("return document.getElementById('graph').textContent;"),
            "2 loop closures, 3 optimisations (last moved a view 4.2 cm)");
}

TEST_F(MonitorBrowserTest, ClickOnTheMapSendsGoTo) {
  const auto [px, py] = screen_of(2.5, 1.0);
  std::string error;
  ASSERT_TRUE(web_->click_at(px, py, error)) << error;
  ASSERT_TRUE(session_->wait_for(1, 5s));
  const UserRequest r = session_->seen().at(0);
  EXPECT_EQ(r.kind, RequestKind::kGoTo);
  EXPECT_NEAR(r.goal.x, 2.5, 0.1);
  EXPECT_NEAR(r.goal.y, 1.0, 0.1);
  ASSERT_TRUE(web_->wait_until("const a = document.getElementById('answer');"
                               "return a.textContent === 'going there' && a.className === 'accepted';",
                               5s, error))
      << error;
}

TEST_F(MonitorBrowserTest, RefusedClickShowsTheRefusal) {
  const auto [px, py] = screen_of(-0.5, 1.5);  // left of the room, inside the map's margin
  std::string error;
  ASSERT_TRUE(web_->click_at(px, py, error)) << error;
  ASSERT_TRUE(session_->wait_for(1, 5s));
  const UserRequest r = session_->seen().at(0);
  EXPECT_NEAR(r.goal.x, -0.5, 0.1);
  EXPECT_NEAR(r.goal.y, 1.5, 0.1);
  ASSERT_TRUE(web_->wait_until("const a = document.getElementById('answer');"
                               "return a.textContent === 'outside the safe region' && a.className === 'refused';",
                               5s, error))
      << error;
  save_screenshot("monitor_refused");
}

TEST_F(MonitorBrowserTest, ButtonsSendPauseResumeNextAndContinuous) {
  std::string error;
  const auto pause = web_->find_element("#btn-pause", error);
  ASSERT_TRUE(pause) << error;
  ASSERT_TRUE(web_->click(*pause, error)) << error;
  ASSERT_TRUE(session_->wait_for(1, 5s));
  EXPECT_EQ(session_->seen().at(0).kind, RequestKind::kPause);
  // The session pauses: the button turns into Resume, which sends kResume.
  view_.paused = true;
  view_.phase = "paused";
  hub_.publish(model_, view_);
  ASSERT_TRUE(web_->wait_until("return document.getElementById('btn-pause').textContent === 'Resume';", 5s, error))
      << error;
  ASSERT_TRUE(web_->click(*pause, error)) << error;
  ASSERT_TRUE(session_->wait_for(2, 5s));
  EXPECT_EQ(session_->seen().at(1).kind, RequestKind::kResume);

  const auto next = web_->find_element("#btn-next", error);
  ASSERT_TRUE(next) << error;
  ASSERT_TRUE(web_->click(*next, error)) << error;
  ASSERT_TRUE(session_->wait_for(3, 5s));
  EXPECT_EQ(session_->seen().at(2).kind, RequestKind::kPlanNext);

  const auto continuous = web_->find_element("#btn-continuous", error);
  ASSERT_TRUE(continuous) << error;
  ASSERT_TRUE(web_->click(*continuous, error)) << error;
  ASSERT_TRUE(session_->wait_for(4, 5s));
  EXPECT_EQ(session_->seen().at(3).kind, RequestKind::kContinuous);
  EXPECT_FALSE(session_->seen().at(3).on);  // it was on: the button turns it off
  ASSERT_TRUE(web_->wait_until("return document.getElementById('answer').textContent === 'continuous accepted';", 5s,
                               error))
      << error;
}

// Issue 13, item 3: a page from another origin (a second server on another
// loopback port, the kind of page an operator might open in the same
// browser, which then holds the monitor's session cookie) tries every
// request a page can make without the monitor's consent. Each is refused,
// and nothing reaches the session.
std::string attacker_page(const std::string& monitor) {
  return R"(<!DOCTYPE html><html><head><meta charset="utf-8"><title>elsewhere</title></head><body>
<iframe name="sink1" id="sink1"></iframe><iframe name="sink2" id="sink2"></iframe>
<form id="json-form" method="post" enctype="text/plain" target="sink1" action=")" +
         monitor + R"(/api/goal"><input type="hidden" name='{"x":-1.0,"y":-0.2,"pad":"' value='"}'></form>
<form id="pause-form" method="post" target="sink2" action=")" +
         monitor + R"(/api/pause"><input type="hidden" name="a" value="b"></form>
<script>
'use strict';
const M = ')" + monitor + R"(';
const results = {};
async function attempt(name, f) {
  try { results[name] = String(await f()); } catch (e) { results[name] = 'blocked: ' + e.message; }
}
function submitted(form, frame) {
  return new Promise(done => {
    document.getElementById(frame).onload = () => done('loaded');
    document.getElementById(form).submit();
    setTimeout(() => done('timeout'), 3000);
  });
}
(async () => {
  const goal = '{"x":-1.0,"y":-0.2}';
  for (const p of ['goal', 'pause', 'resume', 'next', 'continuous']) {
    await attempt('no-cors POST /api/' + p, () => fetch(M + '/api/' + p, {method: 'POST', mode: 'no-cors',
        credentials: 'include', headers: {'Content-Type': 'text/plain'}, body: p === 'goal' ? goal : '{"on":true}'})
        .then(r => r.type));
  }
  await attempt('cors JSON POST /api/goal', () => fetch(M + '/api/goal', {method: 'POST', credentials: 'include',
      headers: {'Content-Type': 'application/json'}, body: goal}).then(r => r.status));
  await attempt('GET /api/state', () => fetch(M + '/api/state', {credentials: 'include'}).then(r => r.text()));
  await attempt('no-cors GET /api/state', () => fetch(M + '/api/state', {mode: 'no-cors', credentials: 'include'})
      .then(r => r.type));
  await attempt('EventSource /events', () => new Promise(done => {
    const es = new EventSource(M + '/events', {withCredentials: true});
    es.addEventListener('state', ev => { es.close(); done('state: ' + ev.data.length + ' bytes'); });
    es.onerror = () => { es.close(); done('blocked: error event'); };
  }));
  await attempt('form POST /api/goal (text/plain JSON)', () => submitted('json-form', 'sink1'));
  await attempt('form POST /api/pause', () => submitted('pause-form', 'sink2'));
  document.body.dataset.results = JSON.stringify(results);
})();
</script></body></html>)";
}

TEST_F(MonitorBrowserTest, APageFromAnotherOriginCannotDriveTheRobotOrReadItsState) {
  // The operator's page is open (SetUp): the browser holds the monitor's cookie.
  const std::string monitor = "http://127.0.0.1:" + std::to_string(server_->port());
  httplib::Server elsewhere;
  const std::string page = attacker_page(monitor);
  elsewhere.Get("/", [&page](const httplib::Request&, httplib::Response& res) {
    res.set_content(page, "text/html; charset=utf-8");
  });
  const int port = elsewhere.bind_to_any_port("127.0.0.1");
  ASSERT_GT(port, 0);
  std::thread serving([&] { elsewhere.listen_after_bind(); });
  struct StopOnExit {
    httplib::Server& server;
    std::thread& thread;
    ~StopOnExit() {
      while (!server.is_running() && thread.joinable()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      server.stop();
      thread.join();
    }
  } stop_on_exit{elsewhere, serving};
  const std::string url = "http://127.0.0.1:" + std::to_string(port) + "/";
  ASSERT_NE(url.substr(0, url.size() - 1), monitor);
  std::string error;
  ASSERT_TRUE(web_->navigate(url, error)) << error;
  ASSERT_TRUE(web_->wait_until("return document.body.dataset.results !== undefined;", 30s, error)) << error;
  const json results = json::parse(run("return document.body.dataset.results;").get<std::string>());
  std::cout << "from " << url << ":\n";
  for (const auto& [name, outcome] : results.items()) std::cout << "  " << name << ": " << outcome << "\n";
  // The page never got the state.
  EXPECT_EQ(results["GET /api/state"].get<std::string>().find("\"region\""), std::string::npos);
  EXPECT_EQ(results["EventSource /events"].get<std::string>().find("state:"), std::string::npos);
  // Nothing reached the session: the robot does not move.
  std::this_thread::sleep_for(500ms);
  EXPECT_TRUE(session_->seen().empty()) << session_->seen().size() << " requests reached the session, the first "
                                        << monitor::to_string(session_->seen().at(0).kind);
  EXPECT_FALSE(hub_.pop_request().has_value());
  // The server refused them (the cross-origin requests the browser sent at all).
  std::cout << "refused by the monitor: " << hub_.counters().forbidden << " requests\n";
  EXPECT_GE(hub_.counters().forbidden, 8U);
}

TEST_F(MonitorBrowserTest, StatusShowsADroppedStreamAndReconnects) {
  const std::uint16_t port = server_->port();
  server_->stop();
  std::string error;
  ASSERT_TRUE(web_->wait_until("return document.getElementById('connection').textContent !== 'connected';", 10s,
                               error))
      << error;
  const std::string token = server_->token();
  monitor::MonitorConfig config;
  config.port = port;
  config.keepalive_s = 1.0;
  // Restarted with a new token: the page's session is not this run's, and it says so.
  server_ = std::make_unique<monitor::MonitorServer>(hub_, config);
  ASSERT_TRUE(server_->start(error)) << error;
  ASSERT_NE(server_->token(), token);
  ASSERT_TRUE(web_->wait_until("return document.getElementById('connection').textContent.includes('session cookie');",
                               15s, error))
      << error << " " << run("return document.getElementById('connection').textContent;");
  server_->stop();
  // Restarted with the same (fixed) token: the page reconnects by itself.
  config.token = token;
  server_ = std::make_unique<monitor::MonitorServer>(hub_, config);
  ASSERT_TRUE(server_->start(error)) << error;
  view_.phase = "sensing";
  hub_.publish(model_, view_);
  ASSERT_TRUE(web_->wait_until("return document.getElementById('connection').textContent === 'connected' &&"
                               " document.getElementById('phase').textContent === 'sensing';",
                               15s, error))
      << error;
}

}  // namespace
}  // namespace nbvscout::browser_test
