#include "infosched/metrics/latency_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace infosched {

namespace {
constexpr double kBinsPerDecade = 200.0;
constexpr double kLowestUs = 1e-3;  // 1 ns
constexpr int kDecades = 12;        // up to 1e9 us
constexpr int kBins = static_cast<int>(kBinsPerDecade) * kDecades;

double lower_edge(int bin) { return kLowestUs * std::pow(10.0, bin / kBinsPerDecade); }
}  // namespace

LatencyHistogram::LatencyHistogram() : counts_(kBins, 0) {}

void LatencyHistogram::add(double us) {
  const double position = us > kLowestUs ? std::log10(us / kLowestUs) * kBinsPerDecade : 0.0;
  const int bin = std::clamp(static_cast<int>(position), 0, kBins - 1);
  ++counts_[static_cast<std::size_t>(bin)];
  ++total_;
}

void LatencyHistogram::merge(const LatencyHistogram& other) {
  for (std::size_t i = 0; i < counts_.size(); ++i) counts_[i] += other.counts_[i];
  total_ += other.total_;
}

double LatencyHistogram::quantile(double q) const {
  if (total_ == 0) return std::numeric_limits<double>::quiet_NaN();
  // The rank q (n - 1) among 0..n-1; within a bin the counts spread evenly on
  // a log scale.
  const double rank = q * static_cast<double>(total_ - 1);
  std::uint64_t below = 0;
  for (int bin = 0; bin < kBins; ++bin) {
    const std::uint64_t c = counts_[static_cast<std::size_t>(bin)];
    if (c == 0) continue;
    if (rank < static_cast<double>(below + c)) {
      const double within = (rank - static_cast<double>(below) + 0.5) / static_cast<double>(c);
      return lower_edge(bin) * std::pow(10.0, within / kBinsPerDecade);
    }
    below += c;
  }
  return lower_edge(kBins);
}

}  // namespace infosched
