#include "infosched/reward/closed_form_reward.hpp"

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <vector>

#include "infosched/errors.hpp"
#include "infosched/math/spd.hpp"
#include "infosched/reward/detection_patterns.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

namespace {

// The belief in structure-of-arrays form, and the kernel's intermediates;
// one per thread, reused across calls so the kernel does not allocate.
struct KernelScratch {
  std::vector<const BeliefComponent*> components;  // those of positive weight
  std::vector<StateVector> means;
  std::vector<double> weight;
  // Covariance entries, upper triangle row by row (kUpper): the position
  // block (0, 0), (0, 2), (2, 2) with the means (all a Jacobian without
  // velocity terms needs: bearings, time differences), the rest when a
  // sensor first needs them.
  std::array<std::vector<double>, 10> covariance;
  bool have_all = false;  // the entries beyond the position block too
  ScalarLinearisations linearisations, second;
  std::vector<double> psi, value, cross, psi_second, value_second;
  // The joint kernel's: each planned measurement's linearisation, and the
  // whitened Psi entry of each pair (i <= j) of them.
  std::vector<ScalarLinearisations> planned, candidates;
  std::vector<std::vector<double>> pair_psi, candidate_psi;
  std::vector<double> candidate_total;
  std::vector<double> log_a, log_p;  // scalar_divergences' logs

  void gather_covariance(std::initializer_list<std::size_t> entries);
};
thread_local KernelScratch scratch;

constexpr std::array<std::array<int, 2>, 10> kUpper{
    {{0, 0}, {0, 1}, {0, 2}, {0, 3}, {1, 1}, {1, 2}, {1, 3}, {2, 2}, {2, 3}, {3, 3}}};

void KernelScratch::gather_covariance(std::initializer_list<std::size_t> entries) {
  const std::size_t n = components.size();
  for (const std::size_t e : entries) {
    std::vector<double>& column = covariance[e];
    column.resize(n);
    const int row = kUpper[e][0], col = kUpper[e][1];
    for (std::size_t i = 0; i < n; ++i) column[i] = components[i]->covariance(row, col);
  }
}

// log(1 + x) for x > -1 from libm's log: log(u) - ((u - 1) - x) / u with
// u = 1 + x, the first-order correction for the rounding of u (within a few
// ulps of log1p, and x itself where u rounds to 1). `inverse_u` is 1 / u,
// which the Renyi divergence needs anyway: shared, it is cheaper than log1p
// and a separate division. `log_u` is
// log(u), taken by the caller: the kernels take their logs in a pass of
// their own, so the rest vectorises.
inline double log1p_by_log(double log_u, double x, double u, double inverse_u) {
  return log_u - ((u - 1.0) - x) * inverse_u;
}

// Whether every entry is +0 or -0 (not for a NaN): the OR of the bits but
// the sign, which vectorises and, unlike a sum, is not held up by the
// latency of each step.
bool all_zero(const std::vector<double>& v) {
  std::uint64_t bits = 0;
#pragma omp simd reduction(| : bits)
  for (std::size_t i = 0; i < v.size(); ++i) bits |= std::bit_cast<std::uint64_t>(v[i]) << 1;
  return bits == 0;
}

// The closed-form divergence of a scalar measurement at each psi, in three
// passes so that all but libm's scalar log vectorise: the log arguments,
// their logs (into `log_a` and `log_p`), and the rest. Each element's
// arithmetic is the one-loop form's, operation for operation.
void scalar_divergences(const DivergenceForm& form, const std::vector<double>& psi, std::vector<double>& log_a,
                        std::vector<double>& log_p, std::vector<double>& out) {
  const std::size_t n = psi.size();
  out.resize(n);
  log_p.resize(n);
  if (form.kind == DivergenceForm::Kind::kRenyi) {
    const double alpha = form.alpha, scale = 1.0 / (2.0 * (1.0 - alpha));
    log_a.resize(n);
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i) {
      log_a[i] = 1.0 + alpha * psi[i];
      log_p[i] = 1.0 + psi[i];
    }
    for (std::size_t i = 0; i < n; ++i) {
      log_a[i] = std::log(log_a[i]);
      log_p[i] = std::log(log_p[i]);
    }
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i) {
      const double psi_i = psi[i], a = alpha * psi_i;
      const double ua = 1.0 + a, up = 1.0 + psi_i, inverse_ua = 1.0 / ua, inverse_up = 1.0 / up;
      // (1 - 1 / ua) / 2 as a / (2 ua), which keeps its digits at small psi.
      out[i] = (log1p_by_log(log_a[i], a, ua, inverse_ua) - alpha * log1p_by_log(log_p[i], psi_i, up, inverse_up)) *
                   scale +
               0.5 * a * inverse_ua;
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) log_p[i] = std::log(1.0 + psi[i]);
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i) {
      const double u = 1.0 + psi[i];
      out[i] = 0.5 * log1p_by_log(log_p[i], psi[i], u, 1.0 / u);
    }
  }
}

