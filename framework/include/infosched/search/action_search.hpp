#pragma once
// The interface of an action-search plugin (kind "search").
//
// A search picks a joint action from an action space, usually by maximising an
// objective. Implementations are immutable after construction and safe to call
// from several threads; randomness comes only from the generator passed in.

#include <optional>
#include <span>
#include <vector>

#include "infosched/math/random.hpp"
#include "infosched/search/action_space.hpp"
#include "infosched/search/platform_action.hpp"

namespace infosched {

struct DecisionContext;

// What a search maximises: the reward of a joint action. Built by the
// framework for each decision from the policy's reward and the belief.
class Objective {
 public:
  virtual ~Objective();

  // Number of platforms a joint action must cover.
  virtual int platform_count() const = 0;

  // Reward of `joint` (one action per platform). Finite.
  virtual double evaluate(std::span<const PlatformAction> joint) const = 0;

  // Rewards of replacing platform `platform`'s action in `base` by each of
  // `candidates`, written to `rewards` (same size as candidates). The default
  // calls evaluate() once per candidate; implementations may vectorise.
  virtual void evaluate_platform(int platform, std::span<const PlatformAction> base,
                                 std::span<const PlatformAction> candidates,
                                 std::span<double> rewards) const;

  // What the objective is made of, for searches that plan several steps
  // ahead or keep the stand-off themselves (search/decision_context.hpp);
  // null for objectives that are not a reward of the belief.
  virtual const DecisionContext* context() const;
};


// What a search promises, so that the framework and the conformance suite
// know what to expect of it.
struct SearchCapabilities {
  // Tries to maximise the objective (false for baselines like fixed/random).
  bool optimises = true;
  // Reaches the global optimum over the discrete set (exhaustive searches).
  bool exhaustive = false;
  // May return velocities off the discrete set, inside |v| <= max_speed_mps.
  bool continuous_velocity = false;
  // Plans several steps ahead from the objective's DecisionContext: the
  // policy needs a reward with a closed form (Reward::divergence_form) and a
  // velocity-controlled platform with continuous velocities.
  bool plans_ahead = false;
};

struct SearchResult {
  JointAction action;
  std::optional<double> reward;  // objective value of `action`, if evaluated
  int evaluations = 0;           // objective evaluations spent
  // The search's own state for the next decision of the same run (a planner's
  // plan beyond the first step); handed back in DecisionContext::previous_plan.
  std::vector<double> plan;
};

class ActionSearch {
 public:
  // A search declares what it promises once, when it is made (they may
  // depend on its parameters, never on a decision).
  explicit ActionSearch(SearchCapabilities capabilities) : capabilities_(capabilities) {}
  virtual ~ActionSearch();

  SearchCapabilities capabilities() const { return capabilities_; }

  // Chooses a joint action in `space`. `previous` is the action chosen at the
  // last decision (one per platform; valid in `space`), a starting point for
  // local searches. Returns an action contained in `space`. May throw
  // ParameterError if the search cannot work on this space (for example an
  // exhaustive search over a product set that is too large).
  virtual SearchResult search(const Objective& objective, const ActionSpace& space,
                              std::span<const PlatformAction> previous,
                              RandomGenerator& rng) const = 0;

 private:
  SearchCapabilities capabilities_;
};

}  // namespace infosched
