#pragma once
// The joint reward's expectation over which planned measurements arrive, for
// one Gaussian component and k scalar measurements: each measurement i
// arrives independently with probability p_i, a pattern S (the set that
// arrives) has probability prod_{i in S} p_i prod_{i not in S} (1 - p_i), and
// its value is the closed-form divergence of Psi's rows and columns S
// (expected_divergence.hpp). All 2^k patterns are summed, none cut.
//
// Every pattern's determinants det(I + t Psi_S), t = 1 and alpha, come from
// its parent's (S without its highest measurement) by one new row of an
// LDL' factor: a pattern costs O(|S|^2) and one log per determinant, against
// an eigen-decomposition each in the plain enumeration. The pivots are kept
// as d - 1 and the determinants as det - 1, which are sums of non-negative
// terms for a positive semi-definite Psi: a small Psi keeps its digits.
// Renyi's trace term uses tr (I + alpha Psi_S)^-1 = sum_{i in S} det(S \ i) /
// det(S), from the same minors.

#include <array>

#include "infosched/reward/reward.hpp"

namespace infosched {

inline constexpr int kMaxPatternMeasurements = 8;

// The intermediates, reused across calls so the kernel does not allocate.
class DetectionPatternWorkspace {
 public:
  static constexpr int kPatterns = 1 << kMaxPatternMeasurements;
  // The determinants of I + t Psi_S for every pattern S: det - 1 and log det,
  // from the LDL' rows (row[S]: the new row's multipliers, pivot[S]: d - 1).
  struct Minors {
    std::array<double, kPatterns> det_minus_one{}, log_det{}, pivot{};
    std::array<std::array<double, kMaxPatternMeasurements>, kPatterns> row{};
  };
  Minors one, alpha;
  std::array<double, kPatterns> probability{};
};

// sum_S P(S) f(Psi_S) over the 2^k patterns, f the Renyi divergence of
// order form.alpha in (0, 1) or the Kullback-Leibler divergence. `psi` is
// k x k, symmetric positive semi-definite, row-major with row stride
// `stride`; `pd` holds the k arrival probabilities in [0, 1]. 1 <= k <=
// kMaxPatternMeasurements. Nothing is checked: this is the caller's hot loop.
double expected_over_detection_patterns(const DivergenceForm& form, int k, const double* psi, int stride,
                                        const double* pd, DetectionPatternWorkspace& work);

// The same sum split for a coordinate step, where the first `fixed`
// measurements stay and the last one changes: with p the last one's
// probability, the sum is (1 - p) * fixed_patterns(...) + p * with_one_more(...).
// fixed_patterns: sum over the patterns of the first `fixed` measurements
// (0 <= fixed < kMaxPatternMeasurements), which it leaves in `work`;
// with_one_more: sum over the same patterns of P(S) f(Psi_{S + last}), for
// `psi` holding the fixed measurements' rows and columns and the last's as
// row and column `fixed`. Any number of with_one_more calls may follow one
// fixed_patterns on the same `work`.
double fixed_patterns(const DivergenceForm& form, int fixed, const double* psi, int stride, const double* pd,
                      DetectionPatternWorkspace& work);
double with_one_more(const DivergenceForm& form, int fixed, const double* psi, int stride,
                     DetectionPatternWorkspace& work);

}  // namespace infosched