// The same for two stacked scalar measurements, Psi = [a b; b c]: with
// det(I + t Psi) - 1 = t (a + c) + t^2 (ac - b^2) taken directly (so small
// Psi keeps its digits), Renyi: (log det(I + alpha Psi) - alpha log det(I +
// Psi)) / (2 (1 - alpha)) + (2 - tr (I + alpha Psi)^-1) / 2; KL: log det(I +
// Psi) / 2.
struct PairDeterminants {
  double trace, det;
  double db, da;  // det(I + Psi) - 1 and det(I + alpha Psi) - 1
};
inline PairDeterminants pair_determinants(double alpha, double a, double b, double c) {
  const double trace = a + c, det = a * c - b * b;
  return {trace, det, trace + det, alpha * trace + alpha * alpha * det};
}
// The pair's divergences from `log_ub` = log(1 + db) and `log_ua` = log(1 +
// da): one function each, so a loop over components has no branch.
inline double pair_kullback_leibler(const PairDeterminants& d, double log_ub) {
  const double ub = 1.0 + d.db;
  return 0.5 * log1p_by_log(log_ub, d.db, ub, 1.0 / ub);
}
inline double pair_renyi(double alpha, const PairDeterminants& d, double log_ub, double log_ua) {
  const double ub = 1.0 + d.db;
  const double ua = 1.0 + d.da, inverse_ua = 1.0 / ua;
  // (2 - tr (I + alpha Psi)^-1) / 2 = alpha (tr + 2 alpha det) / (2 ua), free of cancellation.
  return (log1p_by_log(log_ua, d.da, ua, inverse_ua) - alpha * log1p_by_log(log_ub, d.db, ub, 1.0 / ub)) /
             (2.0 * (1.0 - alpha)) +
         0.5 * alpha * (d.trace + 2.0 * alpha * d.det) * inverse_ua;
}

bool position_only(const ScalarLinearisations& l) {
  return l.position_only || (all_zero(l.jacobian[kVx]) && all_zero(l.jacobian[kVy]));
}

// Makes sure the covariance entries a bilinear form over these Jacobians
// needs are gathered: the position block always is (gather()), the rest
// the first time a Jacobian with velocity terms needs it.
void gather_for(KernelScratch& k, bool position_block_only) {
  if (position_block_only || k.have_all) return;
  k.gather_covariance({1, 3, 4, 5, 6, 8, 9});
  k.have_all = true;
}

