#pragma once
// The objective of a velocity plan h steps ahead (each step one look-ahead T)
// for every platform with continuous velocities, at once:
//
//   J(plan) = sum_{n=1..h} r_n(plan) - stand-off penalty,
//
// r_n the policy's reward (its closed form, Reward::divergence_form, with the
// Jacobian linearisation) of the measurements every platform takes at
// t_k + n T, scored on the belief as the plan leaves it: each component's
// covariance is propagated along the plan with the expected update of every
// planned measurement (information form: P+ = P - P H' (H P H' + R/P_D)^-1 H P,
// the Fisher information P_D H' R^-1 H of a measurement received with
// probability P_D), predicted between steps by the constant-velocity model;
// means are predicted, not updated (an update leaves them unchanged in
// expectation), and weights stay at their decision-time values. Each
// platform's sensor and setting at each step are the best for that step (the
// discrete part is not differentiated: J is piecewise smooth in the plan).
//
// The velocities are unconstrained parameters q in R^2 per platform and step,
// v = v_max tanh(|q|) q / |q|, so |v| < v_max without a constraint. The
// stand-off is an exterior penalty: weight ((D - d) / D)^2 per planned
// position at distance d < D from a target of the context (the step flown is
// then pushed out of any circle it still enters: first_action()).
//
// Derivatives: value<T>() is templated on the scalar so that an automatic
// differentiation type passes through. Sensors are called with plain doubles;
// their linearisations enter value<T>() to first order in the platform
// position (LinearisationAtPose), which is exact for the first derivatives at
// the point prepare() was called with.

#include <algorithm>
#include <array>
#include <cmath>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "infosched/reward/expected_divergence.hpp"
#include "infosched/search/action_space.hpp"
#include "infosched/search/decision_context.hpp"
#include "infosched/sensing/position_derivatives.hpp"

namespace infosched {

// The value of a scalar in code templated on double or on an automatic
// differentiation type; specialise it for the latter (the horizon planner
// does for ceres::Jet).
template <typename T>
struct ScalarValue;
template <>
struct ScalarValue<double> {
  static double of(double x) { return x; }
};

struct HorizonOptions {
  int steps = 3;                  // h, 1..kMaxPlanSteps
  double stand_off_weight = 10.0;    // penalty of a planned position at a target
  // Plan on at most this many components (0: all): each (hypothesis, target)
  // of the belief is reduced by West's moment-preserving merge
  // (GaussianMixture::reduce) to a share of them in proportion to its size.
  int max_components = 0;
};

class HorizonObjective {
 public:
  // `base` gives the actions of platforms the plan does not steer (those
  // without continuous velocities) and is the default sensor choice. Throws
  // ParameterError if the context lacks what planning needs: a belief, a
  // reward with a separable closed form, a platform with continuous
  // velocities, or steps outside 1..kMaxPlanSteps.
  HorizonObjective(const DecisionContext& context, const ActionSpace& space, std::span<const PlatformAction> base,
                   const HorizonOptions& options);

  int steps() const { return steps_; }
  // 2 per planned platform and step: [step][planned platform][x, y].
  int parameter_count() const { return 2 * steps_ * static_cast<int>(planned_.size()); }
  // The platforms the plan steers (indices into the joint action).
  const std::vector<int>& planned_platforms() const { return planned_; }

  // Parameters of the plan that flies `joint`'s velocities at every step.
  std::vector<double> parameters_holding(std::span<const PlatformAction> joint) const;
  // `previous` (a plan of this layout, maybe of other length) moved on by one
  // step, its last step repeated; empty if it does not fit.
  std::vector<double> parameters_shifted(std::span<const double> previous) const;

  // J at `parameters` in plain doubles. Chooses each step's sensors and
  // remembers the choices and linearisations for value<T>() at this point.
  double prepare(std::span<const double> parameters);
  // The first step of the plan prepared last: velocities and sensor choices.
  JointAction first_action() const;
  // While held, prepare() keeps each step's sensor choices from the last
  // prepare() before the hold instead of choosing them anew. J jumps where
  // a choice switches (the later steps see another update), so a line search
  // over free choices meets cliffs; with the choices held J is smooth.
  void hold_choices(bool hold) { hold_choices_ = hold; }

