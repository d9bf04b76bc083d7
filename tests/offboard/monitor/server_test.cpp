#include <gtest/gtest.h>
#include <httplib.h>

#include <atomic>
#include <chrono>
#include <nlohmann/json.hpp>
#include <thread>

#include "offboard/monitor/monitor_server.hpp"
#include "tests/offboard/monitor/session_player.hpp"
#include "tests/offboard/monitor/tiny_model.hpp"

namespace nbvscout::monitor {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

// Accepts goals inside the tiny model's room, refuses the rest.
RequestAnswer room_rule(const UserRequest& r) {
  if (r.kind == RequestKind::kGoTo) {
    if (r.goal.x > 0.0 && r.goal.x < 4.0 && r.goal.y > 0.0 && r.goal.y < 3.0) return {true, "going there"};
    return {false, "outside the safe region"};
  }
  return {true, std::string(to_string(r.kind)) + " ok"};
}

// Any free loopback port, short timeouts.
MonitorConfig test_config() {
  MonitorConfig c;
  c.port = 0;
  c.answer_timeout_s = 0.5;
  c.keepalive_s = 0.2;
  return c;
}

class MonitorServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    std::string error;
    ASSERT_TRUE(server_.start(error)) << error;
    ASSERT_NE(server_.port(), 0);
  }

  MonitorHub hub_;
  MonitorServer server_{hub_, test_config()};
};

// The client needs the port and the token, known only after start(): made
// per test. It is a script: the token goes in the Authorization header.
httplib::Client client_for(const MonitorServer& s) {
  httplib::Client c("127.0.0.1", s.port());
  c.set_default_headers({{"Authorization", "token " + s.token()}});
  c.set_read_timeout(5, 0);
  c.set_connection_timeout(2, 0);
  return c;
}

TEST_F(MonitorServerTest, ServesThePageAndItsAssets) {
  auto c = client_for(server_);
  const auto page = c.Get("/");
  ASSERT_TRUE(page) << httplib::to_string(page.error());
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->get_header_value("Content-Type").find("text/html"), std::string::npos);
  EXPECT_NE(page->body.find("monitor.js"), std::string::npos);
  const auto js = c.Get("/monitor.js");
  ASSERT_TRUE(js);
  EXPECT_EQ(js->status, 200);
  EXPECT_NE(js->get_header_value("Content-Type").find("javascript"), std::string::npos);
  EXPECT_NE(js->body.find("EventSource"), std::string::npos);
  const auto css = c.Get("/monitor.css");
  ASSERT_TRUE(css);
  EXPECT_EQ(css->status, 200);
  const auto missing = c.Get("/nothing-here");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  const auto not_a_dot = c.Get("/monitorXjs");
  ASSERT_TRUE(not_a_dot);
  EXPECT_EQ(not_a_dot->status, 404);
}

TEST_F(MonitorServerTest, StateIsTheLatestPublished) {
  auto c = client_for(server_);
  auto r = c.Get("/api/state");
  ASSERT_TRUE(r);
  EXPECT_EQ(json::parse(r->body)["seq"], 0);
  MonitorView v;
  v.phase = "planning";
  v.robot = {1.0, 2.0, 0.0};
  hub_.publish(test::tiny_model(), v);
  r = c.Get("/api/state");
  ASSERT_TRUE(r);
  const json j = json::parse(r->body);
  EXPECT_EQ(j["seq"], 1);
  EXPECT_EQ(j["phase"], "planning");
  EXPECT_NEAR(j["robot"]["y"].get<double>(), 2.0, 1e-9);
  EXPECT_EQ(j["region"][0]["labels"], "SSSF");
}

