// Out-of-line destructors and defaults of the plugin interfaces, so their
// vtables and type information live in the core library (one definition for
// the framework and every plugin).

#include "infosched/reward/reward.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/search/objective.hpp"
#include "infosched/sensing/sensor_model.hpp"

#include <vector>

namespace infosched {

SensorModel::~SensorModel() = default;
Reward::~Reward() = default;
Objective::~Objective() = default;
ActionSearch::~ActionSearch() = default;

std::optional<DivergenceForm> Reward::divergence_form() const { return std::nullopt; }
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
