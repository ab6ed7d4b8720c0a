// The intensity of targets not yet detected: its rate equation by hand and
// against a simulated Poisson process, the tracker's thinning of it at its
// receivers, and the reward term a policy adds for it (by hand, and against
// the Monte Carlo reward).

#include "infosched/tracking/undetected_density.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "infosched/config/experiment_config.hpp"
#include "infosched/conformance/linear_position_sensor.hpp"
#include "infosched/conformance/load_plugin.hpp"
#include "infosched/errors.hpp"
#include "infosched/math/random.hpp"
#include "infosched/policy/reward_objective.hpp"
#include "infosched/tracking/multi_bernoulli_mixture_tracker.hpp"
#include "support/bearing_sensor.hpp"
#include "support/config_error.hpp"

namespace infosched {
namespace {

const std::filesystem::path kBuiltins = INFOSCHED_BUILTIN_PLUGIN_DIR;

UndetectedOptions region(double x_max, double y_max, double cell, double expected, double appearance) {
  UndetectedOptions o;
  o.x_max_m = x_max;
  o.y_max_m = y_max;
  o.cell_m = cell;
  o.expected_targets = expected;
  o.appearance_rate_hz = appearance;
  return o;
}

TEST(UndetectedDensity, FollowsItsRateEquationByHand) {
  // One cell: lambda(tau) = lambda0 e^{-h tau} + b / h (1 - e^{-h tau}),
  // h = mu + Lambda.
  UndetectedDensity d(region(1000, 1000, 1000, 0.7, 0.01), 50.0);
  ASSERT_EQ(d.cells(), 1u);
  const double rate = 0.3, h = 0.02 + rate;
  const double by_hand = 0.7 * std::exp(-h * 4.0) + 0.01 / h * (1.0 - std::exp(-h * 4.0));
  std::vector<double> out(1);
  d.predicted(4.0, std::vector{rate}, out);
  EXPECT_NEAR(out[0], by_hand, 1e-15);
  // Intervals compose; prediction leaves the density as it was.
  EXPECT_EQ(d.expected()[0], 0.7);
  d.advance(1.5, std::vector{rate});
  d.advance(2.5, std::vector{rate});
  EXPECT_NEAR(d.expected()[0], by_hand, 1e-15);
  // Long unseen, it settles where appearance balances loss.
  d.advance(1e4, std::vector{0.0});
  EXPECT_NEAR(d.expected()[0], 0.01 * 50.0, 1e-12);
}

TEST(UndetectedDensity, ItsCellsCoverTheRegionByArea) {
  UndetectedOptions o = region(1200, 700, 500, 2.0, 0.1);
  o.x_min_m = -300.0;  // 1500 m wide: three full columns; 700 m tall: a full row and one of 200 m
  const UndetectedDensity d(o, 100.0);
  ASSERT_EQ(d.cells(), 6u);
  double expected = 0.0, area = 0.0;
  for (std::size_t c = 0; c < d.cells(); ++c) {
    expected += d.expected()[c];
    area += d.sizes()[c].prod();
    EXPECT_NEAR(d.expected()[c], 2.0 * d.sizes()[c].prod() / (1500.0 * 700.0), 1e-15);
  }
  EXPECT_NEAR(expected, 2.0, 1e-14);
  EXPECT_NEAR(area, 1500.0 * 700.0, 1e-9);
  EXPECT_EQ(d.centres()[0], Vector2(-50.0, 250.0));
  EXPECT_EQ(d.centres()[5], Vector2(950.0, 600.0));
  EXPECT_EQ(d.sizes()[5], Vector2(500.0, 200.0));
}

// Targets of a Poisson process, each alive for an exponential lifetime and
// detected at the first event of a Poisson process whose rate changes
// between intervals (receivers that move): the mean number still alive and
// undetected in each cell at the end is what the density predicts.
TEST(UndetectedDensity, MatchesASimulatedPoissonProcess) {
  const double lifetime = 40.0, x_max = 2000.0;
  const UndetectedOptions o = region(x_max, 1000, 1000, 3.0, 0.05);  // two cells
  UndetectedDensity d(o, lifetime);
  const std::vector<double> durations{3.0, 5.0, 2.0};
  const std::vector<std::vector<double>> rates{{0.4, 0.0}, {0.1, 0.3}, {0.0, 0.8}};
  for (std::size_t k = 0; k < durations.size(); ++k) d.advance(durations[k], rates[k]);
  const double end = 10.0;
  // The detection hazard accumulated from time s to the end, in cell c.
  const auto hazard_from = [&](double s, std::size_t c) {
    double t = 0.0, total = 0.0;
    for (std::size_t k = 0; k < durations.size(); ++k) {
      const double from = std::max(t, s), to = t + durations[k];
      if (to > from) total += rates[k][c] * (to - from);
      t = to;
    }
    return total;
  };
  const auto poisson = [](double mean, RandomGenerator& rng) {
    int n = 0;
    for (double t = -std::log(1.0 - uniform01(rng)); t < mean; t -= std::log(1.0 - uniform01(rng))) ++n;
    return n;
  };
  auto rng = make_keyed_generator(77);
  const int runs = 40000;
  std::vector<double> count(2, 0.0);
  const auto undetected_at_end = [&](double start, std::size_t c) {
    const bool alive = -lifetime * std::log(1.0 - uniform01(rng)) > end - start;
    const bool unseen = -std::log(1.0 - uniform01(rng)) > hazard_from(start, c);
    return alive && unseen;
  };
  for (int run = 0; run < runs; ++run) {
    for (int n = poisson(3.0, rng); n > 0; --n) {
      const std::size_t c = uniform01(rng) * x_max < 1000.0 ? 0 : 1;
      count[c] += undetected_at_end(0.0, c);
    }
    for (int n = poisson(0.05 * end, rng); n > 0; --n) {
      const std::size_t c = uniform01(rng) * x_max < 1000.0 ? 0 : 1;
      count[c] += undetected_at_end(end * uniform01(rng), c);
    }
  }
  for (std::size_t c = 0; c < 2; ++c) {
    const double mean = count[c] / runs;
    // The count in a cell is Poisson: its standard error is sqrt(mean / runs).
    EXPECT_NEAR(mean, d.expected()[c], 4.0 * std::sqrt(d.expected()[c] / runs)) << "cell " << c;
  }
}

TEST(UndetectedDensity, RefusesABadRegion) {
  const auto problem = [](UndetectedOptions o) { return o.validate(); };
  EXPECT_EQ(problem(UndetectedOptions{}), "");
  UndetectedOptions o = region(1000, 1000, 100, 1.0, 0.0);
  EXPECT_EQ(problem(o), "");
  o.y_max_m = -5.0;
  EXPECT_NE(problem(o).find("y_max_m"), std::string::npos);
  o = region(1e6, 1e6, 100, 1.0, 0.0);
  EXPECT_NE(problem(o).find("cell_m"), std::string::npos) << "10^8 cells";
  o = region(0, 0, 100, 1.0, 0.0);
  EXPECT_NE(problem(o).find("need a region"), std::string::npos);
  o = region(0, 0, 100, 0.0, 0.0);
  o.births = true;
  EXPECT_NE(problem(o).find("births need a region"), std::string::npos);
  o = region(1000, 1000, 100, -1.0, 0.0);
  EXPECT_NE(problem(o).find("expected_targets"), std::string::npos);
  EXPECT_THROW(UndetectedDensity(region(1000, 1000, 100, 1.0, 0.0), 0.0), ParameterError);
  // Rates and outputs one per cell, an interval >= 0, rates >= 0.
  UndetectedDensity d(region(1000, 1000, 500, 1.0, 0.0), 100.0);
  std::vector<double> out(4);
  EXPECT_THROW(d.predicted(1.0, std::vector<double>(3, 0.1), out), ParameterError);
  EXPECT_THROW(d.advance(1.0, std::vector<double>(5, 0.1)), ParameterError);
  EXPECT_THROW(d.predicted(-1.0, std::vector<double>(4, 0.1), out), ParameterError);
  EXPECT_THROW(d.advance(1.0, std::vector<double>{0.1, std::nan(""), 0.1, 0.1}), NumericalError);
  EXPECT_THROW(d.advance(1.0, std::vector<double>{0.1, -0.2, 0.1, 0.1}), NumericalError);
  EXPECT_NEAR(d.total(), 1.0, 1e-15) << "a refused advance leaves the density as it was";
}

Measurement position_measurement(double t, Vector2 receiver, Vector2 target) {
  Measurement m;
  m.time_s = t;
  m.pose.position = receiver;
  m.pose.time_s = t;
  m.value = MeasurementVector(2);
  m.value << target.x(), target.y();
  return m;
}

TEST(MultiBernoulliMixtureTracker, ThinsTheUndetectedIntensityAtItsReceiversAndLeavesTheTracksAlone) {
  TrackerOptions options;
  options.model.pulse_rate_hz = 0.5;
  options.model.target_lifetime_s = 200.0;
  options.model.birth.velocity_std_mps = 20.0;
  options.model.birth_rate_hz = 0.0;
  GaussianMixture track;
  GaussianComponent c;
  c.mean << 500, 0, 500, 0;
  c.covariance = StateMatrix::Identity() * 100.0;
  track.add(c);
  options.model.initial_tracks = {track};
  TrackerOptions with_undetected = options;
  with_undetected.undetected = region(2000, 1000, 1000, 1.0, 0.0);
  MultiBernoulliMixtureTracker plain(options), tracker(with_undetected);
  const conformance::LinearPositionSensor sensor(10.0, 0.8);
  for (MultiBernoulliMixtureTracker* t : {&plain, &tracker}) {
    t->update(position_measurement(1.0, {0, 0}, {505, 498}), sensor, 0.0);
    t->update(position_measurement(5.0, {0, 0}, {503, 501}), sensor, 0.0);
  }
  const BeliefView a = plain.belief(7.0), b = tracker.belief(7.0);
  EXPECT_TRUE(a.undetected.empty());
  ASSERT_EQ(a.components.size(), b.components.size());
  for (std::size_t i = 0; i < a.components.size(); ++i) {
    EXPECT_EQ(a.components[i].weight, b.components[i].weight);
    EXPECT_EQ(a.components[i].mean, b.components[i].mean);
  }
  // No receiver until t = 1, then P_D 0.8 at 0.5 pulses/s for 4 s, and for
  // 2 more to the belief's time.
  const double mu = 1.0 / 200.0, h = mu + 0.5 * 0.8;
  const double by_hand = 0.5 * std::exp(-mu * 1.0) * std::exp(-h * 6.0);
  ASSERT_EQ(b.undetected.size(), 2u);
  for (std::size_t k = 0; k < 2; ++k) {
    const BeliefComponent& cell = b.undetected[k];
    EXPECT_NEAR(cell.weight, by_hand, 1e-14);
    EXPECT_NEAR(cell.existence, 1.0 - std::exp(-by_hand), 1e-14);
    EXPECT_EQ(cell.mean, StateVector(500.0 + 1000.0 * k, 0.0, 500.0, 0.0));
    EXPECT_NEAR(cell.covariance(kX, kX), 1e6 / 12.0, 1e-9);
    EXPECT_NEAR(cell.covariance(kVy, kVy), 400.0, 1e-12);
    EXPECT_EQ(cell.covariance(kX, kY), 0.0);
  }
  EXPECT_NEAR(tracker.undetected().total(), 2.0 * 0.5 * std::exp(-mu * 1.0) * std::exp(-h * 4.0), 1e-14);
}

// The Renyi (alpha) divergence's closed form for a scalar psi.
double renyi_of(double psi, double alpha) {
  return std::log((alpha * psi + 1.0) / std::pow(psi + 1.0, alpha)) / (2.0 * (1.0 - alpha)) +
         0.5 * (1.0 - 1.0 / (alpha * psi + 1.0));
}

struct TermCase {
  conformance::LinearPositionSensor sensor{25.0, 0.7};
  std::vector<PlatformAtDecision> platforms;
  BeliefView belief;
  TermCase() {
    for (double x : {0.0, 3000.0}) {
      PlatformAtDecision p;
      p.now.position = {x, 0.0};
      p.scripted_future = p.now;
      p.sensors = {&sensor};
      platforms.push_back(p);
    }
    belief.hypothesis_probabilities = {1.0};
    BeliefComponent tracked;
    tracked.weight = 1.0;
    tracked.mean << 1000, 5, 1000, -5;
    tracked.covariance = Eigen::Vector4d(400.0, 25.0, 900.0, 25.0).asDiagonal();
    belief.components.push_back(tracked);
    for (int c = 0; c < 2; ++c) {
      BeliefComponent cell;
      cell.weight = 0.3 + 0.2 * c;
      cell.mean << 2000.0 * c, 0.0, 4000.0, 0.0;
      cell.covariance = Eigen::Vector4d(250.0 * 250.0 / 12.0, 400.0, 500.0 * 500.0 / 12.0, 400.0).asDiagonal();
      cell.target = c;
      belief.undetected.push_back(cell);
    }
  }
};

TEST(UndetectedTerm, AddsEachCellsClosedFormTimesItsExpectedTargets) {
  // A position sensor: Psi = diag(P_xx, P_yy) / sigma^2, whose divergence is
  // the sum of the scalar one over the two. Separable: the mean over the two
  // platforms' terms.
  const TermCase t;
  const auto renyi = conformance::load_reward_plugin(kBuiltins / "infosched_reward_renyi.so", "renyi",
                                                     {{"mode", std::string("separable")}});
  const auto term = [&](const BeliefComponent& c) {
    const double s2 = 25.0 * 25.0;
    return c.weight * 0.7 * (renyi_of(c.covariance(kX, kX) / s2, 0.5) + renyi_of(c.covariance(kY, kY) / s2, 0.5));
  };
  const double tracked = term(t.belief.components[0]);
  const double cells = term(t.belief.undetected[0]) + term(t.belief.undetected[1]);
  auto rng = make_keyed_generator(5);
  const std::vector<PlatformAction> joint(2);
  DecisionContext context;
  context.belief = &t.belief;
  for (const double w : {0.0, 0.4, 3.0}) {
    context.undetected_weight = w;
    const RewardObjective objective(*renyi, t.belief, t.platforms, 2.0, rng, &context);
    // Each platform sees the same: the mean of two equal terms.
    EXPECT_NEAR(objective.evaluate(joint), tracked + w * cells, 1e-12 * (tracked + w * cells)) << "w = " << w;
  }
}

TEST(UndetectedTerm, AStepOfOnePlatformScoresWhatTheWholePlanDoes) {
  TermCase t;
  for (const std::string mode : {"separable", "joint"}) {
    const auto r = conformance::load_reward_plugin(kBuiltins / "infosched_reward_renyi.so", "renyi",
                                                   {{"mode", mode}});
    for (auto& p : t.platforms) p.controlled = true;
    DecisionContext context;
    context.belief = &t.belief;
    context.undetected_weight = 1.5;
    auto rng = make_keyed_generator(6);
    const RewardObjective objective(*r, t.belief, t.platforms, 2.0, rng, &context);
    std::vector<PlatformAction> base(2), candidates(3);
    for (std::size_t i = 0; i < candidates.size(); ++i) candidates[i].velocity = {40.0 * i, -30.0 * i};
    std::vector<double> step(candidates.size());
    objective.evaluate_platform(1, base, candidates, step);
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      std::vector<PlatformAction> joint = base;
      joint[1] = candidates[i];
      EXPECT_NEAR(step[i], objective.evaluate(joint), 1e-12 * step[i]) << mode << " candidate " << i;
    }
  }
}

// A bearing of a cell far from the receiver: the closed form from the
// linearisation against the Monte Carlo reward (a real update of the cell's
// Gaussian, the divergence sampled), within its standard error and the
// linearisation's error (the cell spans about 0.06 rad of bearing).
TEST(UndetectedTerm, AgreesWithTheMonteCarloRewardForABearing) {
  const test::BearingSensor sensor(0.02, 0.8);
  BeliefView cells;
  cells.hypothesis_probabilities = {1.0};
  BeliefComponent cell;
  cell.weight = 0.6;
  cell.mean << 6000.0, 0.0, 5000.0, 0.0;
  cell.covariance = Eigen::Vector4d(500.0 * 500.0 / 12.0, 400.0, 500.0 * 500.0 / 12.0, 400.0).asDiagonal();
  cells.components.push_back(cell);
  PlannedMeasurement m;
  m.model = &sensor;
  const std::vector<PlannedMeasurement> plan{m};
  const auto renyi = conformance::load_reward_plugin(kBuiltins / "infosched_reward_renyi.so", "renyi");
  const auto mc = conformance::load_reward_plugin(kBuiltins / "infosched_reward_montecarlo.so", "montecarlo",
                                                  {{"samples", std::int64_t{4000}}});
  auto rng = make_keyed_generator(8);
  const double closed = renyi->evaluate(cells, plan, rng).value;
  const RewardEstimate sampled = mc->evaluate(cells, plan, rng);
  ASSERT_GT(sampled.std_error, 0.0);
  EXPECT_NEAR(closed, sampled.value, 4.0 * sampled.std_error + 0.03 * closed);
  // And the objective adds it times the weight.
  BeliefView belief = cells;
  belief.components.clear();
  belief.undetected = cells.components;
  PlatformAtDecision p;
  p.sensors = {&sensor};
  const std::vector<PlatformAtDecision> platforms{p};
  DecisionContext context;
  context.belief = &belief;
  context.undetected_weight = 2.0;
  const RewardObjective objective(*renyi, belief, platforms, 2.0, rng, &context);
  EXPECT_NEAR(objective.evaluate(std::vector<PlatformAction>(1)), 2.0 * closed, 1e-12 * closed);
}

PluginRegistry registry() {
  PluginRegistry r;
  r.add_directory(kBuiltins);
  return r;
}

const char* kConfig = R"(experiment: {name: demo, realisations: 1}
platforms:
  - name: west
    sensors: [{plugin: aoa}]
    motion: {type: controlled, position: [100, 0], max_speed_mps: 80}
tracker:
  undetected: {x_min_m: 0, x_max_m: 4000, y_min_m: 0, y_max_m: 3000, cell_m: 500, expected_targets: 1}
policies:
  - name: look
    reward: {plugin: renyi}
    search: {plugin: grid}
    undetected_weight: 0.5
    actions: [{platform: west, velocities: {directions: 4}}]
scenario:
  duration_s: 30
  targets: [{name: t1, initial_state: [1000, 5, 2000, -5]}]
)";

