#pragma once
// What HorizonObjective (infosched/planning/horizon_objective.hpp) computes,
// and how: the sensor choices and linearisations of prepare(), the value J in
// plain numbers and its gradient by reverse mode (the adjoint of each update
// and prediction, swept back along the plan), which costs a few values
// whatever the number of parameters.
//
// The linearisations enter J to first order in the platform position
// (LinearisationAtPose), which is exact for the first derivatives at the point
// prepare() was called with.

#include <array>
#include <span>
#include <vector>

#include "infosched/planning/horizon_objective.hpp"
#include "infosched/reward/reward.hpp"
#include "infosched/sensing/position_derivatives.hpp"

namespace infosched {

class HorizonPlan {
 public:
  HorizonPlan(const DecisionContext& context, const ActionSpace& space, std::span<const PlatformAction> base,
              const HorizonOptions& options);

  int steps() const { return steps_; }
  int parameter_count() const { return 2 * steps_ * static_cast<int>(planned_.size()); }
  const std::vector<int>& planned_platforms() const { return planned_; }
  std::vector<double> parameters_holding(std::span<const PlatformAction> joint) const;
  std::vector<double> parameters_shifted(std::span<const double> previous) const;
  double prepare(std::span<const double> parameters);
  JointAction first_action() const;
  void hold_choices(bool hold) { hold_choices_ = hold; }
  // J at `parameters` with the choices and linearisations of the last
  // prepare(); with `gradient`, also dJ/dparameters into it (exact where
  // `parameters` are the prepared ones).
  double value(const double* parameters, double* gradient) const;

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
  // A linearisation moved to first order by an offset from where it was taken.
  struct Lifted {
    MeasurementJacobian h;
    MeasurementMatrix r;
    double pd = 1.0;
  };
  // What a platform the plan does not steer measures at a step with one of
  // its choices: the same whatever the plan, so each is computed once, when
  // first needed. [step * platforms + platform][choice]
  struct FixedView {
    bool scored = false;
    std::vector<Lifted> sensor;  // its jacobian, noise and P_D per component
    std::vector<char> sensor_valid;
    bool linearised = false;
    std::vector<LinearisationAtPose> linearisation;
    std::vector<char> valid;
  };
  // Where each platform measures at each step, the stand-off penalty of the
  // planned positions, and the adjoint that takes position sensitivities
  // back to the parameters.
  struct Positions {
    std::vector<Vector2> at;      // [step * platforms + platform]
    std::vector<Vector2> offset;  // at - where prepare() linearised
    double penalty = 0.0;
    std::vector<Vector2> penalty_gradient;  // d penalty / d at
  };

  Positions positions(const double* parameters, bool with_gradient) const;
  // Adds d/dparameters of a function whose sensitivity to the planned
  // positions is `d_at` into `gradient`.
  void positions_adjoint(const double* parameters, const std::vector<Vector2>& d_at, double* gradient) const;
  // The gain P_D f of every platform's measurement at one step and the
  // updates that follow one another, for one component; `before` gets the
  // covariance each measurement updated.
  double step_forward(std::size_t component, std::size_t step, const Positions& where, StateMatrix& p,
                      std::vector<StateMatrix>& before) const;
  // The adjoint of step_forward: `d_p` is dJ/d(covariance after the step) on
  // entry and dJ/d(covariance before it) on return; `seed` scales the gains.
  void step_adjoint(std::size_t component, std::size_t step, const Positions& where, const StateMatrix& prior,
                    const std::vector<StateMatrix>& before, double seed, StateMatrix& d_p,
                    std::vector<Vector2>& d_at) const;
  Lifted lifted(const LinearisationAtPose& l, const Vector2& offset) const;
  double gain(const Lifted& m, const StateMatrix& p) const;
  void update(const Lifted& m, StateMatrix& p) const;
  // p = F p F' + Q for the constant-velocity F of one step.
  void predict(StateMatrix& p) const;
  // d_p = F' d_p F: the adjoint of predict().
  void predict_adjoint(StateMatrix& d_p) const;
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

}  // namespace infosched
