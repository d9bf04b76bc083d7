// Issue 13, item 7: open monitor pages must not lock the buttons out, and a
// click whose client has given up must never be carried out later. Real
// loopback TCP: more /events streams than the server has workers, then a
// POST; and a POST queued behind connections that hold every worker, whose
// client's deadline passes before a worker reads it.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "offboard/monitor/monitor_server.hpp"
#include "tests/offboard/monitor/session_player.hpp"

namespace nbvscout::monitor {
namespace {

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

RequestAnswer accept_all(const UserRequest& r) { return {true, std::string(to_string(r.kind)) + " ok"}; }

std::string token_of(const std::string& url) {
  std::smatch m;
  if (!std::regex_search(url, m, std::regex("[?&]token=([^&#]+)"))) return {};
  return m[1].str();
}

// A TCP connection to the server that sends nothing: it holds a worker
// until the server's read timeout or until it is closed.
class IdleConnection {
 public:
  explicit IdleConnection(std::uint16_t port) : fd_(::socket(AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0)) {
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    connected_ = fd_ >= 0 && ::connect(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof(a)) == 0;
  }
  ~IdleConnection() {
    if (fd_ >= 0) ::close(fd_);
  }
  IdleConnection(const IdleConnection&) = delete;
  IdleConnection& operator=(const IdleConnection&) = delete;
  [[nodiscard]] bool connected() const noexcept { return connected_; }

 private:
  int fd_;
  bool connected_ = false;
};

MonitorConfig small_config() {
  MonitorConfig c;
  c.port = 0;
  c.threads = 2;
  c.max_event_streams = 2;
  c.answer_timeout_s = 3.0;
  c.keepalive_s = 0.2;
  return c;
}

TEST(MonitorLoad, MoreEventStreamsThanWorkersLeaveTheButtonsAnswering) {
  MonitorHub hub;
  const MonitorConfig config = small_config();
  MonitorServer server(hub, config);
  std::string error;
  ASSERT_TRUE(server.start(error)) << error;
  const std::string token = token_of(server.url());
  test::SessionPlayer session(hub, accept_all);
  // Twice as many streams as the server has threads in all.
  const std::size_t streams = 2 * (config.threads + config.max_event_streams) + 2;
  std::atomic<bool> done{false};
  std::atomic<std::size_t> streaming{0};
  std::atomic<std::size_t> refused{0};
  std::vector<std::thread> readers;
  struct JoinAll {  // also when an assertion returns early
    std::atomic<bool>& done;
    std::vector<std::thread>& threads;
    ~JoinAll() {
      done = true;
      for (auto& t : threads) t.join();
    }
  } join_all{done, readers};
  for (std::size_t i = 0; i < streams; ++i) {
    readers.emplace_back([&] {
      httplib::Client c("127.0.0.1", server.port());
      c.set_read_timeout(1, 0);
      bool counted = false;
      while (!done) {
        const auto r = c.Get("/events", httplib::Headers{{"Authorization", "token " + token}},
                             [&](const httplib::Response& res) {
                               if (res.status == 503) ++refused;
                               return res.status == 200;
                             },
                             [&](const char*, std::size_t) {
                               if (!counted) {
                                 counted = true;
                                 ++streaming;
                               }
                               return !done.load();
                             });
        if (counted || done) break;
        std::this_thread::sleep_for(50ms);
      }
    });
  }
  std::this_thread::sleep_for(800ms);
  httplib::Client c("127.0.0.1", server.port());
  c.set_read_timeout(2, 0);
  const auto t0 = Clock::now();
  const auto pause = c.Post("/api/pause", httplib::Headers{{"Authorization", "token " + token}}, "{}",
                            "application/json");
  const double took_s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::cout << "streams open " << streaming.load() << " of " << streams << " asked (" << refused.load()
            << " answers 503); POST answered in " << took_s << " s\n";
  ASSERT_TRUE(pause) << "no answer to the POST with " << streams << " event streams open";
  EXPECT_EQ(pause->status, 200);
  EXPECT_LT(took_s, 1.0);
  EXPECT_LE(hub.counters().clients, config.max_event_streams);
  EXPECT_GT(refused.load(), 0U) << "beyond max_event_streams a stream gets 503";
}

TEST(MonitorLoad, AClickWhoseClientGaveUpIsNeverCarriedOut) {
  MonitorHub hub;
  const MonitorConfig config = small_config();
  MonitorServer server(hub, config);
  std::string error;
  ASSERT_TRUE(server.start(error)) << error;
  const std::string token = token_of(server.url());
  test::SessionPlayer session(hub, accept_all);
  // Every worker is held by a connection that sends nothing.
  std::vector<std::unique_ptr<IdleConnection>> idle;
  for (int i = 0; i < 24; ++i) {
    idle.push_back(std::make_unique<IdleConnection>(server.port()));
    ASSERT_TRUE(idle.back()->connected());
  }
  std::this_thread::sleep_for(300ms);
  // The client waits 1 s (and says so), then gives up.
  std::thread click([&] {
    httplib::Client c("127.0.0.1", server.port());
    c.set_read_timeout(1, 0);
    const auto r = c.Post("/api/pause", httplib::Headers{{"Authorization", "token " + token}, {"Prefer", "wait=1"}},
                          "{}", "application/json");
    EXPECT_FALSE(r) << "answered " << r->status << " while every worker was held";
  });
  click.join();
  // 2 s after the click (within answer_timeout_s, past the client's own
  // deadline) the workers come free and read it.
  std::this_thread::sleep_for(1s);
  idle.clear();
  std::this_thread::sleep_for(1500ms);
  EXPECT_TRUE(session.seen().empty()) << "the session carried out a click its client had given up on";
  EXPECT_FALSE(hub.pop_request().has_value());
  EXPECT_EQ(hub.counters().expired, 1U);
  // The server works again at once.
  httplib::Client c("127.0.0.1", server.port());
  c.set_read_timeout(2, 0);
  const auto next = c.Post("/api/next", httplib::Headers{{"Authorization", "token " + token}}, "{}",
                           "application/json");
  ASSERT_TRUE(next);
  EXPECT_EQ(next->status, 200);
  server.stop();
}

TEST(MonitorLoad, AClickQueuedLongerThanTheAnswerTimeoutIsDropped) {
  MonitorHub hub;
  MonitorConfig config = small_config();
  config.answer_timeout_s = 0.5;
  MonitorServer server(hub, config);
  std::string error;
  ASSERT_TRUE(server.start(error)) << error;
  const std::string token = token_of(server.url());
  test::SessionPlayer session(hub, accept_all);
  std::vector<std::unique_ptr<IdleConnection>> idle;
  for (int i = 0; i < 24; ++i) idle.push_back(std::make_unique<IdleConnection>(server.port()));
  std::this_thread::sleep_for(300ms);
  std::optional<httplib::Result> answer;
  std::thread click([&] {
    httplib::Client c("127.0.0.1", server.port());
    c.set_read_timeout(5, 0);
    answer = c.Post("/api/goal", httplib::Headers{{"Authorization", "token " + token}}, R"({"x": 1, "y": 2})",
                    "application/json");
  });
  std::this_thread::sleep_for(1500ms);
  idle.clear();
  click.join();
  ASSERT_TRUE(answer && *answer);
  EXPECT_EQ((*answer)->status, 503) << (*answer)->body;
  std::this_thread::sleep_for(300ms);
  EXPECT_TRUE(session.seen().empty()) << "the session carried out a click after the 503 was due";
  EXPECT_EQ(hub.counters().expired, 1U);
  server.stop();
}

}  // namespace
}  // namespace nbvscout::monitor
