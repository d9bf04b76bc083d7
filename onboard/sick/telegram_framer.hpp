// TelegramFramer: the LMS 2xx byte-stream state machine, fed by bytes.
//
// Following PX4's serial drivers, the driver keeps the file descriptor and
// the timestamps; this class is pure and sees only bytes. It finds telegrams
// (telegram.hpp) in a stream that may hold garbage, truncated frames, bad
// length fields and corrupted bytes, and resynchronises after each:
//
//   Idle --STX--> Address --valid--> Length(2) --1..812--> Payload --> CRC(2)
//
// Any failure (an address that is neither host nor LMS, a length of 0 or over
// kMaxPayload, a CRC mismatch) drops only the STX that started the candidate
// frame: the bytes after it are scanned again, so a real telegram that began
// inside a broken one is still found. ACK/NAK bytes seen while idle are
// reported as events. flush() is for the driver's inter-byte timeout: it
// abandons a partial frame (counted as truncated) and rescans its bytes.
//
// Memory: two fixed buffers of kMaxTelegramBytes (frame) and 2x that
// (rescan queue); no heap. Complexity: O(1) per byte amortised; a failed
// frame of n bytes is rescanned once, so garbage costs at most O(n^2) per
// failing frame in the adversarial case (n <= 818).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

#include "onboard/sick/crc16.hpp"
#include "onboard/sick/telegram.hpp"

namespace nbvscout::sick {

class TelegramFramer {
 public:
  enum class Event : std::uint8_t { kTelegram, kAckByte, kNakByte };

  struct Counters {
    std::uint64_t telegrams = 0;      // valid telegrams delivered
    std::uint64_t acks = 0;           // lone ACK bytes
    std::uint64_t naks = 0;           // lone NAK bytes
    std::uint64_t garbage_bytes = 0;  // bytes outside any frame while idle
    std::uint64_t bad_address = 0;    // STX followed by an unknown address
    std::uint64_t bad_length = 0;     // length field 0 or over kMaxPayload
    std::uint64_t bad_crc = 0;        // complete frame, CRC mismatch
    std::uint64_t truncated = 0;      // partial frame abandoned by flush()
    std::uint64_t resyncs = 0;        // any of the four failures above
  };

  // Feeds bytes. `on_event(Event, const TelegramView&)` is called for each
  // telegram, ACK or NAK, in stream order; the view is valid only during the
  // call. Never allocates, never throws (as long as on_event does not).
  template <typename OnEvent>
  void feed(std::span<const std::uint8_t> bytes, OnEvent&& on_event) noexcept {
    for (const std::uint8_t byte : bytes) {
      queue_push_back(byte);
      drain(on_event);
    }
  }

  // Abandons a partial frame (inter-byte timeout or end of stream) and
  // rescans its bytes after the STX.
  template <typename OnEvent>
  void flush(OnEvent&& on_event) noexcept {
    if (state_ == State::kIdle) return;
    ++counters_.truncated;
    fail();
    drain(on_event);
  }

  [[nodiscard]] bool mid_frame() const noexcept { return state_ != State::kIdle; }
  // Bytes still missing from the frame being received once its length is
  // known (0 when idle or before the length field): lets a driver ask the
  // tty to wake it once, when the frame's last byte arrives (termios VMIN).
  [[nodiscard]] std::size_t bytes_to_complete() const noexcept {
    if (state_ != State::kPayload && state_ != State::kCrc) return 0;
    return kHeaderBytes + payload_len_ + kCrcBytes - frame_len_;
  }
  [[nodiscard]] const Counters& counters() const noexcept { return counters_; }
  void reset() noexcept {
    state_ = State::kIdle;
    frame_len_ = 0;
    queue_len_ = 0;
  }

 private:
  enum class State : std::uint8_t { kIdle, kAddress, kLengthLow, kLengthHigh, kPayload, kCrc };

  static constexpr bool valid_address(std::uint8_t a) noexcept {
    return (a & 0x7FU) <= 0x0FU;  // host (0x00..) or LMS (0x80..), device address 0..15
  }

