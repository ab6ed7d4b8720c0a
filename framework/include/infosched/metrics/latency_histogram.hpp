#pragma once
// Quantiles of decision latencies in constant memory: counts in
// logarithmically spaced bins (200 per decade, each 1.2% wide) from 1 ns to
// 1000 s, so a median or p99 is within 1.2% of the exact sample quantile
// however many decisions a study makes. Latencies are wall-clock figures
// that differ from run to run anyway; this is far below that noise.

#include <cstdint>
#include <vector>

namespace infosched {

class LatencyHistogram {
 public:
  LatencyHistogram();
  void add(double microseconds);
  void merge(const LatencyHistogram& other);
  std::uint64_t count() const { return total_; }
  // The q-quantile (0 <= q <= 1), interpolated as for a sorted sample
  // (position q (n - 1)), inside its bin geometrically; NaN when empty.
  double quantile(double q) const;

 private:
  std::vector<std::uint64_t> counts_;
  std::uint64_t total_ = 0;
};

}  // namespace infosched
