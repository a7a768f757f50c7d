// Fixed-bucket histogram of durations (0.1 ms buckets up to 1 s, then one overflow bucket):
// constant memory however long a real-time run lasts, percentiles to the bucket.
#pragma once

#include <array>
#include <cstdint>

namespace swarm {

class DurationHistogram {
 public:
  static constexpr double kBucketMs = 0.1;
  static constexpr std::size_t kBuckets = 10000;  // 0 .. 1 s; the last bucket is everything above

  void add(double ms) {
    const double b = ms < 0 ? 0 : ms / kBucketMs;
    ++counts_[b >= kBuckets - 1 ? kBuckets - 1 : static_cast<std::size_t>(b)];
    ++n_;
    if (ms > max_ms_) max_ms_ = ms;
  }
  std::uint64_t count() const { return n_; }
  double max_ms() const { return max_ms_; }
  // Upper edge of the bucket holding the q-quantile (0 < q <= 1); 0 when empty.
  double quantile_ms(double q) const {
    if (n_ == 0) return 0;
    const auto rank = static_cast<std::uint64_t>(q * static_cast<double>(n_) + 0.999999);
    std::uint64_t seen = 0;
    for (std::size_t i = 0; i < kBuckets; ++i) {
      seen += counts_[i];
      if (seen >= rank) return i == kBuckets - 1 ? max_ms_ : (i + 1) * kBucketMs;
    }
    return max_ms_;
  }

 private:
  std::array<std::uint64_t, kBuckets> counts_{};
  std::uint64_t n_ = 0;
  double max_ms_ = 0;
};

}  // namespace swarm
