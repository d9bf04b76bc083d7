// ResendRing: the onboard store of LocalModel payloads not yet acknowledged
// by the base, oldest first, in storage the owner provides.
//
// Records are variable-length (a model is 50 B to 5 KiB encoded) and are
// packed into a byte ring: each record is contiguous; one that does not fit
// before the end of the bytes starts again at offset 0 if the oldest record
// leaves room there. A second ring of RingRecord slots indexes them. Acks
// are cumulative, so ack_through() pops from the head. A send cursor marks
// how many records (from the head) went out on the current connection;
// rewind() after a reconnect makes all of them due again.
//
// Full policy: push() refuses a record that does not fit and stores nothing
// (the caller counts the model as dropped); stored records are never
// overwritten. Why the oldest are kept: README.md, "Radio link".
//
// Memory: the two caller spans (owner-sized at compile time, e.g.
// ResendRingStorage<1024, 1 MiB>); nothing else. push O(payload bytes),
// ack_through O(records popped), the rest O(1).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace nbvscout::link {

struct RingRecord {
  std::uint32_t seq = 0;
  std::uint32_t offset = 0;
  std::uint32_t length = 0;
  std::uint32_t sends = 0;  // times sent, over all connections
};

template <std::size_t Records, std::size_t Bytes>
struct ResendRingStorage {
  std::array<RingRecord, Records> records{};
  std::array<std::uint8_t, Bytes> bytes{};
};

class ResendRing {
 public:
  enum class [[nodiscard]] Push : std::uint8_t {
    kStored,
    kFull,        // no slot or no room until older records are acked
    kBadRecord,   // empty, larger than the whole byte ring, or seq not increasing
  };

  ResendRing(std::span<RingRecord> records, std::span<std::uint8_t> bytes) noexcept
      : records_(records), bytes_(bytes) {}
  template <std::size_t R, std::size_t B>
  explicit ResendRing(ResendRingStorage<R, B>& storage) noexcept
      : ResendRing(std::span<RingRecord>(storage.records), std::span<std::uint8_t>(storage.bytes)) {}

  Push push(std::uint32_t seq, std::span<const std::uint8_t> payload) noexcept;
  // Pops every record with seq <= acked that was sent on this connection
  // (an ack cannot cover what the base never received); returns how many.
  std::size_t ack_through(std::uint32_t acked) noexcept;

  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }
  [[nodiscard]] std::size_t record_capacity() const noexcept { return records_.size(); }
  [[nodiscard]] std::size_t byte_capacity() const noexcept { return bytes_.size(); }
  [[nodiscard]] std::size_t bytes_used() const noexcept { return bytes_used_; }
  // The i-th oldest record (i < size()).
  [[nodiscard]] const RingRecord& record(std::size_t i) const noexcept { return records_[slot(i)]; }
  [[nodiscard]] std::span<const std::uint8_t> payload(std::size_t i) const noexcept;

  // Send cursor: records [0, sent()) went out on this connection.
  [[nodiscard]] std::size_t sent() const noexcept { return sent_; }
  [[nodiscard]] bool has_unsent() const noexcept { return sent_ < size_; }
  // The next unsent record's index (== sent()); mark_sent() advances.
  void mark_sent() noexcept;
  void rewind() noexcept { sent_ = 0; }

 private:
  [[nodiscard]] std::size_t slot(std::size_t i) const noexcept { return (head_ + i) % records_.size(); }

  std::span<RingRecord> records_;
  std::span<std::uint8_t> bytes_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  std::size_t sent_ = 0;
  std::size_t bytes_used_ = 0;
};

}  // namespace nbvscout::link
