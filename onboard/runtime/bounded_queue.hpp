// BoundedQueue<T>: a first-in first-out ring over storage its owner sizes at
// initialisation (from config) and keeps; between two tasks of the one loop
// thread, e.g. the Sick intake and the fit. A push into a full queue stores
// nothing and is counted as a drop: the newest item is lost, never one
// already queued.
//
// Memory: the caller's span of T. push/pop/front O(1) (push copies one T).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

namespace nbvscout::runtime {

template <typename T>
class BoundedQueue {
 public:
  BoundedQueue() noexcept = default;
  explicit BoundedQueue(std::span<T> storage) noexcept : slots_(storage) {}

  // False (and counted) when full.
  [[nodiscard]] bool push(const T& item) noexcept {
    if (size_ == slots_.size()) {
      ++drops_;
      return false;
    }
    slots_[(head_ + size_) % slots_.size()] = item;
    ++size_;
    ++pushes_;
    return true;
  }
  // The oldest item; only while !empty().
  [[nodiscard]] const T& front() const noexcept { return slots_[head_]; }
  void pop() noexcept {
    if (size_ == 0) return;
    head_ = (head_ + 1) % slots_.size();
    --size_;
  }

  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] std::size_t capacity() const noexcept { return slots_.size(); }
  [[nodiscard]] std::uint64_t drops() const noexcept { return drops_; }
  [[nodiscard]] std::uint64_t pushes() const noexcept { return pushes_; }

 private:
  std::span<T> slots_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  std::uint64_t drops_ = 0;
  std::uint64_t pushes_ = 0;
};

}  // namespace nbvscout::runtime
