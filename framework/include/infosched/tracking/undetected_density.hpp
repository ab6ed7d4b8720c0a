#pragma once
// The targets not yet detected: a Poisson intensity over a rectangle of the
// plane, held on a grid of square cells (the Poisson part of a Poisson
// multi-Bernoulli mixture). In the tracker's continuous-time model an
// undetected target at x is detected at rate Lambda(x) (the sum over the
// known receivers of pulse rate x P_D at x), dies at rate mu and new ones
// appear uniformly at rate b over the region, so a cell's expected number of
// undetected targets follows
//   d lambda / dt = b_c - (mu + Lambda_c) lambda,
// solved exactly over each interval with the receivers fixed. A detection
// needs no correction: the intensity of what is still undetected after a
// look is (1 - P_D) times that before, whatever was detected.
// Approximation: the intensity does not move. Targets that drift between
// cells are not carried, so a cell swept by a receiver refills only through
// appearances, not from its neighbours.

#include <span>
#include <string>
#include <vector>

#include "infosched/math/types.hpp"

namespace infosched {

struct UndetectedOptions {
  // The region (m); x_max_m <= x_min_m: no intensity is kept.
  double x_min_m = 0.0;
  double x_max_m = 0.0;
  double y_min_m = 0.0;
  double y_max_m = 0.0;
  double cell_m = 500.0;            // side of a cell (the last row or column may be narrower)
  double expected_targets = 0.0;    // undetected targets in the region at t = 0
  double appearance_rate_hz = 0.0;  // targets appearing per second in the region
  // Whether a measurement's weight of coming from a new target adds what the
  // intensity expects a first detection there to be (first_detection.hpp),
  // as in a Poisson multi-Bernoulli mixture, to the birth rate's.
  bool births = false;

  bool enabled() const { return x_max_m > x_min_m; }
  // Empty if valid, else a message naming the field (as the config spells
  // it) and what it allows.
  std::string validate() const;
};

class UndetectedDensity {
 public:
  // Throws ParameterError on invalid options or a lifetime <= 0.
  UndetectedDensity(const UndetectedOptions& options, double target_lifetime_s);

  std::size_t cells() const { return centres_.size(); }
  std::span<const Vector2> centres() const { return centres_; }
  // Each cell's width and height (m).
  std::span<const Vector2> sizes() const { return sizes_; }
  // lambda_c: the expected number of undetected targets in each cell.
  std::span<const double> expected() const { return expected_; }
  double total() const;
  // Cell c as a Gaussian: its centre at rest, its spread in position that of
  // a uniform over it, and `velocity_std_mps` per velocity axis.
  StateVector cell_mean(std::size_t c) const;
  StateMatrix cell_covariance(std::size_t c, double velocity_std_mps) const;

  // Advances by tau_s >= 0 with each cell's detection rate Lambda_c >= 0
  // (one per cell) held over the interval.
  void advance(double tau_s, std::span<const double> detection_rates_hz);
  // What advance would leave, into `out` (one per cell), without changing
  // the density.
  void predicted(double tau_s, std::span<const double> detection_rates_hz, std::span<double> out) const;

 private:
  std::vector<Vector2> centres_;
  std::vector<Vector2> sizes_;
  std::vector<double> expected_;
  std::vector<double> appearance_hz_;  // b_c, each cell's share of the rate by area
  double death_rate_hz_ = 0.0;
};

}  // namespace infosched
