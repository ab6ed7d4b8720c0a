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
//
// Where a track knows when its emitter's beam passes a receiver
// (missed_pulses.hpp), that receiver's detections are not a Poisson process
// but pulses at known times: each pulse k the interval holds, at offset s_k,
// was missed with probability 1 - P_D,k if the target was alive then. With
// the pulses sorted, 0 = s_0 <= s_1 <= ... <= s_J <= s_{J+1} = tau and
// m_j = prod_{k <= j} (1 - P_D,k), h_a = mu + Lambda_a:
//
//   A = r sum_a w_a m_J exp(-h_a tau)
//   D = r sum_a w_a sum_{j=0..J} m_j mu / h_a (exp(-h_a s_j) - exp(-h_a s_{j+1}))
//
// and component a is re-weighted by m_J exp(-Lambda_a tau). Without pulses
// this is the form above.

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

// A pulse the track should have been heard at: its offset in the interval
// (in [0, tau]) and the probability it was detected had the target lived.
struct MissedPulse {
  double offset_s = 0.0;
  double detection_probability = 0.0;
};

// One component's detections over the interval: the Poisson rate of the
// receivers whose pulse times it does not know, and the pulses it does,
// sorted by offset.
struct ComponentSilence {
  double detection_rate_hz = 0.0;
  std::span<const MissedPulse> pulses;
};

SilentIntervalResult silent_interval(double existence, double death_rate_hz, std::span<const double> weights,
                                     std::span<const ComponentSilence> components, double tau_s,
                                     std::span<double> posterior_weights);

}  // namespace infosched
