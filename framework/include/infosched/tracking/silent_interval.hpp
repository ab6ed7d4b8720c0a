#pragma once
// What an interval without a detection says about a Bernoulli track, in the
// continuous-time model the tracker uses: a target detected by its receivers
// as a Poisson process of rate Lambda (the sum over receivers of P_D times the
// pulse rate), dying at rate mu (exponential lifetime). Over an interval tau
// with no detection from the track:
//
//   alive throughout and silent:  A = r sum_a w_a exp(-(mu + Lambda_a) tau)
//   died after a silent stretch:  D = r sum_a w_a mu / (mu + Lambda_a) (1 - exp(-(mu + Lambda_a) tau))
//   never existed:                N = 1 - r
//
// The interval's likelihood is A + D + N, the existence after it A / (A + D + N),
// and the density given existence re-weights component a by exp(-Lambda_a tau).

#include <span>

namespace infosched {

struct SilentIntervalResult {
  double existence = 0.0;       // r after the interval
  double log_likelihood = 0.0;  // log P(no detection from this track | r, density)
};

// `weights` (normalised) and `detection_rates_hz` (Lambda_a >= 0) per
// component; `posterior_weights` (same size) receives the re-weighted,
// normalised component weights. `death_rate_hz` >= 0, `tau_s` >= 0.
SilentIntervalResult silent_interval(double existence, double death_rate_hz, std::span<const double> weights,
                                     std::span<const double> detection_rates_hz, double tau_s,
                                     std::span<double> posterior_weights);

}  // namespace infosched
