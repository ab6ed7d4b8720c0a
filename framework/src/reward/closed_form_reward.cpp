#include "infosched/reward/closed_form_reward.hpp"

#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/math/spd.hpp"

#include <array>
#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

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

double ClosedFormReward::separable(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const {
  double total = 0.0;
  for (const PlannedMeasurement& m : plan) {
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

double ClosedFormReward::joint(const BeliefView& belief, std::span<const PlannedMeasurement> plan) const {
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