// out_i = a_i' P_i b_i / sqrt(Ra_i Rb_i) for every gathered component: the
// entry of the whitened Psi = W P W' between two scalar measurements (a = b:
// the diagonal entry, H P H' / R).
void whitened_form(KernelScratch& k, const ScalarLinearisations& a, const ScalarLinearisations& b,
                   bool position_block_only, std::vector<double>& out) {
  const auto n = static_cast<Eigen::Index>(k.components.size());
  using Map = Eigen::Map<const Eigen::ArrayXd>;
  const auto col = [&](const std::vector<double>& v) { return Map(v.data(), n); };
  const auto p = [&](int e) { return col(k.covariance[static_cast<std::size_t>(e)]); };
  out.resize(static_cast<std::size_t>(n));
  Eigen::Map<Eigen::ArrayXd> result(out.data(), n);
  const Map a0 = col(a.jacobian[kX]), a2 = col(a.jacobian[kY]), b0 = col(b.jacobian[kX]), b2 = col(b.jacobian[kY]);
  const auto scale = (col(a.variance) * col(b.variance)).sqrt();
  if (&a == &b) {
    // The diagonal, H P H' / R: no square root of R^2 on the hot path.
    if (position_block_only) {
      result = (a0 * a0 * p(0) + a2 * a2 * p(7) + 2.0 * (a0 * a2 * p(2))) / col(a.variance);
    } else {
      const Map a1 = col(a.jacobian[kVx]), a3 = col(a.jacobian[kVy]);
      result = (a0 * a0 * p(0) + a1 * a1 * p(4) + a2 * a2 * p(7) + a3 * a3 * p(9) +
                2.0 * (a0 * (a1 * p(1) + a2 * p(2) + a3 * p(3)) + a1 * (a2 * p(5) + a3 * p(6)) + a2 * a3 * p(8))) /
               col(a.variance);
    }
    return;
  }
  if (position_block_only) {
    result = (a0 * b0 * p(0) + a2 * b2 * p(7) + (a0 * b2 + a2 * b0) * p(2)) / scale;
  } else {
    const Map a1 = col(a.jacobian[kVx]), a3 = col(a.jacobian[kVy]), b1 = col(b.jacobian[kVx]), b3 = col(b.jacobian[kVy]);
    result = (a0 * b0 * p(0) + a1 * b1 * p(4) + a2 * b2 * p(7) + a3 * b3 * p(9) + (a0 * b1 + a1 * b0) * p(1) +
              (a0 * b2 + a2 * b0) * p(2) + (a0 * b3 + a3 * b0) * p(3) + (a1 * b2 + a2 * b1) * p(5) +
              (a1 * b3 + a3 * b1) * p(6) + (a2 * b3 + a3 * b2) * p(8)) /
             scale;
  }
}

}  // namespace

ClosedFormReward::ClosedFormReward(RewardMode mode, std::function<double(const StackedMatrix&)> divergence,
                                   std::function<double(double)> scalar, Linearisation linearisation,
                                   std::optional<DivergenceForm> form, Marginal marginal)
    : mode_(mode),
      linearisation_(linearisation),
      marginal_(marginal),
      divergence_(std::move(divergence)),
      scalar_(std::move(scalar)),
      form_(form) {
  if (marginal_ != Marginal::kState) {
    if (linearisation_ == Linearisation::kUnscented) {
      throw ParameterError("a position or velocity marginal needs linearisation 'jacobian', not 'unscented'");
    }
    form_.reset();  // the planners' objective is of the whole state
  }
  if (form_) form_->separable = mode_ == RewardMode::kSeparable;
}

std::optional<DivergenceForm> ClosedFormReward::divergence_form() const { return form_; }