  // J with the choices and linearisations of the last prepare(), for a scalar
  // type T whose values equal the prepared parameters (derivatives are then
  // exact; the value equals prepare()'s).
  template <typename T>
  T value(const T* parameters) const;

 private:
  struct Choice {
    int sensor = 0;
    SensorSetting setting;
  };
  struct Component {
    double weight = 0.0;
    std::vector<StateVector> mean;  // per step
    StateMatrix covariance;         // at step 1
  };
  // What prepare() chose for (step, platform): the choice, the position it
  // measures from and each component's linearisation there (`valid` false
  // where the sensor cannot measure the component).
  struct Measured {
    int choice = 0;
    Vector2 position = Vector2::Zero();
    std::vector<LinearisationAtPose> linearisation;
    std::vector<char> valid;
    bool scalar = true;  // a 1-D measurement
    // The state columns where any component's H or its derivatives are not
    // zero (a bearing or a time difference sees only the position).
    std::array<int, 4> columns{};
    int column_count = 0;
    int linearised_choice = -1;  // the choice the linearisations are of (-1: none yet)
  };

  template <typename T>
  Eigen::Matrix<T, 2, 1> position(const T* parameters, int step, int platform,
                                  Eigen::Matrix<T, 2, 1>& running) const;
  // A linearisation moved to first order by `offset` from where it was taken.
  template <typename T>
  struct Lifted {
    Eigen::Matrix<T, Eigen::Dynamic, 4, 0, 2, 4> h;
    Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, 0, 2, 2> r;
    T pd;
  };
  template <typename T>
  static Lifted<T> lift(const LinearisationAtPose& l, const Eigen::Matrix<T, 2, 1>& offset);
  // P_D f of the measurement against prior covariance p.
  template <typename T>
  T gain(const Lifted<T>& m, const Eigen::Matrix<T, 4, 4>& p) const;
  // The expected update of p by the measurement.
  template <typename T>
  static void update(const Lifted<T>& m, Eigen::Matrix<T, 4, 4>& p);
  // What a platform the plan does not steer measures at a step with one of
  // its choices: the same whatever the plan, so each is computed once, when
  // first needed. [step * platforms + platform][choice]
  struct FixedView {
    bool scored = false;
    std::vector<Lifted<double>> sensor;  // its jacobian, noise and P_D per component
    std::vector<char> sensor_valid;
    bool linearised = false;
    std::vector<LinearisationAtPose> linearisation;
    std::vector<char> valid;
  };
  // A 1-D measurement with h on m's columns, noise r and detection
  // probability pd: adds its gain against `prior` to `total` and its
  // expected update to p (`updated`: p no longer equals the prior).
  template <typename T, typename H>
  void scalar_update(const Measured& m, const H* h, const H& r, const H& pd, const Eigen::Matrix<T, 4, 4>& prior,
                     bool updated, Eigen::Matrix<T, 4, 4>& p, T& total) const;
  // p = F p F' + Q for the constant-velocity F of one step, written out
  // (F is the identity but for T in the position-velocity entries).
  template <typename T>
  void predict(Eigen::Matrix<T, 4, 4>& p, Eigen::Matrix<T, 4, 4>& scratch) const;
  // The gain of choice `index` on `platform` at `step` (prepare's choice of sensor).
  double score(int platform, std::size_t index, const PlatformPose& pose, int step,
               const std::vector<StateMatrix>& cov);
  // Fills m's linearisations of choice m.choice at `pose` (from the cache
  // where the platform is not planned).
  void linearise(Measured& m, int platform, const PlatformPose& pose, int step);
  PlatformPose pose_at(int platform, int step, const Vector2& position) const;
  bool keeps_stand_off(const Vector2& position) const;
  // The position within `reach` of `from`, nearest to `to`, that keeps the stand-off.
  Vector2 nearest_step_keeping_stand_off(const Vector2& from, const Vector2& to, double reach) const;

