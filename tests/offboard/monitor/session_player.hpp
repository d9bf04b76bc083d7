// SessionPlayer: a test thread playing the NBV session's side of
// MonitorHub: it pops every request, records it, and answers with a
// caller-chosen rule (accept goals inside a rectangle, say).
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "offboard/monitor/monitor_hub.hpp"

namespace nbvscout::monitor::test {

class SessionPlayer {
 public:
  using Rule = std::function<RequestAnswer(const UserRequest&)>;

  SessionPlayer(MonitorHub& hub, Rule rule) : hub_(hub), rule_(std::move(rule)), thread_([this] { run(); }) {}
  ~SessionPlayer() {
    done_ = true;
    thread_.join();
  }
  SessionPlayer(const SessionPlayer&) = delete;
  SessionPlayer& operator=(const SessionPlayer&) = delete;

  [[nodiscard]] std::vector<UserRequest> seen() const {
    const std::lock_guard lock(mutex_);
    return seen_;
  }
  // Waits (bounded) until at least n requests were seen.
  [[nodiscard]] bool wait_for(std::size_t n, std::chrono::milliseconds timeout) const {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < deadline) {
      if (seen().size() >= n) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return false;
  }

 private:
  void run() {
    while (!done_) {
      if (auto r = hub_.pop_request()) {
        RequestAnswer a = rule_(*r);
        {
          const std::lock_guard lock(mutex_);
          seen_.push_back(*r);
        }
        (void)hub_.answer(r->id, a.accepted, std::move(a.message));
      } else {
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
      }
    }
  }

  MonitorHub& hub_;
  Rule rule_;
  mutable std::mutex mutex_;
  std::vector<UserRequest> seen_;
  std::atomic<bool> done_{false};
  std::thread thread_;
};

}  // namespace nbvscout::monitor::test
