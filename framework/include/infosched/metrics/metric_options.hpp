#pragma once
// How runs are scored: the time bins and the OSPA parameters.

#include <string>
#include <vector>

namespace infosched {

// A time window over which policies are compared per realisation (paired).
struct ComparisonWindow {
  std::string name;
  double from_s = 0.0;
  double to_s = 0.0;
};

struct MetricOptions {
  double time_step_s = 1.0;     // bins at 0, step, 2 step, ..., duration
  double ospa_cutoff_m = 500.0; // c; also the gate for assigning estimates to targets
  double ospa_order = 2.0;      // p
  double average_from_s = 0.0;  // time averages in summary.json start here (skip the transient)
  // Windows for paired comparisons against the first policy (summary.json);
  // "all" (from average_from_s to the end) is always there.
  std::vector<ComparisonWindow> windows;

  std::string validate() const;
  std::vector<double> times(double duration_s) const;
};

}  // namespace infosched