  const DecisionContext& context_;
  std::vector<std::vector<Choice>> choices_;  // per platform
  std::vector<Vector2> fixed_velocity_;      // per platform (unplanned controlled ones)
  std::vector<int> planned_;
  std::vector<int> planned_index_;           // per platform: index into planned_, or -1
  std::vector<double> max_speed_;            // per planned platform
  std::vector<Component> components_;
  int steps_;
  double stand_off_weight_;
  DivergenceForm form_;
  StateMatrix transition_;
  StateMatrix process_noise_;
  std::vector<Measured> measured_;  // [step * platforms + platform]
  std::vector<std::vector<FixedView>> fixed_;  // empty for planned platforms
  bool hold_choices_ = false;
  JointAction base_;
};

// ---------------------------------------------------------------------------

namespace horizon_detail {

// The squashing v = v_max tanh(|q|) q / |q| (smooth at q = 0).
template <typename T>
Eigen::Matrix<T, 2, 1> squash(const T& qx, const T& qy, double max_speed) {
  using std::sqrt;
  using std::tanh;
  const T r2 = qx * qx + qy * qy;
  T scale;
  if (ScalarValue<T>::of(r2) < 1e-12) {
    scale = T(1.0) - r2 / 3.0;  // tanh(r)/r to O(r^4)
  } else {
    const T r = sqrt(r2);
    scale = tanh(r) / r;
  }
  return {max_speed * scale * qx, max_speed * scale * qy};
}

// The parameters q of velocity v (|v| < v_max; at v_max, just inside).
inline Vector2 unsquash(const Vector2& v, double max_speed) {
  const double ratio = std::min(v.norm() / max_speed, 1.0 - 1e-6);
  return v.norm() > 0.0 ? Vector2(std::atanh(ratio) * v.normalized()) : Vector2::Zero();
}

// f of a 1-D measurement with psi = S / R: the rewards' own scalar forms.
template <typename T>
T scalar_divergence(const DivergenceForm& form, const T& psi) {
  return form.kind == DivergenceForm::Kind::kKullbackLeibler ? expected_kl_of(psi) : expected_renyi_of(psi, form.alpha);
}

// f of a measurement with noise R and predicted measurement covariance S
// (d = 1 or 2), through the similarity-invariant forms of paper §III:
// |I + a Psi| = |R + a S| / |R|, tr (I + a Psi)^-1 = tr (R + a S)^-1 R.
template <typename T>
T divergence(const DivergenceForm& form, const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, 0, 2, 2>& r,
             const Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, 0, 2, 2>& s) {
  using std::log;
  const bool kl = form.kind == DivergenceForm::Kind::kKullbackLeibler;
  const double alpha = form.alpha;
  if (r.rows() == 1) return scalar_divergence<T>(form, T(s(0, 0) / r(0, 0)));
  auto det = [](const auto& m) { return m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0); };
  const T det_r = det(r);
  const auto full = (r + s).eval();
  if (kl) return 0.5 * log(det(full) / det_r);
  const auto partial = (r + alpha * s).eval();
  const T det_partial = det(partial);
  // tr(adj(M) R) / |M| = tr(M^-1 R)
  const T trace = (partial(1, 1) * r(0, 0) - partial(0, 1) * r(1, 0) - partial(1, 0) * r(0, 1) +
                   partial(0, 0) * r(1, 1)) /
                  det_partial;
  return (log(det_partial / det_r) - alpha * log(det(full) / det_r)) / (2.0 * (1.0 - alpha)) +
         0.5 * (2.0 - trace);
}

}  // namespace horizon_detail

template <typename T>
Eigen::Matrix<T, 2, 1> HorizonObjective::position(const T* parameters, int step, int platform,
                                                  Eigen::Matrix<T, 2, 1>& running) const {
  const int index = planned_index_[static_cast<std::size_t>(platform)];
  const auto up = static_cast<std::size_t>(platform);
  const PlatformAtDecision& at = context_.platforms[up];
  if (index < 0) {
    if (!at.controlled) return at.scripted_path[static_cast<std::size_t>(step)].position.template cast<T>();
    running += (context_.step_s * fixed_velocity_[up]).template cast<T>();
    return running;
  }
  const std::size_t at_param = 2 * (static_cast<std::size_t>(step) * planned_.size() + static_cast<std::size_t>(index));
  running += context_.step_s *
             horizon_detail::squash(parameters[at_param], parameters[at_param + 1],
                                    max_speed_[static_cast<std::size_t>(index)]);
  return running;
}