  template <typename OnEvent>
  void drain(OnEvent& on_event) noexcept {
    while (queue_len_ > 0) {
      const std::uint8_t byte = queue_pop_front();
      step(byte, on_event);
    }
  }

  template <typename OnEvent>
  void step(std::uint8_t byte, OnEvent& on_event) noexcept {
    switch (state_) {
      case State::kIdle:
        if (byte == kStx) {
          frame_[0] = byte;
          frame_len_ = 1;
          state_ = State::kAddress;
        } else if (byte == kAck) {
          ++counters_.acks;
          on_event(Event::kAckByte, TelegramView{});
        } else if (byte == kNak) {
          ++counters_.naks;
          on_event(Event::kNakByte, TelegramView{});
        } else {
          ++counters_.garbage_bytes;
        }
        return;
      case State::kAddress:
        frame_[frame_len_++] = byte;
        if (!valid_address(byte)) {
          ++counters_.bad_address;
          fail();
          return;
        }
        state_ = State::kLengthLow;
        return;
      case State::kLengthLow:
        frame_[frame_len_++] = byte;
        state_ = State::kLengthHigh;
        return;
      case State::kLengthHigh: {
        frame_[frame_len_++] = byte;
        payload_len_ = static_cast<std::size_t>(frame_[2] | (frame_[3] << 8U));
        if (payload_len_ == 0 || payload_len_ > kMaxPayload) {
          ++counters_.bad_length;
          fail();
          return;
        }
        state_ = State::kPayload;
        return;
      }
      case State::kPayload:
        frame_[frame_len_++] = byte;
        if (frame_len_ == kHeaderBytes + payload_len_) state_ = State::kCrc;
        return;
      case State::kCrc:
        frame_[frame_len_++] = byte;
        if (frame_len_ < kHeaderBytes + payload_len_ + kCrcBytes) return;
        {
          const std::size_t body = kHeaderBytes + payload_len_;
          const auto expected = static_cast<std::uint16_t>(frame_[body] | (frame_[body + 1] << 8U));
          if (lms_crc16(std::span<const std::uint8_t>(frame_.data(), body)) != expected) {
            ++counters_.bad_crc;
            fail();
            return;
          }
          ++counters_.telegrams;
          state_ = State::kIdle;
          frame_len_ = 0;
          const TelegramView view{frame_[1], frame_[4],
                                  std::span<const std::uint8_t>(frame_.data() + 5, payload_len_ - 1)};
          on_event(Event::kTelegram, view);
        }
        return;
    }
  }

  // Drops the frame's STX and queues the remaining bytes to be scanned again
  // before any byte not yet seen.
  void fail() noexcept {
    ++counters_.resyncs;
    const std::size_t n = frame_len_ > 0 ? frame_len_ - 1 : 0;
    for (std::size_t i = n; i > 0; --i) queue_push_front(frame_[i]);
    frame_len_ = 0;
    state_ = State::kIdle;
  }

  void queue_push_back(std::uint8_t b) noexcept {
    queue_[(queue_head_ + queue_len_) % kQueueSize] = b;
    ++queue_len_;
  }
  void queue_push_front(std::uint8_t b) noexcept {
    queue_head_ = (queue_head_ + kQueueSize - 1) % kQueueSize;
    queue_[queue_head_] = b;
    ++queue_len_;
  }
  std::uint8_t queue_pop_front() noexcept {
    const std::uint8_t b = queue_[queue_head_];
    queue_head_ = (queue_head_ + 1) % kQueueSize;
    --queue_len_;
    return b;
  }

  // The rescan queue never holds more than one frame's bytes plus the byte
  // being fed: a failed frame's bytes all came out of the queue or the feed.
  static constexpr std::size_t kQueueSize = 2 * kMaxTelegramBytes;

  std::array<std::uint8_t, kMaxTelegramBytes> frame_{};
  std::array<std::uint8_t, kQueueSize> queue_{};
  std::size_t frame_len_ = 0;
  std::size_t payload_len_ = 0;
  std::size_t queue_head_ = 0;
  std::size_t queue_len_ = 0;
  State state_ = State::kIdle;
  Counters counters_{};
};

}  // namespace nbvscout::sick
