// MonitorHub: the meeting point of the NBV session thread and the monitor's
// HTTP threads. The session publishes the model and its view; the hub turns
// them into the state document (state_json.hpp) at once, keeps only the
// latest one with a sequence number, and wakes the event streams waiting
// for a newer one. Streams are coalesced by construction: a slow client that
// wakes after several publishes gets the newest state once, never a queue.
// Requests go the other way: an HTTP thread submits a UserRequest and waits
// (bounded) for its answer; the session pops requests when it is ready and
// answers them by id. A request whose waiter gave up is withdrawn from the
// queue, so the session never acts on a click the user was told had failed.
// One mutex guards everything; the JSON is built outside it.
//
// Memory: the latest state document, at most max_pending requests and one
// answer slot per waiting HTTP thread. Complexity: publish O(model + view)
// (serialisation) plus O(1) under the lock; pop_request O(1); answer
// O(log w) for w waiting requests; submit O(log w); withdrawing a request
// O(q) for q queued.
#pragma once

#include <chrono>
#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <mutex>
#include <optional>
#include <string>

#include "offboard/layout/layout_model.hpp"
#include "offboard/monitor/monitor_counters.hpp"
#include "offboard/monitor/monitor_view.hpp"
#include "offboard/monitor/user_request.hpp"

namespace nbvscout::monitor {

class MonitorHub {
 public:
  explicit MonitorHub(std::size_t max_pending_requests = 16);

  // --- the session thread ---
  void publish(const layout::LayoutModel& model, const MonitorView& view);
  [[nodiscard]] std::optional<UserRequest> pop_request();
  // Answers request `id`; an answer to a request nobody waits for any more
  // is dropped and returns false (worth a log line: the user was told "no answer").
  [[nodiscard]] bool answer(std::uint64_t id, bool accepted, std::string message);

  // --- the HTTP threads ---
  // The latest state document and its sequence number (0 before the first
  // publish: an empty model and a default view).
  [[nodiscard]] std::string state(std::uint64_t* seq = nullptr) const;
  // Waits until a state newer than `after` exists, `timeout` passes or
  // `cancel` is set (and wake_streams() called). True with the newest state
  // in `json` and its number in `seq`; false on timeout or cancel.
  [[nodiscard]] bool wait_for_state(std::uint64_t after, std::chrono::milliseconds timeout, const std::atomic<bool>& cancel,
                                    std::string& json, std::uint64_t& seq);
  // Wakes every wait_for_state so it can look at its cancel flag; set the
  // flag before calling this.
  void wake_streams();
  // Queues a request and waits for its answer; nullopt when the queue is
  // full or `timeout` passes (the request is then withdrawn). `kind`, goal
  // and on as in UserRequest; the id is assigned here.
  [[nodiscard]] std::optional<RequestAnswer> submit(UserRequest request, std::chrono::milliseconds timeout);

  // --- accounting (any thread) ---
  void stream_opened();
  void stream_closed();
  void event_sent();
  void bad_request();
  void forbidden_request();
  void expired_request();
  [[nodiscard]] MonitorCounters counters() const;

 private:
  struct Pending {
    bool answered = false;
    RequestAnswer answer;
  };

  const std::size_t max_pending_;
  mutable std::mutex mutex_;
  std::condition_variable state_changed_;
  std::condition_variable answered_;
  std::string state_;
  std::uint64_t seq_ = 0;
  std::uint64_t next_id_ = 1;
  std::deque<UserRequest> queue_;
  std::map<std::uint64_t, Pending> waiting_;
  MonitorCounters counters_;
};

}  // namespace nbvscout::monitor