namespace {

// E over which planned sensors detect (independently, each with its own P_D)
// of the value of the detected sensors' stacked rows, `value_of(rows, n)`; if
// none detects, nothing is learnt. Sensors with P_D = 1 are always in, so with
// every P_D = 1 this is one evaluation of the whole stack.
template <typename ValueOfRows>
double expected_over_detections(const StackedPsi& s, int total_rows, ValueOfRows value_of) {
  std::array<int, kMaxStackedDim> uncertain{};
  std::array<int, kMaxStackedDim> rows{};
  int u = 0;
  for (int b = 0; b < s.blocks; ++b) {
    if (s.block[b].pd < 1.0) uncertain[u++] = b;
  }
  if (u == 0) {
    for (int r = 0; r < total_rows; ++r) rows[r] = r;
    return total_rows > 0 ? value_of(rows, total_rows) : 0.0;
  }
  double total = 0.0;
  for (unsigned mask = 0; mask < (1u << u); ++mask) {
    double probability = 1.0;
    std::array<bool, kMaxStackedDim> detected{};
    for (int b = 0; b < s.blocks; ++b) detected[b] = s.block[b].pd >= 1.0;
    for (int i = 0; i < u; ++i) {
      const int b = uncertain[i];
      detected[b] = (mask >> i) & 1u;
      probability *= detected[b] ? s.block[b].pd : 1.0 - s.block[b].pd;
    }
    if (probability <= 0.0) continue;
    int n = 0;
    for (int b = 0; b < s.blocks; ++b) {
      if (!detected[b]) continue;
      for (int r = 0; r < s.block[b].rows; ++r) rows[n++] = s.block[b].row + r;
    }
    if (n == 0) continue;
    total += probability * value_of(rows, n);
  }
  return total;
}

// The divergence of the stacked Psi's rows and columns `rows`.
double divergence_of_rows(const StackedMatrix& psi, const std::array<int, kMaxStackedDim>& rows, int n,
                          const std::function<double(const StackedMatrix&)>& divergence) {
  StackedMatrix sub(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) sub(i, j) = psi(rows[i], rows[j]);
  return divergence(sub);
}

// Psi_m of the position (x, y) or velocity (vx, vy) marginal after the
// measurement whose whitened Jacobian R^-1/2 H is `hw`'s rows `rows`: the
// posterior P+ = P - P Hw' (Hw P Hw' + I)^-1 Hw P, its marginal Pm+ = L L',
// Psi_m = L^-1 Pm L^-T - I.
StackedMatrix marginal_psi(const StateMatrix& p, const StackedJacobian& hw, const std::array<int, kMaxStackedDim>& rows,
                           int n, Marginal marginal) {
  StackedJacobian used(n, kStateDim);
  for (int i = 0; i < n; ++i) used.row(i) = hw.row(rows[i]);
  const Eigen::Matrix<double, Eigen::Dynamic, kStateDim, 0, kMaxStackedDim, kStateDim> hp = used * p;
  StackedMatrix s = hp * used.transpose();
  s.diagonal().array() += 1.0;
  const StateMatrix posterior = p - hp.transpose() * s.llt().solve(hp);
  const int a = marginal == Marginal::kPosition ? kX : kVx, b = marginal == Marginal::kPosition ? kY : kVy;
  Matrix2 prior_m, posterior_m;
  prior_m << p(a, a), p(a, b), p(b, a), p(b, b);
  posterior_m << posterior(a, a), posterior(a, b), posterior(b, a), posterior(b, b);
  const Eigen::LLT<Matrix2> llt(posterior_m);
  if (llt.info() != Eigen::Success) throw NotPositiveDefiniteError("marginal posterior covariance is not positive definite");
  const Matrix2 l_inv = llt.matrixL().solve(Matrix2::Identity());
  const Matrix2 psi = l_inv * prior_m * l_inv.transpose() - Matrix2::Identity();
  return symmetrised(StackedMatrix(psi));
}

}  // namespace

StackedPsi ClosedFormReward::unscented_psi(const BeliefComponent& c, std::span<const PlannedMeasurement> plan) const {
  const auto points = ut_.sigma_points(c.mean, c.covariance);
  constexpr int n = UnscentedTransform::kPoints;
  std::array<Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxStackedDim, 1>, n> deviations;
  for (auto& d : deviations) d.resize(kMaxStackedDim);
  StackedPsi out;
  int rows = 0;
  for (const PlannedMeasurement& m : plan) {
    try {
      const double pd = m.model->detection_probability(c.mean, m.pose, m.setting);
      if (pd <= 0.0) continue;
      std::array<MeasurementVector, n> z;
      for (int i = 0; i < n; ++i) z[i] = m.model->measure(points[i], m.pose, m.setting);
      const int d = static_cast<int>(z[0].size());
      if (rows + d > kMaxStackedDim) throw ParameterError("unscented reward: too many stacked measurement components");
      MeasurementVector mean = z[0];
      MeasurementVector offset = MeasurementVector::Zero(d);
      for (int i = 0; i < n; ++i) offset += ut_.mean_weight(i) * m.model->residual(z[i], z[0]);
      mean += offset;
      const auto llt = checked_cholesky(m.model->noise_covariance(c.mean, m.pose, m.setting), "measurement noise");
      for (int i = 0; i < n; ++i) deviations[i].segment(rows, d) = llt.matrixL().solve(m.model->residual(z[i], mean));
      out.block[out.blocks++] = {rows, d, pd};
      rows += d;
    } catch (const DegenerateGeometryError&) {
    }
  }
  StackedMatrix psi = StackedMatrix::Zero(rows, rows);
  for (int i = 0; i < n; ++i) {
    const auto d = deviations[i].head(rows);
    psi += ut_.covariance_weight(i) * d * d.transpose();
  }
  out.psi = symmetrised(psi);
  return out;
}

