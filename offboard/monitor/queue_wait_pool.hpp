// QueueWaitPool: cpp-httplib's worker pool (a TaskQueue: one task per
// accepted connection) that also records how long each connection waited
// for a free worker. A handler asks for the wait of the connection its own
// thread is serving (current_queue_wait()) and so knows how old a request
// already was when the server first read it: the monitor drops a click
// that waited past its deadline instead of carrying it out after its
// client was told it had failed. The server serves one request per
// connection (no keep-alive), so a connection's wait is its request's.
//
// Memory: the pool's threads, the queued tasks and one entry per worker.
// Complexity: enqueue O(1); current_queue_wait O(log workers).
#pragma once

#include <httplib.h>

#include <chrono>
#include <cstddef>
#include <functional>
#include <map>
#include <mutex>
#include <thread>

namespace nbvscout::monitor {

class QueueWaitPool final : public httplib::TaskQueue {
 public:
  explicit QueueWaitPool(std::size_t threads) : pool_(threads) {}

  void enqueue(std::function<void()> fn) override;
  void shutdown() override { pool_.shutdown(); }

  // How long the connection this thread serves waited before a worker took it.
  [[nodiscard]] std::chrono::steady_clock::duration current_queue_wait() const;

 private:
  httplib::ThreadPool pool_;
  mutable std::mutex mutex_;
  std::map<std::thread::id, std::chrono::steady_clock::duration> waits_;
};

}  // namespace nbvscout::monitor
