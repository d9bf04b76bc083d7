// Issue 13, item 3: the monitor refuses every request that does not come
// from the operator's page or a script holding the run's token. Real
// loopback TCP against MonitorServer, a test thread playing the session:
// no cookie or token (401), a bad token (403), a foreign Host (DNS
// rebinding, 403), a foreign or missing Origin on a POST (403), a body that
// is not application/json (415), and the exact request of the issue. None
// of them may reach the session.
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "offboard/monitor/monitor_server.hpp"
#include "tests/offboard/monitor/session_player.hpp"

namespace nbvscout::monitor {
namespace {

using namespace std::chrono_literals;
using nlohmann::json;

RequestAnswer accept_all(const UserRequest& r) { return {true, std::string(to_string(r.kind)) + " ok"}; }

// The token the URL carries (http://host:port/?token=...), empty if none.
std::string token_of(const std::string& url) {
  std::smatch m;
  if (!std::regex_search(url, m, std::regex("[?&]token=([^&#]+)"))) return {};
  return m[1].str();
}

class MonitorAuthTest : public ::testing::Test {
 protected:
  void SetUp() override {
    MonitorConfig c;
    c.port = 0;
    c.answer_timeout_s = 1.0;
    c.keepalive_s = 0.2;
    server_ = std::make_unique<MonitorServer>(hub_, c);
    std::string error;
    ASSERT_TRUE(server_->start(error)) << error;
    token_ = token_of(server_->url());
    origin_ = "http://127.0.0.1:" + std::to_string(server_->port());
  }

  [[nodiscard]] httplib::Client client() const {
    httplib::Client c("127.0.0.1", server_->port());
    c.set_read_timeout(5, 0);
    c.set_connection_timeout(2, 0);
    return c;
  }
  [[nodiscard]] httplib::Headers with_token(httplib::Headers h = {}) const {
    h.emplace("Authorization", "token " + token_);
    return h;
  }
  // GET /?token=... and the session cookie it sets ("name=value"), empty if none.
  [[nodiscard]] std::string login() const {
    auto c = client();
    const auto r = c.Get(("/?token=" + token_).c_str());
    if (!r || r->status != 302) return {};
    const std::string set = r->get_header_value("Set-Cookie");
    return set.substr(0, set.find(';'));
  }

