// Out-of-line destructors and defaults of the plugin interfaces, so their
// vtables and type information live in the core library (one definition for
// the framework and every plugin).

#include "infosched/errors.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/sensing/sensor_model.hpp"

#include <string>
#include <vector>

namespace infosched {

SensorModel::~SensorModel() = default;
Reward::~Reward() = default;
Objective::~Objective() = default;
ActionSearch::~ActionSearch() = default;

std::optional<DivergenceForm> Reward::divergence_form() const { return std::nullopt; }

void Reward::evaluate_alternatives(const BeliefView& belief, std::span<const PlannedMeasurement> plan,
                                   std::size_t changing, std::span<const PlannedMeasurement> candidates,
                                   RandomGenerator& rng, std::span<RewardEstimate> out) const {
  if (changing >= plan.size() || out.size() != candidates.size()) {
    throw ParameterError("evaluate_alternatives: entry " + std::to_string(changing) + " of a plan of " +
                         std::to_string(plan.size()) + ", " + std::to_string(candidates.size()) +
                         " candidates for " + std::to_string(out.size()) + " results");
  }
  std::vector<PlannedMeasurement> trial(plan.begin(), plan.end());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    trial[changing] = candidates[i];
    out[i] = evaluate(belief, trial, rng);
  }
}
const DecisionContext* Objective::context() const { return nullptr; }
bool SensorModel::position_derivatives(const StateVector&, const PlatformPose&, const SensorSetting&,
                                       LinearisationAtPose&) const {
  return false;
}

std::optional<BearingGeometry> SensorModel::bearing_geometry(const PlatformPose&, const SensorSetting&) const {
  return std::nullopt;
}

void Objective::evaluate_platform(int platform, std::span<const PlatformAction> base,
                                  std::span<const PlatformAction> candidates,
                                  std::span<double> rewards) const {
  std::vector<PlatformAction> joint(base.begin(), base.end());
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    joint[static_cast<std::size_t>(platform)] = candidates[i];
    rewards[i] = evaluate(joint);
  }
}

}  // namespace infosched
