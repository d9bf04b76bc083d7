#include "offboard/monitor/monitor_hub.hpp"

#include <algorithm>
#include <utility>

#include "offboard/monitor/state_json.hpp"

namespace nbvscout::monitor {

namespace {

std::string initial_state() {
  const layout::LayoutModel empty;
  return monitor_state_json(empty, MonitorView{}, 0);
}

}  // namespace

MonitorHub::MonitorHub(std::size_t max_pending_requests)
    : max_pending_(std::max<std::size_t>(1, max_pending_requests)),
      state_(initial_state()) {}

void MonitorHub::publish(const layout::LayoutModel& model, const MonitorView& view) {
  std::uint64_t seq = 0;
  {
    const std::lock_guard lock(mutex_);
    seq = seq_ + 1;
  }
  std::string json = monitor_state_json(model, view, seq);
  {
    const std::lock_guard lock(mutex_);
    // publish is called from one thread, so nobody moved seq_ meanwhile.
    state_.swap(json);
    seq_ = seq;
    ++counters_.publishes;
  }
  state_changed_.notify_all();
}

std::optional<UserRequest> MonitorHub::pop_request() {
  const std::lock_guard lock(mutex_);
  if (queue_.empty()) return std::nullopt;
  UserRequest r = queue_.front();
  queue_.pop_front();
  return r;
}

bool MonitorHub::answer(std::uint64_t id, bool accepted, std::string message) {
  {
    const std::lock_guard lock(mutex_);
    const auto it = waiting_.find(id);
    if (it == waiting_.end() || it->second.answered) return false;
    it->second.answered = true;
    it->second.answer = RequestAnswer{accepted, std::move(message)};
    if (!accepted) ++counters_.refused;
  }
  answered_.notify_all();
  return true;
}

std::string MonitorHub::state(std::uint64_t* seq) const {
  const std::lock_guard lock(mutex_);
  if (seq != nullptr) *seq = seq_;
  return state_;
}

bool MonitorHub::wait_for_state(std::uint64_t after, std::chrono::milliseconds timeout,
                                const std::atomic<bool>& cancel, std::string& json, std::uint64_t& seq) {
  std::unique_lock lock(mutex_);
  const bool newer = state_changed_.wait_for(lock, timeout, [&] { return cancel.load() || seq_ > after; });
  if (!newer || cancel.load()) return false;
  json = state_;
  seq = seq_;
  return true;
}

void MonitorHub::wake_streams() {
  { const std::lock_guard lock(mutex_); }  // a waiter between its check and its wait holds the lock
  state_changed_.notify_all();
}

std::optional<RequestAnswer> MonitorHub::submit(UserRequest request, std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  if (queue_.size() >= max_pending_) {
    ++counters_.unanswered;
    return std::nullopt;
  }
  request.id = next_id_++;
  const std::uint64_t id = request.id;
  queue_.push_back(request);
  waiting_.emplace(id, Pending{});
  ++counters_.requests;
  const bool done = answered_.wait_for(lock, timeout, [&] { return waiting_.at(id).answered; });
  std::optional<RequestAnswer> result;
  if (done) {
    result = std::move(waiting_.at(id).answer);
  } else {
    ++counters_.unanswered;
    const auto queued = std::find_if(queue_.begin(), queue_.end(), [&](const UserRequest& r) { return r.id == id; });
    if (queued != queue_.end()) queue_.erase(queued);
  }
  waiting_.erase(id);
  return result;
}

void MonitorHub::stream_opened() {
  const std::lock_guard lock(mutex_);
  ++counters_.clients;
}

void MonitorHub::stream_closed() {
  const std::lock_guard lock(mutex_);
  if (counters_.clients > 0) --counters_.clients;
}

void MonitorHub::event_sent() {
  const std::lock_guard lock(mutex_);
  ++counters_.events_sent;
}

void MonitorHub::bad_request() {
  const std::lock_guard lock(mutex_);
  ++counters_.bad_requests;
}

void MonitorHub::forbidden_request() {
  const std::lock_guard lock(mutex_);
  ++counters_.forbidden;
}

void MonitorHub::expired_request() {
  const std::lock_guard lock(mutex_);
  ++counters_.expired;
}

MonitorCounters MonitorHub::counters() const {
  const std::lock_guard lock(mutex_);
  return counters_;
}

}  // namespace nbvscout::monitor