  MonitorHub hub_;
  std::unique_ptr<MonitorServer> server_;
  std::string token_;
  std::string origin_;
};

TEST_F(MonitorAuthTest, TheUrlCarriesARandom256BitToken) {
  EXPECT_TRUE(std::regex_match(token_, std::regex("[0-9a-f]{64}"))) << server_->url();
  MonitorHub other_hub;
  MonitorConfig c;
  c.port = 0;
  MonitorServer other(other_hub, c);
  std::string error;
  ASSERT_TRUE(other.start(error)) << error;
  EXPECT_NE(token_of(other.url()), token_);
}

TEST_F(MonitorAuthTest, NoCredentialsAre401AndReachNothing) {
  test::SessionPlayer session(hub_, accept_all);
  auto c = client();
  const auto state = c.Get("/api/state");
  ASSERT_TRUE(state);
  EXPECT_EQ(state->status, 401);
  EXPECT_EQ(state->body.find("\"region\""), std::string::npos) << "the state leaked";
  int events_status = 0;  // the status line only: an accepted stream would never end
  (void)c.Get(
      "/events", httplib::Headers{},
      [&](const httplib::Response& res) {
        events_status = res.status;
        return false;
      },
      [](const char*, std::size_t) { return false; });
  EXPECT_EQ(events_status, 401);
  const httplib::Headers same_origin{{"Origin", origin_}};
  for (const char* path : {"/api/pause", "/api/next", "/api/resume"}) {
    const auto r = c.Post(path, same_origin, "{}", "application/json");
    ASSERT_TRUE(r) << path;
    EXPECT_EQ(r->status, 401) << path;
  }
  const auto goal = c.Post("/api/goal", same_origin, R"({"x": 1, "y": 1})", "application/json");
  ASSERT_TRUE(goal);
  EXPECT_EQ(goal->status, 401);
  // The page itself asks for the token instead of showing the robot.
  const auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 401);
  EXPECT_NE(page->body.find("token"), std::string::npos);
  std::this_thread::sleep_for(100ms);
  EXPECT_TRUE(session.seen().empty());
}

TEST_F(MonitorAuthTest, ABadTokenOrCookieIs403) {
  test::SessionPlayer session(hub_, accept_all);
  auto c = client();
  const std::string wrong(64, 'a');
  const auto header = c.Get("/api/state", httplib::Headers{{"Authorization", "token " + wrong}});
  ASSERT_TRUE(header);
  EXPECT_EQ(header->status, 403);
  const auto url = c.Get(("/?token=" + wrong).c_str());
  ASSERT_TRUE(url);
  EXPECT_EQ(url->status, 403);
  EXPECT_FALSE(url->has_header("Set-Cookie"));
  const std::string cookie_name = login().substr(0, login().find('='));
  ASSERT_FALSE(cookie_name.empty());
  const auto cookie = c.Post("/api/pause", httplib::Headers{{"Cookie", cookie_name + "=" + wrong}, {"Origin", origin_}},
                             "{}", "application/json");
  ASSERT_TRUE(cookie);
  EXPECT_EQ(cookie->status, 403);
  std::this_thread::sleep_for(100ms);
  EXPECT_TRUE(session.seen().empty());
}

TEST_F(MonitorAuthTest, TheTokenUrlSetsAStrictHttpOnlyCookieAndRedirectsToTheCleanUrl) {
  test::SessionPlayer session(hub_, accept_all);
  auto c = client();
  const auto r = c.Get(("/?token=" + token_).c_str());
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 302);
  EXPECT_EQ(r->get_header_value("Location"), "/");
  const std::string set = r->get_header_value("Set-Cookie");
  EXPECT_NE(set.find("HttpOnly"), std::string::npos) << set;
  EXPECT_NE(set.find("SameSite=Strict"), std::string::npos) << set;
  EXPECT_NE(set.find("Path=/"), std::string::npos) << set;
  const std::string cookie = set.substr(0, set.find(';'));
  EXPECT_EQ(cookie.find(token_), std::string::npos) << "the cookie is not the token";
  const httplib::Headers session_headers{{"Cookie", cookie}};
  const auto page = c.Get("/", session_headers);
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("monitor.js"), std::string::npos);
  const auto state = c.Get("/api/state", session_headers);
  ASSERT_TRUE(state);
  EXPECT_EQ(state->status, 200);
  EXPECT_EQ(json::parse(state->body)["format"], "nbvscout-monitor");
  const auto pause =
      c.Post("/api/pause", httplib::Headers{{"Cookie", cookie}, {"Origin", origin_}}, "{}", "application/json");
  ASSERT_TRUE(pause);
  EXPECT_EQ(pause->status, 200) << pause->body;
  // A script with the token in a header needs no Origin.
  const auto next = c.Post("/api/next", with_token(), "", "application/json");
  ASSERT_TRUE(next);
  EXPECT_EQ(next->status, 200) << next->body;
  ASSERT_TRUE(session.wait_for(2, 2s));
  EXPECT_EQ(session.seen().at(0).kind, RequestKind::kPause);
  EXPECT_EQ(session.seen().at(1).kind, RequestKind::kPlanNext);
}

TEST_F(MonitorAuthTest, AForeignHostIs403) {
  auto c = client();
  for (const char* host : {"evil.example", "evil.example:80", "127.0.0.1.evil.example"}) {
    const auto state = c.Get("/api/state", with_token({{"Host", host}}));
    ASSERT_TRUE(state) << host;
    EXPECT_EQ(state->status, 403) << host;
    EXPECT_EQ(state->body.find("\"region\""), std::string::npos) << host;
    const auto page = c.Get(("/?token=" + token_).c_str(), httplib::Headers{{"Host", host}});
    ASSERT_TRUE(page) << host;
    EXPECT_EQ(page->status, 403) << host;
  }
  // The loopback names with the server's port are the operator's.
  const std::string port = std::to_string(server_->port());
  for (const std::string& host : {"127.0.0.1:" + port, "localhost:" + port, "[::1]:" + port}) {
    const auto state = c.Get("/api/state", with_token({{"Host", host}}));
    ASSERT_TRUE(state) << host;
    EXPECT_EQ(state->status, 200) << host;
  }
  const auto wrong_port = c.Get("/api/state", with_token({{"Host", "127.0.0.1:1"}}));
  ASSERT_TRUE(wrong_port);
  EXPECT_EQ(wrong_port->status, 403);
}

