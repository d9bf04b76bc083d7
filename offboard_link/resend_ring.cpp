#include "offboard_link/resend_ring.hpp"

namespace nbvscout::link {

ResendRing::Push ResendRing::push(std::uint32_t seq, std::span<const std::uint8_t> payload) noexcept {
  const std::size_t n = payload.size();
  if (n == 0 || n > bytes_.size() || records_.empty()) return Push::kBadRecord;
  if (size_ > 0 && seq <= record(size_ - 1).seq) return Push::kBadRecord;
  if (size_ == records_.size()) return Push::kFull;
  std::size_t offset = 0;
  if (size_ > 0) {
    const std::size_t head = record(0).offset;
    const RingRecord& last = record(size_ - 1);
    const std::size_t tail = last.offset + last.length;
    if (tail > head) {  // used bytes are [head, tail): free at the end, then before head
      if (tail + n <= bytes_.size()) {
        offset = tail;
      } else if (n <= head) {
        offset = 0;
      } else {
        return Push::kFull;
      }
    } else {  // wrapped: used [head, end) and [0, tail); free is [tail, head)
      if (tail + n > head) return Push::kFull;
      offset = tail;
    }
  }
  for (std::size_t i = 0; i < n; ++i) bytes_[offset + i] = payload[i];
  records_[slot(size_)] = RingRecord{seq, static_cast<std::uint32_t>(offset), static_cast<std::uint32_t>(n), 0};
  ++size_;
  bytes_used_ += n;
  return Push::kStored;
}

std::size_t ResendRing::ack_through(std::uint32_t acked) noexcept {
  std::size_t popped = 0;
  while (size_ > 0 && sent_ > 0 && record(0).seq <= acked) {
    bytes_used_ -= record(0).length;
    head_ = (head_ + 1) % records_.size();
    --size_;
    --sent_;
    ++popped;
  }
  if (size_ == 0) head_ = 0;
  return popped;
}

std::span<const std::uint8_t> ResendRing::payload(std::size_t i) const noexcept {
  const RingRecord& r = record(i);
  return std::span<const std::uint8_t>(bytes_.data() + r.offset, r.length);
}

void ResendRing::mark_sent() noexcept {
  if (sent_ >= size_) return;
  ++records_[slot(sent_)].sends;
  ++sent_;
}

}  // namespace nbvscout::link
