// EventLog: the onboard loop's log lines, formatted into a fixed ring of
// fixed-size lines so that logging in the loop neither allocates nor
// blocks. add() formats with vsnprintf into the next free line (a line
// longer than kLineBytes is cut, ending in "...\n"); when every line is
// taken the new one is dropped and counted. The status task drains the
// ring through a non-blocking output (hal/os/nonblocking_output.hpp):
// front() is the oldest line's unwritten rest, consume() what went out.
// HealthLog decides what is logged: each state change once.
//
// Memory: kLines * kLineBytes = 8 KiB inline. add() O(line), the rest O(1).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace nbvscout::app {

class EventLog {
 public:
  static constexpr std::size_t kLines = 32;
  static constexpr std::size_t kLineBytes = 256;

  // printf-style; a newline is added.
  void add(const char* format, ...) noexcept __attribute__((format(printf, 2, 3)));

  [[nodiscard]] bool empty() const noexcept { return count_ == 0; }
  [[nodiscard]] std::size_t size() const noexcept { return count_; }
  // The oldest line's bytes not yet written (empty when the log is empty).
  [[nodiscard]] std::span<const char> front() const noexcept;
  // `n` bytes of front() went out; the line goes when all of it has.
  void consume(std::size_t n) noexcept;
  [[nodiscard]] std::uint64_t dropped() const noexcept { return dropped_; }
  [[nodiscard]] std::uint64_t added() const noexcept { return added_; }

 private:
  struct Line {
    std::array<char, kLineBytes> text{};
    std::size_t length = 0;
  };

  std::array<Line, kLines> lines_{};
  std::size_t head_ = 0;
  std::size_t count_ = 0;
  std::size_t offset_ = 0;  // of the oldest line, already written
  std::uint64_t dropped_ = 0;
  std::uint64_t added_ = 0;
};

}  // namespace nbvscout::app
