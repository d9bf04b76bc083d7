#include "onboard/app/event_log.hpp"

#include <cstdarg>
#include <cstdio>
#include <cstring>

namespace nbvscout::app {

void EventLog::add(const char* format, ...) noexcept {
  if (count_ == kLines) {
    ++dropped_;
    return;
  }
  Line& line = lines_[(head_ + count_) % kLines];
  va_list args;
  va_start(args, format);
  const int n = std::vsnprintf(line.text.data(), kLineBytes - 1, format, args);
  va_end(args);
  if (n < 0) {
    ++dropped_;
    return;
  }
  std::size_t length = static_cast<std::size_t>(n);
  if (length > kLineBytes - 2) {
    length = kLineBytes - 2;
    std::memcpy(line.text.data() + length - 3, "...", 3);
  }
  line.text[length] = '\n';
  line.length = length + 1;
  ++count_;
  ++added_;
}

std::span<const char> EventLog::front() const noexcept {
  if (count_ == 0) return {};
  const Line& line = lines_[head_];
  return std::span<const char>(line.text.data() + offset_, line.length - offset_);
}

void EventLog::consume(std::size_t n) noexcept {
  if (count_ == 0) return;
  offset_ += n;
  if (offset_ >= lines_[head_].length) {
    offset_ = 0;
    head_ = (head_ + 1) % kLines;
    --count_;
  }
}

}  // namespace nbvscout::app
