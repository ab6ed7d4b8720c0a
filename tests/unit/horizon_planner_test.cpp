// The horizon planner: the gradient of its objective against central
// differences, h = 1 against the one-step reward, the stand-off as a
// constraint where the unconstrained optimum lies inside it, and bad input.

#include <gtest/gtest.h>

#include <cmath>

#include "infosched/conformance/load_plugin.hpp"
#include "infosched/errors.hpp"
#include "infosched/math/random.hpp"
#include "infosched/planning/horizon_objective.hpp"
#include "infosched/policy/policy.hpp"
#include "infosched/policy/reward_objective.hpp"
#include "infosched/search/action_search.hpp"
#include "infosched/search/coordinate_step.hpp"
#include "infosched/sensing/sensor_model.hpp"
#include "infosched/sim/stand_off.hpp"

namespace infosched {
namespace {

const std::filesystem::path kBuiltins = INFOSCHED_BUILTIN_PLUGIN_DIR;

// A sensor that hides its analytic position derivatives (the planner then
// takes central differences).
class WithoutDerivatives final : public SensorModel {
 public:
  explicit WithoutDerivatives(std::shared_ptr<const SensorModel> s) : s_(std::move(s)) {}
  int measurement_dimension() const override { return s_->measurement_dimension(); }
  std::span<const SettingSpec> settings() const override { return s_->settings(); }
  MeasurementSpace measurement_space(const PlatformPose& p, const SensorSetting& s) const override {
    return s_->measurement_space(p, s);
  }
  MeasurementVector measure(const StateVector& x, const PlatformPose& p, const SensorSetting& s) const override {
    return s_->measure(x, p, s);
  }
  MeasurementJacobian jacobian(const StateVector& x, const PlatformPose& p, const SensorSetting& s) const override {
    return s_->jacobian(x, p, s);
  }
  MeasurementMatrix noise_covariance(const StateVector& x, const PlatformPose& p, const SensorSetting& s) const override {
    return s_->noise_covariance(x, p, s);
  }
  MeasurementVector residual(const MeasurementVector& a, const MeasurementVector& b) const override {
    return s_->residual(a, b);
  }
  double detection_probability(const StateVector& x, const PlatformPose& p, const SensorSetting& s) const override {
    return s_->detection_probability(x, p, s);
  }
  MeasurementVector sample(const StateVector& x, const PlatformPose& p, const SensorSetting& s,
                           RandomGenerator& rng) const override {
    return s_->sample(x, p, s, rng);
  }
  GaussianMixture birth_density(const MeasurementVector& z, const PlatformPose& p, const SensorSetting& s,
                                const BirthOptions& o) const override {
    return s_->birth_density(z, p, s, o);
  }

 private:
  std::shared_ptr<const SensorModel> s_;
};

// A bearing and a range at once (2-D), with noise that grows with range and
// is correlated between the two, and P_D falling with range: every term of
// the planner's 2-D update and gain moves with the platform.
class BearingAndRange final : public SensorModel {
 public:
  MeasurementSpace measurement_space(const PlatformPose&, const SensorSetting&) const override {
    MeasurementSpace m;
    m.dimension = 2;
    m.components[0] = {true, -kPi, kPi};
    m.components[1] = {false, 0.0, 20000.0};
    return m;
  }
  MeasurementVector measure(const StateVector& x, const PlatformPose& p, const SensorSetting&) const override {
    const Vector2 gap(x[kX] - p.position.x(), x[kY] - p.position.y());
    MeasurementVector z(2);
    z << std::atan2(gap.y(), gap.x()), gap.norm();
    return z;
  }
  // Analytic: the planner differentiates the Jacobian in the platform position
  // by central differences, which differences of differences would blur.
  MeasurementJacobian jacobian(const StateVector& x, const PlatformPose& p, const SensorSetting&) const override {
    const Vector2 gap(x[kX] - p.position.x(), x[kY] - p.position.y());
    const double r2 = gap.squaredNorm();
    const double r = std::sqrt(r2);
    MeasurementJacobian h = MeasurementJacobian::Zero(2, 4);
    h(0, kX) = -gap.y() / r2;
    h(0, kY) = gap.x() / r2;
    h(1, kX) = gap.x() / r;
    h(1, kY) = gap.y() / r;
    return h;
  }
  MeasurementMatrix noise_covariance(const StateVector& x, const PlatformPose& p, const SensorSetting& s) const override {
    const double range = measure(x, p, s)[1];
    const double sigma_bearing = 0.02;
    const double sigma_range = 20.0 + 0.02 * range;
    MeasurementMatrix r(2, 2);
    r << sigma_bearing * sigma_bearing, 0.3 * sigma_bearing * sigma_range, 0.3 * sigma_bearing * sigma_range,
        sigma_range * sigma_range;
    return r;
  }
  double detection_probability(const StateVector& x, const PlatformPose& p, const SensorSetting& s) const override {
    const double range = measure(x, p, s)[1] / 4000.0;
    return 0.95 / (1.0 + range * range);
  }