template <typename T>
HorizonObjective::Lifted<T> HorizonObjective::lift(const LinearisationAtPose& l,
                                                   const Eigen::Matrix<T, 2, 1>& offset) {
  return {l.jacobian.template cast<T>() + l.d_jacobian[0].template cast<T>() * offset[0] +
              l.d_jacobian[1].template cast<T>() * offset[1],
          l.noise.template cast<T>() + l.d_noise[0].template cast<T>() * offset[0] +
              l.d_noise[1].template cast<T>() * offset[1],
          l.detection + l.d_detection[0] * offset[0] + l.d_detection[1] * offset[1]};
}

template <typename T>
T HorizonObjective::gain(const Lifted<T>& m, const Eigen::Matrix<T, 4, 4>& p) const {
  using Small = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, 0, 2, 2>;
  const Small s = m.h * p * m.h.transpose();
  return m.pd * horizon_detail::divergence<T>(form_, m.r, s);
}

template <typename T>
void HorizonObjective::update(const Lifted<T>& m, Eigen::Matrix<T, 4, 4>& p) {
  // P+ = P - P_D P H' (P_D S + R)^-1 H P: the Kalman update with R / P_D.
  using Small = Eigen::Matrix<T, Eigen::Dynamic, Eigen::Dynamic, 0, 2, 2>;
  const Eigen::Matrix<T, 4, Eigen::Dynamic, 0, 4, 2> ph = p * m.h.transpose();
  const Small inn = m.pd * (m.h * ph) + m.r;
  Small inverse(inn.rows(), inn.cols());
  if (inn.rows() == 1) {
    inverse(0, 0) = 1.0 / inn(0, 0);
  } else {
    const T det = inn(0, 0) * inn(1, 1) - inn(0, 1) * inn(1, 0);
    inverse << inn(1, 1) / det, -inn(0, 1) / det, -inn(1, 0) / det, inn(0, 0) / det;
  }
  p -= m.pd * ph * inverse * ph.transpose();
}

template <typename T, typename H>
void HorizonObjective::scalar_update(const Measured& m, const H* h, const H& r, const H& pd,
                                     const Eigen::Matrix<T, 4, 4>& prior, bool updated, Eigen::Matrix<T, 4, 4>& p,
                                     T& total) const {
  auto project = [&](const Eigen::Matrix<T, 4, 4>& cov, T* u) {
    T s_value(0.0);
    for (int i = 0; i < 4; ++i) {
      u[i] = T(0.0);
      for (int j = 0; j < m.column_count; ++j) u[i] += cov(i, m.columns[static_cast<std::size_t>(j)]) * h[j];
    }
    for (int j = 0; j < m.column_count; ++j) s_value += h[j] * u[m.columns[static_cast<std::size_t>(j)]];
    return s_value;
  };
  T u[4];
  const T s_prior = project(prior, u);
  total += pd * horizon_detail::scalar_divergence<T>(form_, s_prior / r);
  const T s_now = updated ? project(p, u) : s_prior;
  // P+ = P - P_D P h' h P / (P_D s + r): the Kalman update with r / P_D
  // (T's own division: a plain number over T rounds otherwise)
  const T gain_factor = T(pd) / (pd * s_now + r);
  for (int i = 0; i < 4; ++i) {
    const T cu = gain_factor * u[i];
    for (int j = i; j < 4; ++j) {
      p(i, j) -= cu * u[j];
      if (j != i) p(j, i) = p(i, j);
    }
  }
}

template <typename T>
void HorizonObjective::predict(Eigen::Matrix<T, 4, 4>& p, Eigen::Matrix<T, 4, 4>& fp) const {
  // State order [x, vx, y, vy]: F adds t times row v to row x and row vy to
  // row y. fp = F p, then p = fp F' + Q, on the upper triangle.
  const double t = transition_(kX, kVx);
  for (int j = 0; j < 4; ++j) {
    fp(kX, j) = p(kX, j) + t * p(kVx, j);
    fp(kVx, j) = p(kVx, j);
    fp(kY, j) = p(kY, j) + t * p(kVy, j);
    fp(kVy, j) = p(kVy, j);
  }
  for (int i = 0; i < 4; ++i) {
    for (int j = i; j < 4; ++j) {
      T sum = process_noise_(i, j) + fp(i, j);
      if (j == kX) sum += fp(i, kVx) * t;
      if (j == kY) sum += fp(i, kVy) * t;
      p(i, j) = sum;
      p(j, i) = sum;
    }
  }
}

