#include "infosched/reward/detection_patterns.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace infosched {

namespace {

using Minors = DetectionPatternWorkspace::Minors;

// The minors of the patterns first <= s < last, each from its parent (s
// without its highest measurement, < s, so already there).
void principal_minors(unsigned first, unsigned last, const double* psi, int stride, double t, Minors& out) {
  out.det_minus_one[0] = 0.0;
  out.log_det[0] = 0.0;
  for (unsigned s = std::max(first, 1u); s < last; ++s) {
    const int h = std::bit_width(s) - 1;  // the new measurement, the pattern's highest
    const unsigned parent = s & ~(1u << h);
    // Forward substitution through the parent's factor: the parent's r-th
    // measurement (ascending) has its row at the prefix pattern ending in it.
    std::array<double, kMaxPatternMeasurements> z{};
    double pivot = t * psi[h * stride + h];
    unsigned prefix = 0;
    int r = 0;
    for (unsigned rest = parent; rest != 0; rest &= rest - 1, ++r) {
      const int j = std::countr_zero(rest);
      prefix |= 1u << j;
      double zr = t * psi[j * stride + h];
      const auto& lj = out.row[prefix];
      for (int q = 0; q < r; ++q) zr -= lj[q] * z[q];
      z[r] = zr;
      const double l = zr / (1.0 + out.pivot[prefix]);
      out.row[s][r] = l;
      pivot -= zr * l;
    }
    out.pivot[s] = pivot;
    const double u = 1.0 + pivot;
    // log(1 + pivot) from libm's log with the rounding of u corrected (within
    // a few ulps of log1p, and cheaper).
    out.log_det[s] = out.log_det[parent] + std::log(u) - ((u - 1.0) - pivot) / u;
    out.det_minus_one[s] = out.det_minus_one[parent] * u + pivot;
  }
}

// The patterns' probabilities over the first k measurements.
void pattern_probabilities(int k, const double* pd, DetectionPatternWorkspace& work) {
  auto& probability = work.probability;
  probability[0] = 1.0;
  for (int i = 0; i < k; ++i) {
    const unsigned half = 1u << i;
    for (unsigned s = 0; s < half; ++s) {
      probability[s | half] = probability[s] * pd[i];
      probability[s] *= 1.0 - pd[i];
    }
  }
}

// sum over first <= s < last of P(s - offset) f(s): the probabilities are of
// the patterns without the measurement that `offset` adds.
double weighted_divergences(const DivergenceForm& form, unsigned first, unsigned last, unsigned offset,
                            const DetectionPatternWorkspace& work) {
  const auto& probability = work.probability;
  const Minors &one = work.one, &a = work.alpha;
  double total = 0.0;
  if (form.kind == DivergenceForm::Kind::kKullbackLeibler) {
    for (unsigned s = first; s < last; ++s) total += probability[s - offset] * one.log_det[s];
    return 0.5 * total;
  }
  const double alpha = form.alpha, scale = 1.0 / (2.0 * (1.0 - alpha));
  for (unsigned s = first; s < last; ++s) {
    const double p = probability[s - offset];
    if (p == 0.0) continue;
    // |S| - tr (I + alpha Psi_S)^-1 = sum_{i in S} (det(S) - det(S \ i)) / det(S),
    // each difference taken between the det - 1's (no cancellation against 1).
    double trace = 0.0;
    for (unsigned rest = s; rest != 0; rest &= rest - 1) {
      trace += a.det_minus_one[s] - a.det_minus_one[s & ~(rest & (0u - rest))];
    }
    total += p * ((a.log_det[s] - alpha * one.log_det[s]) * scale + 0.5 * trace / (1.0 + a.det_minus_one[s]));
  }
  return total;
}

void minors_for(const DivergenceForm& form, unsigned first, unsigned last, const double* psi, int stride,
                DetectionPatternWorkspace& work) {
  principal_minors(first, last, psi, stride, 1.0, work.one);
  if (form.kind == DivergenceForm::Kind::kRenyi) principal_minors(first, last, psi, stride, form.alpha, work.alpha);
}

}  // namespace

double fixed_patterns(const DivergenceForm& form, int fixed, const double* psi, int stride, const double* pd,
                      DetectionPatternWorkspace& work) {
  const unsigned patterns = 1u << fixed;
  pattern_probabilities(fixed, pd, work);
  minors_for(form, 0, patterns, psi, stride, work);
  return weighted_divergences(form, 1, patterns, 0, work);
}

double with_one_more(const DivergenceForm& form, int fixed, const double* psi, int stride,
                     DetectionPatternWorkspace& work) {
  const unsigned patterns = 1u << fixed;
  minors_for(form, patterns, 2 * patterns, psi, stride, work);
  return weighted_divergences(form, patterns, 2 * patterns, patterns, work);
}

double expected_over_detection_patterns(const DivergenceForm& form, int k, const double* psi, int stride,
                                        const double* pd, DetectionPatternWorkspace& work) {
  const double without = fixed_patterns(form, k - 1, psi, stride, pd, work);
  const double with = with_one_more(form, k - 1, psi, stride, work);
  return (1.0 - pd[k - 1]) * without + pd[k - 1] * with;
}

}  // namespace infosched