 private:
  static constexpr double kPi = 3.14159265358979323846;
};

// A decision: two targets of several components each, two controlled
// platforms (one AOA, one TDOA with two orientations, P_D falling with range),
// a scripted AOA platform and a controlled one whose AOA offers no
// derivatives.
struct Decision {
  std::shared_ptr<SensorModel> aoa =
      conformance::load_sensor_plugin(kBuiltins / "infosched_sensor_aoa.so", "aoa", {{"sigma_deg", 1.0}});
  std::shared_ptr<SensorModel> tdoa = conformance::load_sensor_plugin(
      kBuiltins / "infosched_sensor_tdoa.so", "tdoa",
      {{"detection_probability", 0.9}, {"detection_half_range_m", 3000.0}});
  std::shared_ptr<const SensorModel> plain = std::make_shared<WithoutDerivatives>(aoa);
  std::shared_ptr<Reward> reward;
  BeliefView belief;
  std::vector<PlatformAtDecision> platforms;
  std::vector<PlatformActionSpace> spaces;
  DecisionContext context;

  // `first_sensor`: the first platform's (the AOA by default); `reward_name`:
  // renyi or kl, separable.
  explicit Decision(std::uint64_t seed, bool all_kinds = true, const SensorModel* first_sensor = nullptr,
                    const std::string& reward_name = "renyi")
      : reward(conformance::load_reward_plugin(kBuiltins / ("infosched_reward_" + reward_name + ".so"), reward_name,
                                               {{"mode", std::string("separable")}})) {
    auto rng = make_keyed_generator(seed, 1);
    belief.time_s = 2.0;
    belief.process_noise_q = 0.25;
    belief.hypothesis_probabilities = {1.0};
    const Vector2 centres[2] = {{2500.0, 1500.0}, {800.0, 2600.0}};
    for (int t = 0; t < 2; ++t) {
      for (int i = 0; i < 4; ++i) {
        BeliefComponent c;
        c.weight = 0.125;
        c.target = t;
        c.mean << centres[t].x() + 300.0 * standard_normal(rng), 5.0 * standard_normal(rng),
            centres[t].y() + 300.0 * standard_normal(rng), 5.0 * standard_normal(rng);
        Eigen::Matrix4d a = Eigen::Matrix4d::Random();
        c.covariance = a * a.transpose() * 400.0 + Eigen::Vector4d(2e4, 25.0, 1e4, 25.0).asDiagonal().toDenseMatrix();
        belief.components.push_back(c);
      }
    }
    auto controlled = [&](Vector2 at, std::vector<const SensorModel*> sensors) {
      PlatformAtDecision a;
      a.now.position = at;
      a.controlled = true;
      a.sensors = std::move(sensors);
      platforms.push_back(a);
    };
    controlled({0.0, 0.0}, {first_sensor != nullptr ? first_sensor : aoa.get()});
    spaces.emplace_back(std::vector<SensorChoice>{{0, {{}}}}, std::vector<Vector2>{{100.0, 0.0}}, 100.0);
    controlled({1500.0, 300.0}, {tdoa.get()});
    spaces.emplace_back(std::vector<SensorChoice>{{0, {SensorSetting{0.0}, SensorSetting{90.0}}}},
                        std::vector<Vector2>{{0.0, 80.0}}, 80.0);
    if (all_kinds) {
      PlatformAtDecision s;
      s.controlled = false;
      s.sensors = {aoa.get()};
      s.now.position = {3000.0, 3000.0};
      for (int n = 1; n <= kMaxPlanSteps; ++n) {
        PlatformPose p;
        p.position = Vector2(3000.0, 3000.0) - 86.0 * n * Vector2(1.0, 1.0);
        p.time_s = 2.0 * n;
        s.scripted_path.push_back(p);
      }
      s.scripted_future = s.scripted_path[0];
      platforms.push_back(s);
      spaces.emplace_back(std::vector<SensorChoice>{{0, {{}}}}, std::vector<Vector2>{{-43.0, -43.0}});
      controlled({400.0, 1200.0}, {plain.get()});
      spaces.emplace_back(std::vector<SensorChoice>{{0, {{}}}}, std::vector<Vector2>{{50.0, 0.0}}, 50.0);
    }
    context.belief = &belief;
    context.reward = reward.get();
    context.platforms = platforms;
    context.step_s = 2.0;
  }
  ActionSpace space() const { return ActionSpace(spaces); }
  JointAction base() const {
    JointAction a;
    for (const auto& s : spaces) a.push_back(s.action(0));
    return a;
  }
};

std::vector<double> gradient_by_central_differences(HorizonObjective& f, std::vector<double> x) {
  std::vector<double> g(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double h = 1e-6 * std::max(1.0, std::abs(x[i]));
    const double x0 = x[i];
    x[i] = x0 + h;
    const double plus = f.prepare(x);
    x[i] = x0 - h;
    const double minus = f.prepare(x);
    x[i] = x0;
    g[i] = (plus - minus) / (2.0 * h);
  }
  return g;
}

void expect_gradient_matches(const Decision& d, int steps, std::uint64_t seed, bool stand_off) {
  DecisionContext context = d.context;
  if (stand_off) {
    context.stand_off_m = 900.0;
    context.stand_off_targets = stand_off_tracks(d.belief);
  }
  HorizonObjective f(context, d.space(), d.base(), {.steps = steps, .stand_off_weight = 10.0});
  auto rng = make_keyed_generator(seed, 2);
  std::vector<double> x(static_cast<std::size_t>(f.parameter_count()));
  for (auto& v : x) v = 1.2 * standard_normal(rng);
  const std::vector<double> numeric = gradient_by_central_differences(f, x);
  const double value = f.prepare(x);
  EXPECT_EQ(f.value(x), value) << "value() is prepare()'s";
  std::vector<double> analytic(x.size());
  EXPECT_EQ(f.gradient(x, analytic), value) << "gradient() returns the value too";
  double scale = 0.0;
  for (double g : numeric) scale = std::max(scale, std::abs(g));
  ASSERT_GT(scale, 0.0);
  // Central differences with a relative step 1e-6 err by ~1e-10 of the
  // value (rounding) plus ~1e-12 (truncation): 1e-6 of the largest component
  // is far above that, and far below any wrong term.
  for (std::size_t i = 0; i < x.size(); ++i) {
    EXPECT_NEAR(analytic[i], numeric[i], 1e-6 * scale)
        << "parameter " << i << " (step " << i / (2 * f.planned_platforms().size()) << ") of a " << steps
        << "-step plan, seed " << seed << (stand_off ? ", stand-off on" : "");
  }
}

TEST(HorizonObjective, GradientMatchesCentralDifferencesAtRandomPlans) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const Decision d(seed);
    expect_gradient_matches(d, 1, seed, false);
    expect_gradient_matches(d, 4, seed, false);
    expect_gradient_matches(d, 7, seed, seed % 2 == 0);
  }
}

