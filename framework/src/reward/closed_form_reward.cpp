#include "infosched/reward/closed_form_reward.hpp"

#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/math/spd.hpp"

#include <array>
#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

ClosedFormReward::ClosedFormReward(RewardMode mode, std::function<double(const StackedMatrix&)> divergence,
                                   std::function<double(double)> scalar, Linearisation linearisation,
                                   std::optional<DivergenceForm> form)
    : mode_(mode),
      linearisation_(linearisation),
      divergence_(std::move(divergence)),
      scalar_(std::move(scalar)),
      form_(form) {
  if (form_) form_->separable = mode_ == RewardMode::kSeparable;
}

std::optional<DivergenceForm> ClosedFormReward::divergence_form() const { return form_; }

namespace {

// E over which planned sensors detect (independently, each with its own P_D)
// of the divergence of the detected sensors' stacked measurement; if none
// detects, nothing is learnt. Sensors with P_D = 1 are always in, so with
// every P_D = 1 this is one evaluation of the whole stack.
double expected_over_detections(const StackedPsi& s, const std::function<double(const StackedMatrix&)>& divergence) {
  std::array<int, kMaxStackedDim> uncertain{};
  int u = 0;
  for (int b = 0; b < s.blocks; ++b) {
    if (s.block[b].pd < 1.0) uncertain[u++] = b;
  }
  if (u == 0) return s.psi.rows() > 0 ? divergence(s.psi) : 0.0;
  double total = 0.0;
  std::array<int, kMaxStackedDim> rows{};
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
    StackedMatrix sub(n, n);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) sub(i, j) = s.psi(rows[i], rows[j]);
    total += probability * divergence(sub);
  }
  return total;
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
        if (h.rows() == 1) {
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
      total += c.weight * expected_over_detections(unscented_psi(c, plan), divergence_);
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
    const StackedJacobian used = hw.topRows(rows);
    s.psi = psi_from_whitened(used, c.covariance);
    total += c.weight * expected_over_detections(s, divergence_);
  }
  return total;
}

}  // namespace infosched
