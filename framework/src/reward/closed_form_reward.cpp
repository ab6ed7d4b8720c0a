#include "infosched/reward/closed_form_reward.hpp"

#include <cmath>

#include "infosched/errors.hpp"
#include "infosched/sensing/sensor_model.hpp"

namespace infosched {

ClosedFormReward::ClosedFormReward(RewardMode mode, std::function<double(const StackedMatrix&)> divergence,
                                   std::function<double(double)> scalar)
    : mode_(mode), divergence_(std::move(divergence)), scalar_(std::move(scalar)) {}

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
    int rows = 0;
    hw.resize(kMaxStackedDim, kStateDim);
    for (const PlannedMeasurement& m : plan) {
      try {
        const double pd = m.model->detection_probability(c.mean, m.pose, m.setting);
        if (pd <= 0.0) continue;
        rows += append_whitened(m.model->jacobian(c.mean, m.pose, m.setting),
                                m.model->noise_covariance(c.mean, m.pose, m.setting), pd, hw, rows);
      } catch (const DegenerateGeometryError&) {
      }
    }
    if (rows == 0) continue;
    const StackedJacobian used = hw.topRows(rows);
    total += c.weight * divergence_(psi_from_whitened(used, c.covariance));
  }
  return total;
}

}  // namespace infosched