TEST(HorizonObjective, GradientMatchesWithTwoDimensionalMeasurements) {
  const BearingAndRange sensor;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    for (const char* reward : {"renyi", "kl"}) {
      const Decision d(seed, true, &sensor, reward);
      expect_gradient_matches(d, 1, seed, false);
      expect_gradient_matches(d, 4, seed, true);
    }
  }
}

TEST(HorizonObjective, GradientMatchesForTheKullbackLeiblerReward) {
  for (std::uint64_t seed = 1; seed <= 3; ++seed) expect_gradient_matches(Decision(seed, true, nullptr, "kl"), 4, seed, false);
}

TEST(HorizonObjective, StandOffPenaltyGradientMatches) {
  for (std::uint64_t seed = 5; seed <= 7; ++seed) expect_gradient_matches(Decision(seed), 5, seed, true);
}

TEST(HorizonObjective, OneStepEqualsTheRewardOfTheFirstAction) {
  const Decision d(11);
  HorizonObjective f(d.context, d.space(), d.base(), {.steps = 1});
  auto rng = make_keyed_generator(12, 0);
  for (int trial = 0; trial < 5; ++trial) {
    std::vector<double> x(static_cast<std::size_t>(f.parameter_count()));
    for (auto& v : x) v = standard_normal(rng);
    const double value = f.prepare(x);
    const RewardObjective one_step(*d.reward, d.belief, d.platforms, d.context.step_s, rng, &d.context);
    const double reward = one_step.evaluate(f.first_action());
    EXPECT_NEAR(value, reward, 1e-12 * std::abs(reward));
  }
}

