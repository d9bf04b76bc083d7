// SdoClient: the master side of one drive's SDO channel, one expedited
// transfer at a time (CiA 301 allows a single outstanding request per
// channel).
//
// A transfer starts with start_download()/start_upload(), which return the
// request frame for the caller to send, and ends with a matching reply fed to
// on_frame() (done, or aborted with the server's code), or with a timeout
// seen by poll(). A reply for another object, or one that is not a reply, is
// counted as a protocol error and the transfer goes on waiting. The class is
// pure: time comes in as an argument (nanoseconds, any monotonic origin).
//
// Memory: 40 bytes. Complexity: every call O(1).
#pragma once

#include <cstdint>
#include <optional>

#include "onboard/canopen/sdo.hpp"

namespace nbvscout::canopen {

class SdoClient {
 public:
  enum class State : std::uint8_t { kIdle, kPending, kDone, kAborted, kTimedOut };

  void configure(std::uint8_t node, std::int64_t timeout_ns) noexcept {
    node_ = node;
    timeout_ns_ = timeout_ns;
    state_ = State::kIdle;
  }

  // nullopt while a transfer is pending.
  [[nodiscard]] std::optional<core::CanFrame> start_download(SdoAddress a, std::uint32_t value, std::uint8_t size,
                                                       std::int64_t now_ns) noexcept {
    if (state_ == State::kPending) return std::nullopt;
    begin(a, now_ns);
    return encode_sdo_download(node_, a, value, size);
  }
  [[nodiscard]] std::optional<core::CanFrame> start_upload(SdoAddress a, std::int64_t now_ns) noexcept {
    if (state_ == State::kPending) return std::nullopt;
    begin(a, now_ns);
    upload_ = true;
    return encode_sdo_upload(node_, a);
  }

  // True if the frame was on this client's reply COB-ID (whether or not it
  // completed the transfer).
  bool on_frame(const core::CanFrame& f) noexcept {
    const auto reply = decode_sdo_reply(f, node_);
    if (!reply) return false;
    if (state_ != State::kPending || reply->address != address_) {
      ++protocol_errors_;
      return true;
    }
    switch (reply->kind) {
      case SdoReply::Kind::kDownloadDone:
        if (upload_) {
          ++protocol_errors_;
          return true;
        }
        state_ = State::kDone;
        return true;
      case SdoReply::Kind::kUploadData:
        if (!upload_) {
          ++protocol_errors_;
          return true;
        }
        value_ = reply->value;
        state_ = State::kDone;
        return true;
      case SdoReply::Kind::kAbort:
        value_ = reply->value;
        state_ = State::kAborted;
        return true;
      case SdoReply::Kind::kUnsupported:
        ++protocol_errors_;
        return true;
    }
    return true;
  }

  [[nodiscard]] State poll(std::int64_t now_ns) noexcept {
    if (state_ == State::kPending && now_ns - started_ns_ > timeout_ns_) state_ = State::kTimedOut;
    return state_;
  }

  // Upload data after kDone, the abort code after kAborted.
  [[nodiscard]] std::uint32_t value() const noexcept { return value_; }
  [[nodiscard]] SdoAddress address() const noexcept { return address_; }
  [[nodiscard]] std::uint64_t protocol_errors() const noexcept { return protocol_errors_; }
  void reset() noexcept { state_ = State::kIdle; }

 private:
  void begin(SdoAddress a, std::int64_t now_ns) noexcept {
    address_ = a;
    started_ns_ = now_ns;
    upload_ = false;
    value_ = 0;
    state_ = State::kPending;
  }

  std::int64_t timeout_ns_ = 100'000'000;
  std::int64_t started_ns_ = 0;
  std::uint64_t protocol_errors_ = 0;
  std::uint32_t value_ = 0;
  SdoAddress address_{};
  std::uint8_t node_ = 1;
  bool upload_ = false;
  State state_ = State::kIdle;
};

}  // namespace nbvscout::canopen