template <typename T>
T HorizonObjective::value(const T* parameters) const {
  using Vec2 = Eigen::Matrix<T, 2, 1>;
  using Mat4 = Eigen::Matrix<T, 4, 4>;
  using std::sqrt;
  const std::size_t platforms = context_.platforms.size();
  const auto steps = static_cast<std::size_t>(steps_);
  // Where each platform measures at each step, as offsets from where
  // prepare() linearised; and the stand-off penalty of the planned positions.
  std::vector<Vec2> offset(steps * platforms);
  T penalty(0.0);
  const double d_min = context_.stand_off_m;
  std::vector<Vec2> running(platforms);
  for (std::size_t k = 0; k < platforms; ++k) running[k] = context_.platforms[k].now.position.template cast<T>();
  for (std::size_t n = 0; n < steps; ++n) {
    for (std::size_t k = 0; k < platforms; ++k) {
      const Vec2 at = position(parameters, static_cast<int>(n), static_cast<int>(k), running[k]);
      offset[n * platforms + k] = at - measured_[n * platforms + k].position.template cast<T>();
      if (d_min <= 0.0 || planned_index_[k] < 0) continue;
      for (const auto& target : context_.stand_off_targets) {
        const Vec2 gap = at - (target.position + (static_cast<double>(n) * context_.step_s) * target.velocity).template cast<T>();
        const T d = sqrt(gap.squaredNorm() + 1e-12);
        if (ScalarValue<T>::of(d) < d_min) {
          const T shortfall = (d_min - d) / d_min;
          penalty += stand_off_weight_ * shortfall * shortfall;
        }
      }
    }
  }
  // Each component's covariance along the plan: every platform's gain is
  // scored against the step's prior (the one-step reward's convention), the
  // updates follow one another, then the prediction to the next step.
  T total(0.0);
  Mat4 p, prior, predicted;
  for (std::size_t c = 0; c < components_.size(); ++c) {
    p = components_[c].covariance.template cast<T>();
    T component_total(0.0);
    for (std::size_t n = 0; n < steps; ++n) {
      prior = p;
      bool updated = false;  // p still equals the step's prior
      for (std::size_t k = 0; k < platforms; ++k) {
        const Measured& m = measured_[n * platforms + k];
        if (!m.valid[c]) continue;
        const Vec2& off = offset[n * platforms + k];
        if (!m.scalar) {
          const Lifted<T> lifted = lift<T>(m.linearisation[c], off);
          component_total += gain<T>(lifted, prior);
          update<T>(lifted, p);
          updated = true;
          continue;
        }
        // The 1-D measurement, on H's non-zero columns only. A platform the
        // plan does not steer measures from where prepare() linearised
        // (offset zero): its h, r and P_D are plain numbers.
        const LinearisationAtPose& l = m.linearisation[c];
        if (planned_index_[k] < 0) {
          double h[4];
          for (int i = 0; i < m.column_count; ++i) h[i] = l.jacobian(0, m.columns[static_cast<std::size_t>(i)]);
          scalar_update<T, double>(m, h, l.noise(0, 0), l.detection, prior, updated, p, component_total);
        } else {
          T h[4];
          for (int i = 0; i < m.column_count; ++i) {
            const int col = m.columns[static_cast<std::size_t>(i)];
            h[i] = l.jacobian(0, col) + l.d_jacobian[0](0, col) * off[0] + l.d_jacobian[1](0, col) * off[1];
          }
          const T r = l.noise(0, 0) + l.d_noise[0](0, 0) * off[0] + l.d_noise[1](0, 0) * off[1];
          const T pd = l.detection + l.d_detection[0] * off[0] + l.d_detection[1] * off[1];
          scalar_update<T, T>(m, h, r, pd, prior, updated, p, component_total);
        }
        updated = true;
      }
      if (n + 1 == steps) break;
      predict(p, predicted);
    }
    total += components_[c].weight * component_total;
  }
  return total / static_cast<double>(platforms) - penalty;
}

}  // namespace infosched
