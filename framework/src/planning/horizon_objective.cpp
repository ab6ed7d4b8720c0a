#include "infosched/planning/horizon_objective.hpp"

#include <algorithm>
#include <cmath>

#include "infosched/errors.hpp"
#include "planning/horizon_plan.hpp"

namespace infosched {

HorizonObjective::HorizonObjective(const DecisionContext& context, const ActionSpace& space,
                                   std::span<const PlatformAction> base, const HorizonOptions& options)
    : plan_(std::make_unique<HorizonPlan>(context, space, base, options)) {}
HorizonObjective::~HorizonObjective() = default;
HorizonObjective::HorizonObjective(HorizonObjective&&) noexcept = default;
HorizonObjective& HorizonObjective::operator=(HorizonObjective&&) noexcept = default;

int HorizonObjective::steps() const { return plan_->steps(); }
int HorizonObjective::parameter_count() const { return plan_->parameter_count(); }
const std::vector<int>& HorizonObjective::planned_platforms() const { return plan_->planned_platforms(); }

std::vector<double> HorizonObjective::parameters_holding(std::span<const PlatformAction> joint) const {
  return plan_->parameters_holding(joint);
}
std::vector<double> HorizonObjective::parameters_shifted(std::span<const double> previous) const {
  return plan_->parameters_shifted(previous);
}
double HorizonObjective::prepare(std::span<const double> parameters) { return plan_->prepare(parameters); }
JointAction HorizonObjective::first_action() const { return plan_->first_action(); }
void HorizonObjective::hold_choices(bool hold) { plan_->hold_choices(hold); }

namespace {
void check_size(std::size_t size, int expected, const char* what) {
  if (static_cast<int>(size) != expected) {
    throw ParameterError(std::string(what) + " of " + std::to_string(expected) + " parameters was expected, not " +
                         std::to_string(size));
  }
}
}  // namespace

double HorizonObjective::value(std::span<const double> parameters) const {
  check_size(parameters.size(), parameter_count(), "a plan");
  return plan_->value(parameters.data(), nullptr);
}

double HorizonObjective::gradient(std::span<const double> parameters, std::span<double> gradient) const {
  check_size(parameters.size(), parameter_count(), "a plan");
  check_size(gradient.size(), parameter_count(), "a gradient");
  return plan_->value(parameters.data(), gradient.data());
}

Vector2 squashed_velocity(double qx, double qy, double max_speed) {
  const double r2 = qx * qx + qy * qy;
  // tanh(r) / r to O(r^4) near 0, where the quotient loses its digits
  const double scale = r2 < 1e-12 ? 1.0 - r2 / 3.0 : std::tanh(std::sqrt(r2)) / std::sqrt(r2);
  return {max_speed * scale * qx, max_speed * scale * qy};
}

Vector2 unsquashed_velocity(const Vector2& velocity, double max_speed) {
  const double ratio = std::min(velocity.norm() / max_speed, 1.0 - 1e-6);
  return velocity.norm() > 0.0 ? Vector2(std::atanh(ratio) * velocity.normalized()) : Vector2::Zero();
}

}  // namespace infosched
