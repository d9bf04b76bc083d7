// LatencyHistogram: a fixed-size histogram of durations for percentiles
// (p99.9 and the worst case of the loop's start latencies and run times)
// without keeping the samples.
//
// Bins are 1 us wide up to kFineLimitUs, then kCoarseUs wide up to
// kLimitUs; longer samples land in the last bin, and the exact maximum is
// kept beside it. A quantile is the upper edge of the bin holding it, so it
// is exact to 1 us below 2 ms and to 64 us above.
//
// Memory: kBins 32-bit counters (14 KiB) inline. add() is O(1), quantile()
// O(kBins).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace nbvscout::runtime {

class LatencyHistogram {
 public:
  static constexpr std::int64_t kFineLimitUs = 2048;
  static constexpr std::int64_t kCoarseUs = 64;
  static constexpr std::int64_t kLimitUs = 100'352;  // 2048 + 1536 * 64
  static constexpr std::size_t kBins =
      static_cast<std::size_t>(kFineLimitUs + (kLimitUs - kFineLimitUs) / kCoarseUs);

  void add(std::int64_t ns) noexcept {
    if (ns < 0) ns = 0;
    ++count_;
    if (ns > max_ns_) max_ns_ = ns;
    const std::int64_t us = ns / 1000;
    std::size_t bin = kBins - 1;
    if (us < kFineLimitUs) {
      bin = static_cast<std::size_t>(us);
    } else if (us < kLimitUs) {
      bin = static_cast<std::size_t>(kFineLimitUs + (us - kFineLimitUs) / kCoarseUs);
    }
    ++bins_[bin];
  }

  void clear() noexcept {
    bins_.fill(0);
    count_ = 0;
    max_ns_ = 0;
  }

  // The q-quantile (0 < q <= 1) in nanoseconds: the upper edge of its bin,
  // never above the maximum seen. 0 when empty.
  [[nodiscard]] std::int64_t quantile_ns(double q) const noexcept {
    if (count_ == 0) return 0;
    const auto wanted = static_cast<std::uint64_t>(q * static_cast<double>(count_) + 0.999999);
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < kBins; ++i) {
      seen += bins_[i];
      if (seen >= wanted) {
        if (i == kBins - 1) return max_ns_;  // the overflow bin has no upper edge
        const std::int64_t edge_ns = upper_edge_us(i) * 1000;
        return edge_ns < max_ns_ ? edge_ns : max_ns_;
      }
    }
    return max_ns_;
  }

  [[nodiscard]] std::uint64_t count() const noexcept { return count_; }
  [[nodiscard]] std::int64_t max_ns() const noexcept { return max_ns_; }

 private:
  [[nodiscard]] static std::int64_t upper_edge_us(std::size_t bin) noexcept {
    const auto b = static_cast<std::int64_t>(bin);
    return b < kFineLimitUs ? b + 1 : kFineLimitUs + (b - kFineLimitUs + 1) * kCoarseUs;
  }

  std::array<std::uint32_t, kBins> bins_{};
  std::uint64_t count_ = 0;
  std::int64_t max_ns_ = 0;
};

}  // namespace nbvscout::runtime
