// Well-formed plugins for the loader and config tests: one whose factory
// throws, one with a parameter of every type, one search that escapes its
// action space, one that claims to optimise and returns its start, and one
// sensor with a wrong Jacobian (all three must fail their conformance suites).
#include <cmath>
#include <stdexcept>

#include "infosched/errors.hpp"
#include "infosched/math/angles.hpp"
#include "infosched/math/random.hpp"
#include "infosched/sensing/sensor_model.hpp"
#include "test_searches.hpp"

namespace {
using namespace infosched;

class ThrowingSearch : public test_plugins::FirstActionSearch {
 public:
  explicit ThrowingSearch(const ParameterSet& p) : FirstActionSearch(p) {
    throw std::invalid_argument("gain and mode do not go together");
  }
};

class EscapingSearch : public test_plugins::FirstActionSearch {
 public:
  using FirstActionSearch::FirstActionSearch;
  SearchResult search(const Objective& f, const ActionSpace& space,
                      std::span<const PlatformAction> previous,
                      RandomGenerator& rng) const override {
    SearchResult r = FirstActionSearch::search(f, space, previous, rng);
    for (auto& a : r.action) a.velocity = {1e4, 0.0};  // far outside any test space
    return r;
  }
};

// Claims to optimise but returns its start (the first action of each platform).
class LazyOptimiser : public test_plugins::FirstActionSearch {
 public:
  explicit LazyOptimiser(const ParameterSet& p) : FirstActionSearch(p, {.optimises = true}) {}
};

// Picks the first action, but throws at a decision with the given
// probability: a run that fails in some realisation (the MPI failure test).
class FailsSometimes : public test_plugins::FirstActionSearch {
 public:
  explicit FailsSometimes(const ParameterSet& p) : FirstActionSearch(p), probability_(p.real("probability")) {}
  SearchResult search(const Objective& f, const ActionSpace& space, std::span<const PlatformAction> previous,
                      RandomGenerator& rng) const override {
    if (uniform01(rng) < probability_) throw std::runtime_error("fails_sometimes: injected failure");
    return FirstActionSearch::search(f, space, previous, rng);
  }

 private:
  double probability_;
};

// A bearings sensor whose Jacobian has one sign wrong.
class WrongJacobianSensor : public SensorModel {
 public:
  explicit WrongJacobianSensor(const ParameterSet&) {}
  int measurement_dimension() const override { return 1; }
  std::span<const SettingSpec> settings() const override { return {}; }
  MeasurementSpace measurement_space(const PlatformPose&, const SensorSetting&) const override {
    MeasurementSpace s;
    s.components[0] = {true, -kPi, kPi};
    return s;
  }
  MeasurementVector measure(const StateVector& x, const PlatformPose& pose,
                            const SensorSetting&) const override {
    if (!x.allFinite()) throw DegenerateGeometryError("non-finite state");
    const Vector2 d = position_of(x) - pose.position;
    if (d.norm() < 1e-3) throw DegenerateGeometryError("at the sensor");
    MeasurementVector z(1);
    z[0] = std::atan2(d.y(), d.x());
    return z;
  }
  MeasurementJacobian jacobian(const StateVector& x, const PlatformPose& pose,
                               const SensorSetting&) const override {
    const Vector2 d = position_of(x) - pose.position;
    MeasurementJacobian h = MeasurementJacobian::Zero(1, kStateDim);
    h(0, kX) = d.y() / d.squaredNorm();  // the bug: should be -d.y() / r^2
    h(0, kY) = d.x() / d.squaredNorm();
    return h;
  }
  MeasurementMatrix noise_covariance(const StateVector&, const PlatformPose&,
                                     const SensorSetting&) const override {
    return MeasurementMatrix::Constant(1, 1, 1e-3);
  }
  MeasurementVector residual(const MeasurementVector& a, const MeasurementVector& b) const override {
    MeasurementVector r(1);
    r[0] = wrap_angle(a[0] - b[0]);
    return r;
  }
  double detection_probability(const StateVector&, const PlatformPose&,
                               const SensorSetting&) const override {
    return 1.0;
  }
  MeasurementVector sample(const StateVector& x, const PlatformPose& pose, const SensorSetting& s,
                           RandomGenerator& rng) const override {
    MeasurementVector z = measure(x, pose, s);
    z[0] = wrap_angle(z[0] + std::sqrt(1e-3) * standard_normal(rng));
    return z;
  }
  GaussianMixture birth_density(const MeasurementVector& z, const PlatformPose& pose,
                                const SensorSetting&, const BirthOptions&) const override {
    GaussianComponent c;
    c.mean << pose.position.x() + 1000 * std::cos(z[0]), 0, pose.position.y() + 1000 * std::sin(z[0]), 0;
    c.covariance = StateMatrix::Identity() * 1e8;
    return GaussianMixture({c});
  }
};

// Declares a measurement space of zero volume: false alarms cannot be drawn
// over it (the config must refuse a false-alarm rate for it).
class PointSpaceSensor final : public WrongJacobianSensor {
 public:
  using WrongJacobianSensor::WrongJacobianSensor;
  MeasurementSpace measurement_space(const PlatformPose&, const SensorSetting&) const override {
    MeasurementSpace s;
    s.components[0] = {false, 0.0, 0.0};
    return s;
  }
};

std::vector<PluginDescriptor> plugins() {
  return {
      search_plugin<ThrowingSearch>("throws_on_create", "1.0.0", "factory always throws", {}),
      search_plugin<test_plugins::FirstActionSearch>(
          "schema_demo", "1.0.0", "a parameter of every type",
          {ParameterSpec::real("gain", "", "required, in (0, 10]").greater_than(0).at_most(10),
           ParameterSpec::integer("count", "", "at least 1").defaults_to(std::int64_t{3}).at_least(1),
           ParameterSpec::boolean("enabled", "a flag").defaults_to(true),
           ParameterSpec::string("mode", "one of two").defaults_to(std::string("fast")).one_of({"fast", "exact"}),
           ParameterSpec::real_list("weights", "", "non-negative reals")
               .defaults_to(std::vector<double>{1.0})
               .at_least(0.0)}),
      search_plugin<EscapingSearch>("escapes", "1.0.0", "returns actions outside the space", {}),
      search_plugin<LazyOptimiser>("lazy_optimiser", "1.0.0", "claims to optimise, returns its start", {}),
      search_plugin<FailsSometimes>("fails_sometimes", "1.0.0", "first action; throws at a decision now and then",
                                    {ParameterSpec::real("probability", "", "per decision, in [0, 1]")
                                         .defaults_to(0.01)
                                         .at_least(0)
                                         .at_most(1)}),
      sensor_plugin<WrongJacobianSensor>("wrong_jacobian", "1.0.0", "Jacobian sign bug", {}),
      sensor_plugin<PointSpaceSensor>("point_space", "1.0.0", "measurement space of zero volume", {}),
  };
}
}  // namespace

INFOSCHED_PLUGIN_LIBRARY(plugins)
