// FrameParser: reassembles frames (wire_format.hpp) from a TCP byte stream,
// fed by bytes like the LMS framer, with no file descriptor in sight.
//
//   Header (10 bytes) --magic, version, length ok--> Body (n + 32 bytes) --> frame
//
// TCP neither loses nor reorders bytes, so unlike the LMS framer there is
// no resynchronisation: a header that fails its checks (bad magic, unknown
// version, oversize length) means the stream is corrupt or hostile, and the
// parser stops ("broken") until reset(). The owner then drops the
// connection and reconnects to a clean stream. Tags are checked by the
// owner (frame_codec.hpp), which knows the session.
//
// Memory: one kMaxFrameBytes buffer (6.2 KiB); no heap. feed() is O(bytes).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "offboard_link/wire_format.hpp"

namespace nbvscout::link {

class FrameParser {
 public:
  // Calls on_frame(const FrameHeader&, std::span<const std::uint8_t> frame)
  // for each complete frame (header, payload and tag; valid during the
  // call only). Returns kOk, or the header fault that broke the stream
  // (then, and on every later call until reset(), no byte is consumed).
  template <typename OnFrame>
  HeaderStatus feed(std::span<const std::uint8_t> bytes, OnFrame&& on_frame) noexcept {
    while (!bytes.empty() && broken_ == HeaderStatus::kOk) {
      const std::size_t want = (have_header_ ? header_.frame_bytes() : kHeaderBytes) - length_;
      const std::size_t n = want < bytes.size() ? want : bytes.size();
      for (std::size_t i = 0; i < n; ++i) buffer_[length_ + i] = bytes[i];
      length_ += n;
      bytes = bytes.subspan(n);
      if (!have_header_) {
        if (length_ < kHeaderBytes) continue;
        broken_ = read_header(std::span<const std::uint8_t>(buffer_.data(), kHeaderBytes), header_);
        have_header_ = broken_ == HeaderStatus::kOk;
        continue;
      }
      if (length_ < header_.frame_bytes()) continue;
      const FrameHeader header = header_;
      const std::size_t size = length_;
      have_header_ = false;
      length_ = 0;
      on_frame(header, std::span<const std::uint8_t>(buffer_.data(), size));
    }
    return broken_;
  }

  void reset() noexcept {
    length_ = 0;
    have_header_ = false;
    broken_ = HeaderStatus::kOk;
  }
  [[nodiscard]] bool broken() const noexcept { return broken_ != HeaderStatus::kOk; }
  [[nodiscard]] bool mid_frame() const noexcept { return length_ > 0; }

 private:
  std::array<std::uint8_t, kMaxFrameBytes> buffer_{};
  std::size_t length_ = 0;
  FrameHeader header_{};
  bool have_header_ = false;
  HeaderStatus broken_ = HeaderStatus::kOk;
};

}  // namespace nbvscout::link
