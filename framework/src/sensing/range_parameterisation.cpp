#include "infosched/sensing/range_parameterisation.hpp"

#include <cmath>

#include "infosched/errors.hpp"

namespace infosched {

std::vector<RangeComponent> range_parameterisation(const BirthOptions& o) {
  const std::string invalid = o.validate();
  if (!invalid.empty()) throw ParameterError("birth options: " + invalid);
  const double n = o.components;
  const double rho = std::pow(o.max_range_m / o.min_range_m, 1.0 / n);
  const double cv = 2.0 * (rho - 1.0) / ((rho + 1.0) * std::sqrt(12.0));
  std::vector<RangeComponent> out;
  out.reserve(static_cast<std::size_t>(o.components));
  for (int i = 1; i <= o.components; ++i) {
    const double r = 0.5 * o.min_range_m * (std::pow(rho, i) + std::pow(rho, i - 1));
    out.push_back({r, cv * r});
  }
  return out;
}

GaussianComponent birth_component(double weight, const Vector2& position,
                                  const Matrix2& position_covariance, double velocity_std_mps) {
  GaussianComponent c;
  c.weight = weight;
  c.mean << position.x(), 0.0, position.y(), 0.0;
  c.covariance.setZero();
  c.covariance(kX, kX) = position_covariance(0, 0);
  c.covariance(kX, kY) = c.covariance(kY, kX) = 0.5 * (position_covariance(0, 1) + position_covariance(1, 0));
  c.covariance(kY, kY) = position_covariance(1, 1);
  c.covariance(kVx, kVx) = c.covariance(kVy, kVy) = velocity_std_mps * velocity_std_mps;
  return c;
}

}  // namespace infosched