std::string config_with(const std::string& from, const std::string& to) {
  std::string s = kConfig;
  const auto at = s.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return s.replace(at, from.size(), to);
}

ConfigError error_of(const std::string& text) { return test::config_error_of(text, registry()); }

TEST(UndetectedConfig, IsReadAndEachBadValueIsAnErrorAtItsKey) {
  auto r = registry();
  const ExperimentConfig good = load_experiment_config_from_string(kConfig, "good.yaml", r);
  EXPECT_EQ(good.tracker.undetected.x_max_m, 4000.0);
  EXPECT_EQ(good.tracker.undetected.expected_targets, 1.0);
  EXPECT_EQ(good.policies[0].undetected_weight, 0.5);
  EXPECT_EQ(build_policies(good)[0].undetected_weight, 0.5);

  ConfigError e = error_of(config_with("undetected_weight: 0.5", "undetected_weight: -1"));
  EXPECT_EQ(e.where().key_path, "policies[0].undetected_weight") << e.what();
  e = error_of(config_with("tracker:\n  undetected: {x_min_m: 0, x_max_m: 4000, y_min_m: 0, y_max_m: 3000, cell_m: 500, "
                           "expected_targets: 1}\n",
                           ""));
  EXPECT_EQ(e.where().key_path, "policies[0].undetected_weight") << e.what();
  EXPECT_NE(e.problem().find("needs the tracker's undetected intensity"), std::string::npos) << e.what();
  e = error_of(config_with("y_max_m: 3000", "y_max_m: -3000"));
  EXPECT_EQ(e.where().key_path, "tracker.undetected.y_max_m") << e.what();
  e = error_of(config_with("cell_m: 500", "cell_m: 10"));
  EXPECT_EQ(e.where().key_path, "tracker.undetected.cell_m") << e.what();
  e = error_of(config_with("expected_targets: 1", "expected_targets: -1"));
  EXPECT_EQ(e.where().key_path, "tracker.undetected.expected_targets") << e.what();
}

}  // namespace
}  // namespace infosched