RewardProperties ClosedFormReward::properties() const {
  return {.separable = mode_ == RewardMode::kSeparable, .deterministic = true};
}

RewardEstimate ClosedFormReward::evaluate(const BeliefView& belief,
                                          std::span<const PlannedMeasurement> plan,
                                          RandomGenerator&) const {
  if (plan.empty()) return {0.0, 0.0};
  const double v = mode_ == RewardMode::kSeparable ? separable(belief, plan) : joint(belief, plan);
  if (!std::isfinite(v)) throw NumericalError("closed-form reward is not finite");
  return {v, 0.0};
}

void ClosedFormReward::gather(const BeliefView& belief) const {
  KernelScratch& k = scratch;
  // Sized for every component, then cut to those of positive weight; the
  // position block of the covariance in the same pass (every sensor needs
  // at least it). Raw pointers: the compiler cannot tell that the stores
  // leave the vectors' own pointers alone.
  const std::size_t total = belief.components.size();
  k.components.resize(total);
  k.means.resize(total);
  k.weight.resize(total);
  for (const std::size_t e : {0, 2, 7}) k.covariance[e].resize(total);
  const BeliefComponent** components = k.components.data();
  StateVector* means = k.means.data();
  double *weight = k.weight.data(), *pxx = k.covariance[0].data(), *pxy = k.covariance[2].data(),
         *pyy = k.covariance[7].data();
  std::size_t n = 0;
  for (const BeliefComponent& c : belief.components) {
    if (!(c.weight > 0.0)) continue;
    components[n] = &c;
    means[n] = c.mean;
    weight[n] = c.weight;
    pxx[n] = c.covariance(kX, kX);
    pxy[n] = c.covariance(kX, kY);
    pyy[n] = c.covariance(kY, kY);
    ++n;
  }
  k.components.resize(n);
  k.means.resize(n);
  k.weight.resize(n);
  for (const std::size_t e : {0, 2, 7}) k.covariance[e].resize(n);
  k.have_all = false;
}

double ClosedFormReward::scalar_kernel(const PlannedMeasurement& m) const {
  KernelScratch& k = scratch;
  const std::size_t n = k.means.size();
  if (n == 0) return 0.0;
  m.model->linearise_scalar(k.means, m.pose, m.setting, k.linearisations);
  const ScalarLinearisations& l = k.linearisations;
  const bool position_block_only = position_only(l);
  gather_for(k, position_block_only);
  whitened_form(k, l, l, position_block_only, k.psi);
  // The divergence element by element: libm's log is faster here than
  // Eigen's vectorised log on SSE2 (which doubles the kernel's time).
  if (form_) {
    scalar_divergences(*form_, k.psi, k.log_a, k.log_p, k.value);
  } else {
    k.value.resize(n);
    for (std::size_t i = 0; i < n; ++i) k.value[i] = scalar_(k.psi[i]);
  }
  using Map = Eigen::Map<const Eigen::ArrayXd>;
  const auto col = [&](const std::vector<double>& v) { return Map(v.data(), static_cast<Eigen::Index>(n)); };
  return (col(k.weight) * col(l.detection) * col(k.value)).sum();
}

