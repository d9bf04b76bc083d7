#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "offboard/monitor/monitor_config.hpp"
#include "offboard/monitor/monitor_hub.hpp"
#include "offboard/monitor/state_json.hpp"
#include "tests/offboard/monitor/tiny_model.hpp"

namespace nbvscout::monitor {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

MonitorView tiny_view() {
  MonitorView v;
  v.robot = {1.0, 1.5, 0.5};
  v.trail = {{0.5, 1.5}, {1.0, 1.5}};
  v.sensing_positions = {{0.5, 1.5}};
  v.planned_path = {{1.0, 1.5}, {2.5, 1.0}};
  v.goal = core::Vec2{2.5, 1.0};
  v.candidates = {{2.5, 1.0, 3.0, 0.9}, {3.0, 2.5, 1.0, 0.2}};
  v.views = 1;
  v.path_m = 0.5;
  v.free_edges_left = 1;
  v.closed_edges.push_back({{0.0, 3.0}, {0.0, 2.0}, "grazing"});
  v.loop_closures.push_back({{0.5, 1.5}, {3.25, 2.0}});
  v.optimisations = 2;
  v.graph_shift_m = 0.0625;
  v.longest_free_edge_m = 3.0;
  v.phase = "driving";
  v.robot_connected = true;
  v.protective_stop = true;
  v.protective_stops = 3;
  v.message = "merged view 1";
  return v;
}

TEST(StateJson, CarriesTheModelAndTheViewInMetres) {
  const json j = json::parse(monitor_state_json(test::tiny_model(), tiny_view(), 7));
  EXPECT_EQ(j["format"], "nbvscout-monitor");
  EXPECT_EQ(j["seq"], 7);
  ASSERT_EQ(j["region"].size(), 1U);
  const json& ring = j["region"][0];
  ASSERT_EQ(ring["points"].size(), 4U);
  EXPECT_NEAR(ring["points"][1][0].get<double>(), 4.0, 1e-9);
  EXPECT_NEAR(ring["points"][1][1].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(ring["points"][2][0].get<double>(), 4.0, 1e-9);
  EXPECT_NEAR(ring["points"][2][1].get<double>(), 3.0, 1e-9);
  EXPECT_EQ(ring["labels"], "SSSF");
  ASSERT_EQ(j["small_objects"].size(), 1U);
  EXPECT_NEAR(j["small_objects"][0]["x"].get<double>(), 1.5, 1e-9);
  EXPECT_NEAR(j["small_objects"][0]["radius_m"].get<double>(), 0.05, 1e-9);
  ASSERT_EQ(j["transients"].size(), 1U);
  EXPECT_NEAR(j["transients"][0][1][0].get<double>(), 3.5, 1e-9);
  EXPECT_NEAR(j["robot"]["x"].get<double>(), 1.0, 1e-9);
  EXPECT_NEAR(j["robot"]["theta"].get<double>(), 0.5, 1e-9);
  EXPECT_EQ(j["trail"].size(), 2U);
  EXPECT_NEAR(j["goal"]["x"].get<double>(), 2.5, 1e-9);
  ASSERT_EQ(j["candidates"].size(), 2U);
  EXPECT_NEAR(j["candidates"][0][2].get<double>(), 3.0, 1e-9);
  EXPECT_NEAR(j["candidates"][1][3].get<double>(), 0.2, 1e-9);
  EXPECT_EQ(j["free_edges"]["count"], 1);
  ASSERT_EQ(j["free_edges"]["closed"].size(), 1U);
  EXPECT_NEAR(j["free_edges"]["closed"][0]["a"][1].get<double>(), 3.0, 1e-9);
  EXPECT_NEAR(j["free_edges"]["closed"][0]["b"][1].get<double>(), 2.0, 1e-9);
  EXPECT_EQ(j["free_edges"]["closed"][0]["reason"], "grazing");
  ASSERT_EQ(j["graph"]["loops"].size(), 1U);
  EXPECT_NEAR(j["graph"]["loops"][0][2].get<double>(), 3.25, 1e-9);
  EXPECT_NEAR(j["graph"]["loops"][0][3].get<double>(), 2.0, 1e-9);
  EXPECT_EQ(j["graph"]["optimisations"], 2);
  EXPECT_NEAR(j["graph"]["max_shift_m"].get<double>(), 0.0625, 1e-12);
  EXPECT_EQ(j["phase"], "driving");
  EXPECT_TRUE(j["robot_connected"].get<bool>());
  EXPECT_TRUE(j["protective_stop"]["active"].get<bool>());
  EXPECT_EQ(j["protective_stop"]["count"], 3);
  // Bounds: the room, the small object's radius, everything else inside.
  ASSERT_TRUE(j["bounds"].is_array());
  EXPECT_NEAR(j["bounds"][0].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(j["bounds"][1].get<double>(), 0.0, 1e-9);
  EXPECT_NEAR(j["bounds"][2].get<double>(), 4.0, 1e-9);
  EXPECT_NEAR(j["bounds"][3].get<double>(), 3.0, 1e-9);
}

TEST(StateJson, EmptyModelHasNoBoundsAndNoGoal) {
  MonitorView v;
  v.robot = {std::nan(""), 0.0, 0.0};  // a NaN never reaches the page
  const layout::LayoutModel empty;
  const json j = json::parse(monitor_state_json(empty, v, 0));
  EXPECT_TRUE(j["region"].empty());
  EXPECT_TRUE(j["goal"].is_null());
  EXPECT_TRUE(j["bounds"].is_null());
  EXPECT_TRUE(j["robot"]["x"].is_number());
  EXPECT_EQ(j["phase"], "waiting-for-robot");
}

TEST(StateJson, NoGroundTruthAndBadUtf8Message) {
  MonitorView v;
  v.message = "bad \xff byte";
  const layout::LayoutModel empty;
  const json j = json::parse(monitor_state_json(empty, v, 0));
  EXPECT_FALSE(j.contains("coverage"));  // the NBV process knows no ground truth
  EXPECT_NE(j["message"].get<std::string>().find("bad"), std::string::npos);
}

TEST(MonitorHub, StartsWithTheDefaultState) {
  MonitorHub hub;
  std::uint64_t seq = 99;
  const json j = json::parse(hub.state(&seq));
  EXPECT_EQ(seq, 0U);
  EXPECT_EQ(j["phase"], "waiting-for-robot");
}

TEST(MonitorHub, RequestAnswerRoundTrip) {
  MonitorHub hub;
  std::thread session([&] {
    for (int i = 0; i < 2; ++i) {
      std::optional<UserRequest> r;
      while (!(r = hub.pop_request())) std::this_thread::sleep_for(1ms);
      if (r->kind == RequestKind::kGoTo) {
        EXPECT_NEAR(r->goal.x, 1.25, 1e-12);
        EXPECT_NEAR(r->goal.y, -0.5, 1e-12);
        EXPECT_TRUE(hub.answer(r->id, true, "going"));
      } else {
        EXPECT_TRUE(hub.answer(r->id, false, "no"));
      }
    }
  });
  UserRequest go;
  go.kind = RequestKind::kGoTo;
  go.goal = {1.25, -0.5};
  const auto a = hub.submit(go, 5s);
  UserRequest pause;
  pause.kind = RequestKind::kPause;
  const auto b = hub.submit(pause, 5s);
  session.join();
  ASSERT_TRUE(a.has_value());
  EXPECT_TRUE(a->accepted);
  EXPECT_EQ(a->message, "going");
  ASSERT_TRUE(b.has_value());
  EXPECT_FALSE(b->accepted);
  const MonitorCounters c = hub.counters();
  EXPECT_EQ(c.requests, 2U);
  EXPECT_EQ(c.refused, 1U);
  EXPECT_EQ(c.unanswered, 0U);
}

TEST(MonitorHub, UnansweredRequestTimesOutAndIsWithdrawn) {
  MonitorHub hub;
  UserRequest r;
  r.kind = RequestKind::kPlanNext;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(hub.submit(r, 100ms).has_value());
  EXPECT_GE(std::chrono::steady_clock::now() - t0, 100ms);
  EXPECT_FALSE(hub.pop_request().has_value());  // the session never sees it
  EXPECT_FALSE(hub.answer(1, true, "late"));    // and a late answer is dropped
  EXPECT_EQ(hub.counters().unanswered, 1U);
}

TEST(MonitorHub, PoppedButUnansweredRequestTimesOut) {
  MonitorHub hub;
  std::atomic<std::uint64_t> id{0};
  std::thread session([&] {
    std::optional<UserRequest> r;
    while (!(r = hub.pop_request())) std::this_thread::sleep_for(1ms);
    id = r->id;
  });
  UserRequest r;
  EXPECT_FALSE(hub.submit(r, 200ms).has_value());
  session.join();
  EXPECT_FALSE(hub.answer(id, true, "too late"));
}

TEST(MonitorHub, FullQueueRefusesAtOnce) {
  MonitorHub hub(1);
  std::thread first([&] {
    UserRequest r;
    EXPECT_FALSE(hub.submit(r, 300ms).has_value());
  });
  while (hub.counters().requests == 0) std::this_thread::sleep_for(1ms);
  const auto t0 = std::chrono::steady_clock::now();
  UserRequest r;
  EXPECT_FALSE(hub.submit(r, 2s).has_value());
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 1s);  // not a timeout: refused at once
  first.join();
  EXPECT_EQ(hub.counters().requests, 1U);
  EXPECT_EQ(hub.counters().unanswered, 2U);
}

TEST(MonitorHub, StreamsAreCoalescedToTheNewestState) {
  MonitorHub hub;
  const layout::LayoutModel model = test::tiny_model();
  MonitorView v;
  for (int i = 1; i <= 5; ++i) {
    v.views = static_cast<std::size_t>(i);
    hub.publish(model, v);
  }
  const std::atomic<bool> cancel{false};
  std::string state;
  std::uint64_t seq = 0;
  ASSERT_TRUE(hub.wait_for_state(0, 1s, cancel, state, seq));
  EXPECT_EQ(seq, 5U);
  EXPECT_EQ(json::parse(state)["views"], 5);
  // Nothing newer: the wait times out.
  EXPECT_FALSE(hub.wait_for_state(5, 50ms, cancel, state, seq));
  EXPECT_EQ(hub.counters().publishes, 5U);
}

TEST(MonitorHub, PublishWakesAWaitingStream) {
  MonitorHub hub;
  const std::atomic<bool> cancel{false};
  std::uint64_t seq = 0;
  std::string state;
  std::thread publisher([&] {
    std::this_thread::sleep_for(50ms);
    MonitorView v;
    v.phase = "sensing";
    hub.publish(test::tiny_model(), v);
  });
  EXPECT_TRUE(hub.wait_for_state(0, 5s, cancel, state, seq));
  publisher.join();
  EXPECT_EQ(seq, 1U);
  EXPECT_EQ(json::parse(state)["phase"], "sensing");
}

TEST(MonitorHub, CancelWakesAWaitingStream) {
  MonitorHub hub;
  std::atomic<bool> cancel{false};
  std::thread stopper([&] {
    std::this_thread::sleep_for(50ms);
    cancel = true;
    hub.wake_streams();
  });
  std::string state;
  std::uint64_t seq = 0;
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(hub.wait_for_state(0, 10s, cancel, state, seq));
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 5s);
  stopper.join();
}

TEST(MonitorConfig, DefaultsValuesAndErrors) {
  std::string error;
  const auto d = parse_monitor_config("", error);
  ASSERT_TRUE(d.has_value()) << error;
  EXPECT_EQ(d->host, "127.0.0.1");
  EXPECT_EQ(d->port, 8080);
  const auto c = parse_monitor_config("host: 0.0.0.0\nport: 0\nanswer_timeout_s: 0.5\nthreads: 4\n", error);
  ASSERT_TRUE(c.has_value()) << error;
  EXPECT_EQ(c->host, "0.0.0.0");
  EXPECT_EQ(c->port, 0);
  EXPECT_NEAR(c->answer_timeout_s, 0.5, 1e-12);
  EXPECT_EQ(c->threads, 4U);
  EXPECT_FALSE(parse_monitor_config("prot: 80\n", error).has_value());
  EXPECT_NE(error.find("prot"), std::string::npos);
  EXPECT_FALSE(parse_monitor_config("port: 70000\n", error).has_value());
  EXPECT_NE(error.find("port"), std::string::npos);
  EXPECT_FALSE(parse_monitor_config("answer_timeout_s: -1\n", error).has_value());
  EXPECT_FALSE(parse_monitor_config("port: [1\n", error).has_value());
  EXPECT_FALSE(parse_monitor_config("- a\n", error).has_value());
}

}  // namespace
}  // namespace nbvscout::monitor
