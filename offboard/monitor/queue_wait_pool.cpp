#include "offboard/monitor/queue_wait_pool.hpp"

#include <utility>

namespace nbvscout::monitor {

void QueueWaitPool::enqueue(std::function<void()> fn) {
  const auto queued_at = std::chrono::steady_clock::now();
  pool_.enqueue([this, queued_at, task = std::move(fn)] {
    {
      const std::lock_guard lock(mutex_);
      waits_[std::this_thread::get_id()] = std::chrono::steady_clock::now() - queued_at;
    }
    task();
  });
}

std::chrono::steady_clock::duration QueueWaitPool::current_queue_wait() const {
  const std::lock_guard lock(mutex_);
  const auto it = waits_.find(std::this_thread::get_id());
  return it == waits_.end() ? std::chrono::steady_clock::duration::zero() : it->second;
}

}  // namespace nbvscout::monitor