TEST_F(MonitorServerTest, GoalAcceptedAndRefused) {
  test::SessionPlayer session(hub_, room_rule);
  auto c = client_for(server_);
  auto r = c.Post("/api/goal", R"({"x": 1.5, "y": 2.25})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  json j = json::parse(r->body);
  EXPECT_TRUE(j["accepted"].get<bool>());
  EXPECT_EQ(j["message"], "going there");
  r = c.Post("/api/goal", R"({"x": 9.0, "y": 2.0})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 409);
  j = json::parse(r->body);
  EXPECT_FALSE(j["accepted"].get<bool>());
  EXPECT_EQ(j["message"], "outside the safe region");
  const auto seen = session.seen();
  ASSERT_EQ(seen.size(), 2U);
  EXPECT_EQ(seen[0].kind, RequestKind::kGoTo);
  EXPECT_NEAR(seen[0].goal.x, 1.5, 1e-12);
  EXPECT_NEAR(seen[0].goal.y, 2.25, 1e-12);
  EXPECT_NEAR(seen[1].goal.x, 9.0, 1e-12);
  EXPECT_EQ(hub_.counters().refused, 1U);
}

TEST_F(MonitorServerTest, EveryButtonReachesTheSession) {
  test::SessionPlayer session(hub_, room_rule);
  auto c = client_for(server_);
  for (const char* path : {"/api/next", "/api/pause", "/api/resume"}) {
    const auto r = c.Post(path, "", "application/json");
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 200) << path;
  }
  const auto r = c.Post("/api/continuous", R"({"on": true})", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  const auto seen = session.seen();
  ASSERT_EQ(seen.size(), 4U);
  EXPECT_EQ(seen[0].kind, RequestKind::kPlanNext);
  EXPECT_EQ(seen[1].kind, RequestKind::kPause);
  EXPECT_EQ(seen[2].kind, RequestKind::kResume);
  EXPECT_EQ(seen[3].kind, RequestKind::kContinuous);
  EXPECT_TRUE(seen[3].on);
}

TEST_F(MonitorServerTest, BadBodiesAre400WithAReason) {
  test::SessionPlayer session(hub_, room_rule);
  auto c = client_for(server_);
  struct Case {
    const char* path;
    const char* body;
    const char* reason;
  };
  for (const Case& k : {Case{"/api/goal", "{x: 1", "not valid JSON"}, Case{"/api/goal", "[1, 2]", "JSON object"},
                        Case{"/api/goal", R"({"x": 1})", "\"y\""}, Case{"/api/goal", R"({"x": "a", "y": 1})", "\"x\""},
                        Case{"/api/continuous", R"({"on": 1})", "\"on\""}}) {
    const auto r = c.Post(k.path, k.body, "application/json");
    ASSERT_TRUE(r) << k.body;
    EXPECT_EQ(r->status, 400) << k.body;
    const json j = json::parse(r->body);
    EXPECT_FALSE(j["accepted"].get<bool>());
    EXPECT_NE(j["message"].get<std::string>().find(k.reason), std::string::npos) << j["message"];
  }
  EXPECT_EQ(hub_.counters().bad_requests, 5U);
  EXPECT_TRUE(session.seen().empty());
  // The server survives: a good request still works.
  const auto ok = c.Post("/api/goal", R"({"x": 1, "y": 1})", "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
}

TEST_F(MonitorServerTest, NoSessionAnswerIs503) {
  auto c = client_for(server_);
  const auto r = c.Post("/api/next", "", "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 503);
  EXPECT_NE(json::parse(r->body)["message"].get<std::string>().find("no answer"), std::string::npos);
  EXPECT_FALSE(hub_.pop_request().has_value());
}

TEST_F(MonitorServerTest, EventStreamDeliversPublishedStates) {
  std::atomic<bool> got_initial{false};
  std::string buffer;
  std::atomic<bool> got_published{false};
  std::thread reader([&] {
    auto c = client_for(server_);
    (void)c.Get("/events", [&](const char* data, std::size_t n) {
      buffer.append(data, n);
      if (buffer.find("\"seq\":0") != std::string::npos) got_initial = true;
      if (buffer.find("\"phase\":\"sensing\"") != std::string::npos) {
        got_published = true;
        return false;
      }
      return true;
    });
  });
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!got_initial && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
  ASSERT_TRUE(got_initial);
  EXPECT_EQ(hub_.counters().clients, 1U);
  MonitorView v;
  v.phase = "sensing";
  hub_.publish(test::tiny_model(), v);
  reader.join();
  EXPECT_TRUE(got_published);
  EXPECT_NE(buffer.find("event: state\ndata: {"), std::string::npos);
  // The server counts an event after its write returns, which may be after
  // the client has read it.
  const auto counted = std::chrono::steady_clock::now() + 5s;
  while (hub_.counters().events_sent < 2 && std::chrono::steady_clock::now() < counted) {
    std::this_thread::sleep_for(1ms);
  }
  EXPECT_EQ(hub_.counters().events_sent, 2U);
}

TEST_F(MonitorServerTest, EventStreamAfterABurstEndsWithTheNewestInOrder) {
  std::atomic<bool> connected{false};
  std::string buffer;
  std::thread reader([&] {
    auto c = client_for(server_);
    (void)c.Get("/events", [&](const char* data, std::size_t n) {
      connected = true;
      buffer.append(data, n);
      return buffer.find("\"seq\":300,") == std::string::npos;
    });
  });
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!connected && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
  ASSERT_TRUE(connected);
  const layout::LayoutModel model = test::tiny_model();
  MonitorView v;
  for (int i = 1; i <= 300; ++i) {
    v.views = static_cast<std::size_t>(i);
    hub_.publish(model, v);
  }
  reader.join();
  EXPECT_NE(buffer.find("\"seq\":300,"), std::string::npos);
  // Never more events than states and sequence numbers only grow (that a
  // slow stream skips states is shown on the hub itself, where it is
  // deterministic: MonitorHub.StreamsAreCoalescedToTheNewestState).
  std::size_t events = 0;
  long long last = -1;
  for (std::size_t at = buffer.find("\"seq\":"); at != std::string::npos; at = buffer.find("\"seq\":", at + 1)) {
    const long long seq = std::stoll(buffer.substr(at + 6));
    EXPECT_GT(seq, last);
    last = seq;
    ++events;
  }
  EXPECT_LE(events, 301U);
  EXPECT_LE(hub_.counters().events_sent, 301U);
}

TEST_F(MonitorServerTest, StopEndsAnOpenEventStream) {
  std::atomic<bool> connected{false};
  std::thread reader([&] {
    auto c = client_for(server_);
    (void)c.Get("/events", [&](const char*, std::size_t) {
      connected = true;
      return true;
    });
  });
  const auto deadline = std::chrono::steady_clock::now() + 5s;
  while (!connected && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(5ms);
  ASSERT_TRUE(connected);
  const auto t0 = std::chrono::steady_clock::now();
  server_.stop();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, 3s);
  reader.join();
  EXPECT_EQ(hub_.counters().clients, 0U);
}

TEST(MonitorServerStart, BusyPortIsAnError) {
  MonitorHub hub;
  MonitorConfig config;
  config.port = 0;
  MonitorServer first(hub, config);
  std::string error;
  ASSERT_TRUE(first.start(error)) << error;
  config.port = first.port();
  MonitorServer second(hub, config);
  EXPECT_FALSE(second.start(error));
  EXPECT_NE(error.find(std::to_string(first.port())), std::string::npos);
}

}  // namespace
}  // namespace nbvscout::monitor