double ClosedFormReward::separable(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const {
  double total = 0.0;
  const bool arrays = linearisation_ == Linearisation::kJacobian && marginal_ == Marginal::kState;
  if (arrays) gather(belief);
  for (const PlannedMeasurement& m : plan) {
    if (arrays && m.model->measurement_dimension() == 1) {
      total += scalar_kernel(m);
      continue;
    }
    double sensor_total = 0.0;
    for (const BeliefComponent& c : belief.components) {
      if (c.weight <= 0.0) continue;
      if (linearisation_ == Linearisation::kUnscented) {
        const StackedPsi s = unscented_psi(c, std::span(&m, 1));
        if (s.blocks == 1) {
          const StackedMatrix& psi = s.psi;
          sensor_total += c.weight * s.block[0].pd * (psi.rows() == 1 ? scalar_(psi(0, 0)) : divergence_(psi));
        }
        continue;
      }
      try {
        const double pd = m.model->detection_probability(c.mean, m.pose, m.setting);
        if (pd <= 0.0) continue;
        const MeasurementJacobian h = m.model->jacobian(c.mean, m.pose, m.setting);
        const MeasurementMatrix r = m.model->noise_covariance(c.mean, m.pose, m.setting);
        double value;
        if (marginal_ != Marginal::kState) {
          StackedJacobian hw(h.rows(), kStateDim);
          append_whitened(h, r, 1.0, hw, 0);
          std::array<int, kMaxStackedDim> all{0, 1};
          value = divergence_(marginal_psi(c.covariance, hw, all, static_cast<int>(h.rows()), marginal_));
        } else if (h.rows() == 1) {
          const auto hr = h.row(0);
          value = scalar_(hr.dot(c.covariance * hr.transpose()) / r(0, 0));
        } else {
          StackedJacobian hw(h.rows(), kStateDim);
          append_whitened(h, r, 1.0, hw, 0);
          value = divergence_(psi_from_whitened(hw, c.covariance));
        }
        sensor_total += c.weight * pd * value;
      } catch (const DegenerateGeometryError&) {
      }
    }
    total += sensor_total;
  }
  return total / static_cast<double>(plan.size());
}

bool ClosedFormReward::joint_in_arrays(std::span<const PlannedMeasurement> plan) const {
  if (linearisation_ != Linearisation::kJacobian || marginal_ != Marginal::kState || !form_) return false;
  if (plan.size() > static_cast<std::size_t>(kMaxPatternMeasurements)) return false;
  for (const PlannedMeasurement& m : plan) {
    if (m.model->measurement_dimension() != 1) return false;
  }
  return true;
}

double ClosedFormReward::joint_scalar_kernel(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const {
  // The whole plan as its last entry added to the others.
  RewardEstimate e;
  joint_alternatives(belief, plan, plan.size() - 1, plan.last(1), std::span(&e, 1));
  return e.value;
}

void ClosedFormReward::evaluate_alternatives(const BeliefView& belief, std::span<const PlannedMeasurement> plan,
                                             std::size_t changing, std::span<const PlannedMeasurement> candidates,
                                             RandomGenerator& rng, std::span<RewardEstimate> out) const {
  const auto scalar = [](const PlannedMeasurement& m) { return m.model->measurement_dimension() == 1; };
  if (mode_ != RewardMode::kJoint || changing >= plan.size() || out.size() != candidates.size() ||
      !joint_in_arrays(plan) || !std::all_of(candidates.begin(), candidates.end(), scalar)) {
    Reward::evaluate_alternatives(belief, plan, changing, candidates, rng, out);
    return;
  }
  joint_alternatives(belief, plan, changing, candidates, out);
}

void ClosedFormReward::joint_alternatives(const BeliefView& belief, std::span<const PlannedMeasurement> plan,
                                          std::size_t changing, std::span<const PlannedMeasurement> candidates,
                                          std::span<RewardEstimate> out) const {
  gather(belief);
  KernelScratch& k = scratch;
  const std::size_t n = k.means.size(), count = candidates.size();
  if (n == 0) {
    std::fill(out.begin(), out.end(), RewardEstimate{0.0, 0.0});
    return;
  }
  const int m = static_cast<int>(plan.size()), fixed = m - 1;
  // The unchanged entries first, in plan order; the candidate last.
  k.planned.resize(static_cast<std::size_t>(fixed));
  bool position_block_only = true;
  for (int i = 0, at = 0; i < m; ++i) {
    if (static_cast<std::size_t>(i) == changing) continue;
    ScalarLinearisations& l = k.planned[at++];
    plan[i].model->linearise_scalar(k.means, plan[i].pose, plan[i].setting, l);
    position_block_only = position_block_only && position_only(l);
  }
  k.candidates.resize(count);
  for (std::size_t c = 0; c < count; ++c) {
    candidates[c].model->linearise_scalar(k.means, candidates[c].pose, candidates[c].setting, k.candidates[c]);
    position_block_only = position_block_only && position_only(k.candidates[c]);
  }
  gather_for(k, position_block_only);
  // Psi's entries for every pair, as arrays over the components (vectorised);
  // then each component's expectation over the detection patterns, the
  // unchanged entries' once. Where a sensor cannot detect a component its
  // linearisation is 0, so are its Psi entries, and its patterns carry
  // probability 0.
  k.pair_psi.resize(static_cast<std::size_t>(fixed * (fixed + 1) / 2));
  for (int i = 0, e = 0; i < fixed; ++i) {
    for (int j = i; j < fixed; ++j, ++e) whitened_form(k, k.planned[i], k.planned[j], position_block_only, k.pair_psi[e]);
  }
  k.candidate_psi.resize(count * static_cast<std::size_t>(m));
  for (std::size_t c = 0; c < count; ++c) {
    for (int i = 0; i < fixed; ++i) {
      whitened_form(k, k.planned[i], k.candidates[c], position_block_only, k.candidate_psi[c * m + i]);
    }
    whitened_form(k, k.candidates[c], k.candidates[c], position_block_only, k.candidate_psi[c * m + fixed]);
  }
  thread_local DetectionPatternWorkspace work;
  std::array<double, kMaxPatternMeasurements * kMaxPatternMeasurements> psi{};
  std::array<double, kMaxPatternMeasurements> pd{};
  k.candidate_total.assign(count, 0.0);
  for (std::size_t c = 0; c < n; ++c) {
    for (int i = 0, e = 0; i < fixed; ++i) {
      pd[i] = k.planned[i].detection[c];
      for (int j = i; j < fixed; ++j, ++e) psi[i * m + j] = psi[j * m + i] = k.pair_psi[e][c];
    }
    const double without = fixed_patterns(*form_, fixed, psi.data(), m, pd.data(), work);
    for (std::size_t a = 0; a < count; ++a) {
      for (int i = 0; i <= fixed; ++i) psi[i * m + fixed] = psi[fixed * m + i] = k.candidate_psi[a * m + i][c];
      const double p = k.candidates[a].detection[c];
      const double with = with_one_more(*form_, fixed, psi.data(), m, work);
      k.candidate_total[a] += k.weight[c] * ((1.0 - p) * without + p * with);
    }
  }
  for (std::size_t a = 0; a < count; ++a) {
    if (!std::isfinite(k.candidate_total[a])) throw NumericalError("closed-form reward is not finite");
    out[a] = {k.candidate_total[a], 0.0};
  }
}

double ClosedFormReward::joint(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const {
  // Scalar measurements vectorised over the components: two (the common plan
  // of two platforms) in closed form, more over their detection patterns.
  if (joint_in_arrays(plan)) {
    return plan.size() == 2 ? joint_pair_kernel(belief, plan) : joint_scalar_kernel(belief, plan);
  }
  return joint_per_component(belief, plan);
}

double ClosedFormReward::joint_pair_kernel(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const {
  // The whitened 2 x 2 Psi of every component from the sensors'
  // linearise_scalar, and the expectation over which of the two detect in
  // closed form, P1 P2 f(Psi) + P1 (1 - P2) f(a) + (1 - P1) P2 f(c).
  gather(belief);
  KernelScratch& k = scratch;
  const std::size_t n = k.means.size();
  if (n == 0) return 0.0;
  plan[0].model->linearise_scalar(k.means, plan[0].pose, plan[0].setting, k.linearisations);
  plan[1].model->linearise_scalar(k.means, plan[1].pose, plan[1].setting, k.second);
  const ScalarLinearisations &first = k.linearisations, &second = k.second;
  const bool position_block_only = position_only(first) && position_only(second);
  gather_for(k, position_block_only);
  whitened_form(k, first, first, position_block_only, k.psi);
  whitened_form(k, second, second, position_block_only, k.psi_second);
  whitened_form(k, first, second, position_block_only, k.cross);
  scalar_divergences(*form_, k.psi, k.log_a, k.log_p, k.value);
  scalar_divergences(*form_, k.psi_second, k.log_a, k.log_p, k.value_second);
  // The pair's divergence in passes too: its log arguments, their logs,
  // and each component's weighted expectation (into `value`, which is
  // read in the same iteration); then their sum in order.
  const double alpha = form_->alpha;
  const bool renyi = form_->kind == DivergenceForm::Kind::kRenyi;
  k.log_a.resize(n);
  k.log_p.resize(n);
#pragma omp simd
  for (std::size_t i = 0; i < n; ++i) {
    const PairDeterminants d = pair_determinants(alpha, k.psi[i], k.cross[i], k.psi_second[i]);
    k.log_p[i] = 1.0 + d.db;
    k.log_a[i] = 1.0 + d.da;
  }
  for (std::size_t i = 0; i < n; ++i) k.log_p[i] = std::log(k.log_p[i]);
  if (renyi) {
    for (std::size_t i = 0; i < n; ++i) k.log_a[i] = std::log(k.log_a[i]);
  }
  // No branch on which sensors can detect: where a P_D is 0 so is that
  // sensor's linearisation, its Psi entries and so its terms.
  const auto expectations = [&](auto pair) {
#pragma omp simd
    for (std::size_t i = 0; i < n; ++i) {
      const double p1 = first.detection[i], p2 = second.detection[i];
      const PairDeterminants d = pair_determinants(alpha, k.psi[i], k.cross[i], k.psi_second[i]);
      const double expected = p1 * (1.0 - p2) * k.value[i] + (1.0 - p1) * p2 * k.value_second[i] +
                              p1 * p2 * pair(d, k.log_p[i], k.log_a[i]);
      k.value[i] = k.weight[i] * expected;
    }
  };
  if (renyi) {
    expectations([alpha](const PairDeterminants& d, double log_ub, double log_ua) {
      return pair_renyi(alpha, d, log_ub, log_ua);
    });
  } else {
    expectations([](const PairDeterminants& d, double log_ub, double) { return pair_kullback_leibler(d, log_ub); });
  }
  double total = 0.0;
  for (std::size_t i = 0; i < n; ++i) total += k.value[i];
  return total;
}

double ClosedFormReward::joint_per_component(const BeliefView& belief,
                                             std::span<const PlannedMeasurement> plan) const {
  double total = 0.0;
  StackedJacobian hw(kMaxStackedDim, kStateDim);
  for (const BeliefComponent& c : belief.components) {
    if (c.weight <= 0.0) continue;
    if (linearisation_ == Linearisation::kUnscented) {
      const StackedPsi s = unscented_psi(c, plan);
      total += c.weight * expected_over_detections(s, static_cast<int>(s.psi.rows()), [&](const auto& rows, int n) {
                 return divergence_of_rows(s.psi, rows, n, divergence_);
               });
      continue;
    }
    StackedPsi s;
    int rows = 0;
    hw.resize(kMaxStackedDim, kStateDim);
    for (const PlannedMeasurement& m : plan) {
      try {
        const double pd = m.model->detection_probability(c.mean, m.pose, m.setting);
        if (pd <= 0.0) continue;
        const int d = append_whitened(m.model->jacobian(c.mean, m.pose, m.setting),
                                      m.model->noise_covariance(c.mean, m.pose, m.setting), 1.0, hw, rows);
        s.block[s.blocks++] = {rows, d, pd};
        rows += d;
      } catch (const DegenerateGeometryError&) {
      }
    }
    if (rows == 0) continue;
    if (marginal_ != Marginal::kState) {
      total += c.weight * expected_over_detections(s, rows, [&](const auto& used, int n) {
                 return divergence_(marginal_psi(c.covariance, hw, used, n, marginal_));
               });
      continue;
    }
    const StackedJacobian used = hw.topRows(rows);
    s.psi = psi_from_whitened(used, c.covariance);
    total += c.weight * expected_over_detections(s, rows, [&](const auto& sub, int n) {
               return divergence_of_rows(s.psi, sub, n, divergence_);
             });
  }
  return total;
}

}  // namespace infosched
