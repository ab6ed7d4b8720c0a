#pragma once
// What one decision may spend (a policy's `decision_budget_evaluations` and
// `decision_budget_ms`). The objective counts what a search asks of it; once
// the budget is spent the next request stops the search (BudgetSpent, thrown
// through it), and the decision takes the best action evaluated until then.
// The evaluations budget cuts a search at the same place every time, so runs
// stay repeatable; the wall-clock budget is a live loop's deadline
// (`infosched serve`), and a simulated run does not read the clock.

#include <chrono>
#include <cstdint>
#include <exception>

namespace infosched {

struct DecisionBudget {
  std::int64_t evaluations = 0;  // objective evaluations (a candidate each); 0: no limit
  double wall_ms = 0.0;          // wall-clock milliseconds; 0: no limit
};

// Not an infosched::Error, nor a std::runtime_error: searches (and NLopt's
// wrapper) pass it through rather than treating it as their own failure.
class BudgetSpent : public std::exception {
 public:
  const char* what() const noexcept override { return "the decision budget is spent"; }
};

class BudgetMeter {
 public:
  // `wall_clock`: whether the wall-clock budget applies (a live loop).
  BudgetMeter(const DecisionBudget& budget, bool wall_clock);
  // Before n more evaluations: throws BudgetSpent if they would pass the
  // evaluations budget, or if the deadline has passed.
  void spend(std::int64_t n);
  std::int64_t spent() const { return spent_; }

 private:
  std::int64_t limit_;
  bool timed_;
  std::chrono::steady_clock::time_point deadline_;
  std::int64_t spent_ = 0;
};

}  // namespace infosched
