#include "infosched/policy/decision_budget.hpp"

namespace infosched {

BudgetMeter::BudgetMeter(const DecisionBudget& budget, bool wall_clock)
    : limit_(budget.evaluations),
      timed_(wall_clock && budget.wall_ms > 0.0),
      deadline_(std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                                       std::chrono::duration<double, std::milli>(budget.wall_ms))) {}

void BudgetMeter::spend(std::int64_t n) {
  if (limit_ > 0 && spent_ + n > limit_) throw BudgetSpent();
  if (timed_ && std::chrono::steady_clock::now() >= deadline_) throw BudgetSpent();
  spent_ += n;
}

}  // namespace infosched