TEST_F(MonitorAuthTest, AForeignOrMissingOriginOnAPostIs403) {
  test::SessionPlayer session(hub_, accept_all);
  auto c = client();
  const std::string cookie = login();
  ASSERT_FALSE(cookie.empty());
  const std::string port = std::to_string(server_->port());
  const std::vector<std::string> origins{"http://evil.example", "http://127.0.0.1:1", "null",
                                        "https://127.0.0.1:" + port, "http://localhost:" + port};
  for (const std::string& origin : origins) {
    const auto with_cookie =
        c.Post("/api/goal", httplib::Headers{{"Cookie", cookie}, {"Origin", origin}}, R"({"x": 1, "y": 1})",
               "application/json");
    ASSERT_TRUE(with_cookie) << origin;
    EXPECT_EQ(with_cookie->status, 403) << origin;
    const auto with_header = c.Post("/api/goal", with_token({{"Origin", origin}}), R"({"x": 1, "y": 1})",
                                    "application/json");
    ASSERT_TRUE(with_header) << origin;
    EXPECT_EQ(with_header->status, 403) << origin;
  }
  // A cookie without an Origin: not a browser's fetch of the page.
  const auto bare = c.Post("/api/pause", httplib::Headers{{"Cookie", cookie}}, "{}", "application/json");
  ASSERT_TRUE(bare);
  EXPECT_EQ(bare->status, 403);
  // A foreign Origin on a GET is refused too (a cross-origin fetch with credentials).
  const auto get = c.Get("/api/state", httplib::Headers{{"Cookie", cookie}, {"Origin", "http://evil.example"}});
  ASSERT_TRUE(get);
  EXPECT_EQ(get->status, 403);
  std::this_thread::sleep_for(100ms);
  EXPECT_TRUE(session.seen().empty());
}

TEST_F(MonitorAuthTest, ABodyThatIsNotJsonIs415) {
  test::SessionPlayer session(hub_, accept_all);
  auto c = client();
  for (const char* type : {"text/plain", "application/x-www-form-urlencoded", "multipart/form-data; boundary=x",
                           "application/jsonp", ""}) {
    const auto r = c.Post("/api/goal", with_token({{"Origin", origin_}}), R"({"x": 1, "y": 1})", type);
    ASSERT_TRUE(r) << type;
    EXPECT_EQ(r->status, 415) << type;
    const auto pause = c.Post("/api/pause", with_token(), "{}", type);
    ASSERT_TRUE(pause) << type;
    EXPECT_EQ(pause->status, 415) << type;
  }
  const auto charset =
      c.Post("/api/goal", with_token({{"Origin", origin_}}), R"({"x": 1, "y": 1})", "application/json; charset=utf-8");
  ASSERT_TRUE(charset);
  EXPECT_EQ(charset->status, 200) << charset->body;
  ASSERT_TRUE(session.wait_for(1, 2s));
  EXPECT_EQ(session.seen().size(), 1U);
}

// curl -X POST -H 'Content-Type: text/plain' -H 'Origin: http://evil.example'
//      --data '{"x":-1.0,"y":-0.2}' http://127.0.0.1:PORT/api/goal
TEST_F(MonitorAuthTest, TheIssuesCurlRequestIsRefusedAndNoGoalReachesTheSession) {
  test::SessionPlayer session(hub_, accept_all);
  auto c = client();
  const auto r = c.Post("/api/goal", httplib::Headers{{"Origin", "http://evil.example"}}, R"({"x":-1.0,"y":-0.2})",
                        "text/plain");
  ASSERT_TRUE(r);
  EXPECT_GE(r->status, 400);
  EXPECT_LT(r->status, 500);
  EXPECT_NE(r->status, 404);
  for (const char* path : {"/api/pause", "/api/resume", "/api/next"}) {
    const auto b = c.Post(path, httplib::Headers{{"Origin", "http://evil.example"}}, "", "text/plain");
    ASSERT_TRUE(b) << path;
    EXPECT_GE(b->status, 400) << path;
    EXPECT_LT(b->status, 500) << path;
  }
  std::this_thread::sleep_for(200ms);
  EXPECT_TRUE(session.seen().empty()) << "a request reached the session";
  EXPECT_FALSE(hub_.pop_request().has_value());
}

}  // namespace
}  // namespace nbvscout::monitor
