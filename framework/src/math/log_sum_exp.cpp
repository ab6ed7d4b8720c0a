#include "infosched/math/log_sum_exp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace infosched {

double log_sum_exp(std::span<const double> terms) {
  double top = -std::numeric_limits<double>::infinity();
  for (double x : terms) top = std::max(top, x);
  if (!std::isfinite(top)) return top;
  double sum = 0.0;
  for (double x : terms) sum += std::exp(x - top);
  return top + std::log(sum);
}

}  // namespace infosched
