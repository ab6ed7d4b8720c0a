#include "infosched/tracking/retrodict_component.hpp"

#include "infosched/math/spd.hpp"
#include "infosched/model/constant_velocity.hpp"

namespace infosched {

GaussianComponent retrodict_component(const GaussianComponent& c, double q, double tau_s) {
  if (tau_s <= 0.0) return c;
  const StateMatrix back = cv_transition(-tau_s);
  GaussianComponent out;
  out.weight = c.weight;
  out.mean = back * c.mean;
  out.covariance =
      symmetrised(StateMatrix(back * (c.covariance + cv_process_noise(q, tau_s)) * back.transpose()));
  return out;
}

}  // namespace infosched
