// StaticVector<T, N>: a vector whose capacity N is part of its type.
//
// The onboard loop may not allocate after initialisation, so every buffer that
// grows with the data (beams, clusters, vertices, queues) is a StaticVector
// sized at compile time for the worst case. push_back() reports a full vector
// instead of growing; callers count the drop.
//
// Memory: exactly sizeof(T) * N + one size_t, inline, never on the heap.
// Complexity: push_back, pop_back, operator[] O(1); insert/erase O(N).
#pragma once

#include <array>
#include <cstddef>
#include <span>
#include <type_traits>

namespace nbvscout::common {

template <typename T, std::size_t N>
class StaticVector {
  static_assert(std::is_default_constructible_v<T> && std::is_trivially_destructible_v<T>,
                "StaticVector holds plain value types");

 public:
  using value_type = T;
  using iterator = T*;
  using const_iterator = const T*;

  [[nodiscard]] static constexpr std::size_t capacity() noexcept { return N; }
  [[nodiscard]] constexpr std::size_t size() const noexcept { return size_; }
  [[nodiscard]] constexpr bool empty() const noexcept { return size_ == 0; }
  [[nodiscard]] constexpr bool full() const noexcept { return size_ == N; }

  // Returns false (and stores nothing) when the vector is full.
  [[nodiscard]] constexpr bool push_back(const T& value) noexcept {
    if (size_ == N) return false;
    data_[size_++] = value;
    return true;
  }
  constexpr void pop_back() noexcept {
    if (size_ > 0) --size_;
  }
  // Inserts before position pos (0 <= pos <= size). False when full.
  [[nodiscard]] constexpr bool insert(std::size_t pos, const T& value) noexcept {
    if (size_ == N || pos > size_) return false;
    for (std::size_t i = size_; i > pos; --i) data_[i] = data_[i - 1];
    data_[pos] = value;
    ++size_;
    return true;
  }
  constexpr void erase(std::size_t pos) noexcept {
    if (pos >= size_) return;
    for (std::size_t i = pos; i + 1 < size_; ++i) data_[i] = data_[i + 1];
    --size_;
  }
  constexpr void clear() noexcept { size_ = 0; }
  // Shrinks to n elements; growing is not allowed (n > size is ignored).
  constexpr void truncate(std::size_t n) noexcept {
    if (n < size_) size_ = n;
  }

  constexpr T& operator[](std::size_t i) noexcept { return data_[i]; }
  constexpr const T& operator[](std::size_t i) const noexcept { return data_[i]; }
  constexpr T& back() noexcept { return data_[size_ - 1]; }
  constexpr const T& back() const noexcept { return data_[size_ - 1]; }

  constexpr T* begin() noexcept { return data_.data(); }
  constexpr T* end() noexcept { return data_.data() + size_; }
  constexpr const T* begin() const noexcept { return data_.data(); }
  constexpr const T* end() const noexcept { return data_.data() + size_; }

  [[nodiscard]] constexpr std::span<T> span() noexcept { return {data_.data(), size_}; }
  [[nodiscard]] constexpr std::span<const T> span() const noexcept {
    return {data_.data(), size_};
  }

 private:
  std::array<T, N> data_{};
  std::size_t size_ = 0;
};

}  // namespace nbvscout::common