// The undetected cells are planned as components weighted by
// undetected_weight: one step scores what the one-step objective does with
// the undetected term, and without the weight the cells are ignored.
TEST(HorizonObjective, OneStepScoresTheUndetectedCellsAsTheObjectiveDoes) {
  Decision d(13);
  for (int c = 0; c < 3; ++c) {
    BeliefComponent cell;
    cell.weight = 0.2 + 0.3 * c;
    cell.mean << 4000.0 - 1500.0 * c, 0.0, 500.0 + 1200.0 * c, 0.0;
    cell.covariance = Eigen::Vector4d(500.0 * 500.0 / 12.0, 900.0, 500.0 * 500.0 / 12.0, 900.0).asDiagonal();
    cell.target = c;
    d.belief.undetected.push_back(cell);
  }
  auto rng = make_keyed_generator(14, 0);
  std::vector<double> x(8);
  for (auto& v : x) v = standard_normal(rng);
  const auto one_step = [&](double weight, std::vector<double> at) {
    DecisionContext context = d.context;
    context.undetected_weight = weight;
    HorizonObjective f(context, d.space(), d.base(), {.steps = 1});
    at.resize(static_cast<std::size_t>(f.parameter_count()));
    const double value = f.prepare(at);
    const RewardObjective objective(*d.reward, d.belief, d.platforms, context.step_s, rng, &context);
    return std::pair{value, objective.evaluate(f.first_action())};
  };
  const auto [tracked, tracked_reward] = one_step(0.0, x);
  const auto [both, both_reward] = one_step(2.5, x);
  EXPECT_NEAR(tracked, tracked_reward, 1e-12 * tracked_reward);
  EXPECT_NEAR(both, both_reward, 1e-12 * both_reward);
  EXPECT_GT(both - tracked, 1e-3 * tracked) << "the cells add to the objective";
}

