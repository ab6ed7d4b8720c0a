#pragma once
// A ratio of two totals over independent realisations, R = sum a_i / sum b_i
// (such as squared error over bound), with its 95% interval by the delta
// method: var(R) ~ s^2 / (n mean(b)^2), s^2 the sample variance of
// d_i = a_i - R b_i. The moments are updated one realisation at a time
// (Welford), so the result is the same bits however the work was spread as
// long as realisations are added in order.

#include <utility>

namespace infosched {

class RatioOfTotals {
 public:
  void add(double a, double b);

  int count() const { return n_; }
  // NaN while sum b is not positive.
  double ratio() const;
  // Half-width of the 95% interval of ratio(); NaN below two realisations.
  double ci95() const;
  // The 95% interval of sqrt(ratio()), from the interval of the ratio
  // (its lower end clamped at 0): for an RMS over a bound from squared
  // error and squared bound totals.
  std::pair<double, double> sqrt_ci95() const;

 private:
  int n_ = 0;
  double mean_a_ = 0.0, mean_b_ = 0.0;
  double m_aa_ = 0.0, m_bb_ = 0.0, m_ab_ = 0.0;  // sums of centred products
};

}  // namespace infosched