// max_components merges each target's components (West's, moments kept):
// a cap at or above the belief's size changes nothing; one component per
// target keeps each target's share and its mean, so the one-step value stays
// near the full mixture's and the penalty's targets are untouched.
TEST(HorizonObjective, ReducedBeliefKeepsEachTargetsShare) {
  const Decision d(21);
  auto value_with = [&](int cap) {
    HorizonObjective f(d.context, d.space(), d.base(), {.steps = 1, .max_components = cap});
    return f.prepare(std::vector<double>(static_cast<std::size_t>(f.parameter_count()), 0.3));
  };
  const double all = value_with(0);
  EXPECT_EQ(value_with(8), all);
  EXPECT_EQ(value_with(100), all);
  // 2 components (one per target): the same total weight, and a merged
  // Gaussian at least as spread as its parts (more to learn), so the value
  // moves but stays of the same size.
  const double merged = value_with(2);
  EXPECT_GT(merged, 0.5 * all);
  EXPECT_LT(merged, 2.0 * all);
  EXPECT_NE(merged, all);
}

TEST(HorizonObjective, RefusesWhatItCannotPlan) {
  const Decision d(3);
  const ActionSpace space = d.space();
  const JointAction base = d.base();
  auto message = [&](DecisionContext c, int steps) {
    try {
      HorizonObjective f(c, space, base, {.steps = steps});
    } catch (const ParameterError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  EXPECT_NE(message(d.context, 0).find("1 to 10 steps"), std::string::npos);
  EXPECT_NE(message(d.context, 11).find("1 to 10 steps"), std::string::npos);
  DecisionContext no_reward = d.context;
  no_reward.reward = nullptr;
  EXPECT_NE(message(no_reward, 3).find("needs the belief and the policy's reward"), std::string::npos);
  auto montecarlo = conformance::load_reward_plugin(kBuiltins / "infosched_reward_montecarlo.so", "montecarlo");
  DecisionContext mc = d.context;
  mc.reward = montecarlo.get();
  EXPECT_NE(message(mc, 3).find("has none (use renyi or kl)"), std::string::npos);
  auto joint = conformance::load_reward_plugin(kBuiltins / "infosched_reward_renyi.so", "renyi", {{"mode", std::string("joint")}});
  DecisionContext j = d.context;
  j.reward = joint.get();
  EXPECT_NE(message(j, 3).find("separable rewards only"), std::string::npos);
  // No platform with continuous velocities.
  std::vector<PlatformActionSpace> discrete;
  for (const auto& s : d.spaces) discrete.emplace_back(s.sensors(), s.velocities());
  try {
    HorizonObjective f(d.context, ActionSpace(discrete), base, {.steps = 3});
    ADD_FAILURE() << "a space without continuous velocities was accepted";
  } catch (const ParameterError& e) {
    EXPECT_NE(std::string(e.what()).find("continuous velocities"), std::string::npos) << e.what();
  }
}

// Held, the sensor choices stay those of the plan prepared before the hold,
// wherever the plan moves; released, they are chosen anew.
TEST(HorizonObjective, HeldChoicesStayWhereThePlanMoves) {
  Decision d(13);
  HorizonObjective f(d.context, d.space(), d.base(), {.steps = 2});
  auto rng = make_keyed_generator(14, 0);
  auto random_plan = [&] {
    std::vector<double> x(static_cast<std::size_t>(f.parameter_count()));
    for (auto& v : x) v = 1.5 * standard_normal(rng);
    return x;
  };
  // The TDOA platform (1) chooses between two orientations.
  const std::vector<double> first = random_plan();
  f.prepare(first);
  const double chosen = f.first_action()[1].setting[0];
  std::vector<double> other;
  for (int attempt = 0; attempt < 200 && other.empty(); ++attempt) {
    std::vector<double> x = random_plan();
    f.prepare(x);
    if (f.first_action()[1].setting[0] != chosen) other = x;
  }
  ASSERT_FALSE(other.empty()) << "no plan changed the TDOA platform's choice";
  f.prepare(first);
  f.hold_choices(true);
  const double held_value = f.prepare(other);
  EXPECT_EQ(f.first_action()[1].setting[0], chosen);
  f.hold_choices(false);
  const double free_value = f.prepare(other);
  EXPECT_NE(f.first_action()[1].setting[0], chosen);
  EXPECT_NE(held_value, free_value);
}

// The planner refines the best of its starts: whatever the previous plan,
// the plan it returns is worth at least every start it had (the grid's
// action held, the previous plan moved on), and refining one start costs
// fewer evaluations than refining all of them. One L-BFGS iteration a start,
// so that a refined start stays near where it began.
TEST(HorizonPlanner, RefinesTheBestOfItsStarts) {
  Decision d(11);
  auto rng = make_keyed_generator(12, 0);
  const RewardObjective objective(*d.reward, d.belief, d.platforms, 2.0, rng, &d.context);
  const ActionSpace space = d.space();
  const JointAction base = d.base();
  JointAction grid = starting_point(space, base);
  int grid_evaluations = 0;
  coordinate_pass(objective, space, grid, grid_evaluations);
  auto one = conformance::load_search_plugin(kBuiltins / "infosched_search_horizon.so", "horizon",
                                             {{"steps", std::int64_t{3}}, {"refined_starts", std::int64_t{1}}, {"max_iterations", std::int64_t{1}}});
  auto all = conformance::load_search_plugin(kBuiltins / "infosched_search_horizon.so", "horizon",
                                             {{"steps", std::int64_t{3}}, {"refined_starts", std::int64_t{0}}, {"max_iterations", std::int64_t{1}}});
  for (int trial = 0; trial < 6; ++trial) {
    HorizonObjective f(d.context, space, grid, {.steps = 3, .stand_off_weight = 10.0});
    std::vector<double> previous(static_cast<std::size_t>(f.parameter_count()));
    for (auto& v : previous) v = 1.5 * standard_normal(rng);
    DecisionContext context = d.context;
    context.previous_plan = previous;
    const RewardObjective with_previous(*d.reward, d.belief, d.platforms, 2.0, rng, &context);
    const SearchResult r = one->search(with_previous, space, base, rng);
    const SearchResult r_all = all->search(with_previous, space, base, rng);
    HorizonObjective g(context, space, grid, {.steps = 3, .stand_off_weight = 10.0});
    const double held = g.prepare(g.parameters_holding(grid));
    const double shifted = g.prepare(g.parameters_shifted(previous));
    const double returned = g.prepare(r.plan);
    EXPECT_GE(returned, std::max(held, shifted) - 1e-12) << "trial " << trial;
    EXPECT_LT(r.evaluations, r_all.evaluations) << "trial " << trial;
  }
}

// One AOA platform, one target: the one-step reward over velocities.
struct OneObserver {
  std::shared_ptr<SensorModel> aoa =
      conformance::load_sensor_plugin(kBuiltins / "infosched_sensor_aoa.so", "aoa", {{"sigma_deg", 1.0}});
  std::shared_ptr<Reward> reward = conformance::load_reward_plugin(kBuiltins / "infosched_reward_renyi.so", "renyi",
                                                                        {{"mode", std::string("separable")}});
  BeliefView belief;
  std::vector<PlatformAtDecision> platforms{1};
  DecisionContext context;
  ActionSpace space;
  OneObserver(const Vector2& target, double along_std, double across_std) {
    belief.time_s = 2.0;
    belief.process_noise_q = 0.1;
    belief.hypothesis_probabilities = {1.0};
    BeliefComponent c;
    c.weight = 1.0;
    c.mean << target.x(), 0.0, target.y(), 0.0;
    // Elongated across the line of sight (range well known, bearing not).
    const Vector2 los = target.normalized(), across(-los.y(), los.x());
    const Matrix2 pos = along_std * along_std * los * los.transpose() + across_std * across_std * across * across.transpose();
    c.covariance = StateMatrix::Zero();
    c.covariance(kX, kX) = pos(0, 0);
    c.covariance(kX, kY) = c.covariance(kY, kX) = pos(0, 1);
    c.covariance(kY, kY) = pos(1, 1);
    c.covariance(kVx, kVx) = c.covariance(kVy, kVy) = 4.0;
    belief.components.push_back(c);
    platforms[0].controlled = true;
    platforms[0].sensors = {aoa.get()};
    context.belief = &belief;
    context.reward = reward.get();
    context.platforms = platforms;
    context.step_s = 2.0;
    space = ActionSpace(std::vector<PlatformActionSpace>{
        PlatformActionSpace(std::vector<SensorChoice>{{0, {{}}}}, velocity_grid(8, 3, 100.0), 100.0)});
  }
};

TEST(HorizonPlanner, OneStepFindsTheFineGridOptimum) {
  auto planner = conformance::load_search_plugin(kBuiltins / "infosched_search_horizon.so", "horizon", {{"steps", std::int64_t{1}}});
  for (const Vector2& target : {Vector2(1500.0, 400.0), Vector2(-700.0, 900.0), Vector2(300.0, -1200.0)}) {
    OneObserver o(target, 150.0, 600.0);
    auto rng = make_keyed_generator(3, 0);
    const RewardObjective objective(*o.reward, o.belief, o.platforms, 2.0, rng, &o.context);
    const SearchResult r = planner->search(objective, o.space, {}, rng);
    // A fine polar grid: 720 headings x 100 speeds.
    double best = -1.0;
    Vector2 best_v = Vector2::Zero();
    for (int i = 0; i < 720; ++i) {
      for (int j = 1; j <= 100; ++j) {
        const double a = 2.0 * 3.14159265358979323846 * i / 720.0;
        JointAction act{PlatformAction{0, {}, Vector2(j * std::cos(a), j * std::sin(a))}};
        const double v = objective.evaluate(act);
        if (v > best) {
          best = v;
          best_v = act[0].velocity;
        }
      }
    }
    ASSERT_TRUE(r.reward.has_value());
    // Within the grid's resolution (1 m/s, 0.5 deg): the reward is smooth, so
    // the planner's value may exceed the grid's but not fall short by more
    // than a tiny fraction.
    EXPECT_GE(*r.reward, best * (1.0 - 1e-4)) << "target " << target.transpose();
    EXPECT_LT((r.action[0].velocity - best_v).norm(), 3.0)
        << "planner " << r.action[0].velocity.transpose() << ", grid " << best_v.transpose();
  }
}

// The target straight ahead: the reward grows as the range shrinks, so the
// unconstrained optimum flies at it; with a stand-off of 1000 m at 1100 m,
// every velocity search must stop short.
TEST(StandOff, EveryContinuousSearchStopsShortOfTheTarget) {
  const Vector2 target(1100.0, 0.0);
  for (const std::string name : {"horizon", "nlopt"}) {
    auto search = conformance::load_search_plugin(kBuiltins / ("infosched_search_" + name + ".so"), name);
    for (const bool stand_off : {false, true}) {
      OneObserver o(target, 600.0, 150.0);
      if (stand_off) {
        o.context.stand_off_m = 1000.0;
        o.context.stand_off_targets = stand_off_tracks(o.belief);
      }
      auto rng = make_keyed_generator(4, 0);
      const RewardObjective objective(*o.reward, o.belief, o.platforms, 2.0, rng, &o.context);
      const SearchResult r = search->search(objective, o.space, {}, rng);
      const double d = nearest_target_distance(Vector2::Zero(), r.action[0].velocity, 2.0, {target});
      if (stand_off) {
        EXPECT_GE(d, 1000.0 - 1e-6) << name << " broke the stand-off: velocity " << r.action[0].velocity.transpose();
      } else {
        EXPECT_LT(d, 1000.0) << name << ": the unconstrained optimum should lie inside the stand-off (velocity "
                             << r.action[0].velocity.transpose() << ")";
      }
    }
  }
}

}  // namespace
}  // namespace infosched
