// The decision budget's meter: an evaluations budget stops at the same
// count every time, and a wall-clock budget only where the clock is read.

#include "infosched/policy/decision_budget.hpp"

#include <gtest/gtest.h>

#include <stdexcept>

namespace infosched {
namespace {

TEST(BudgetMeter, StopsAtTheEvaluationsBudgetAndNotBefore) {
  BudgetMeter meter(DecisionBudget{10, 0.0}, false);
  meter.spend(4);
  meter.spend(6);
  EXPECT_EQ(meter.spent(), 10);
  EXPECT_THROW(meter.spend(1), BudgetSpent);
  EXPECT_EQ(meter.spent(), 10);  // what was refused is not charged
  BudgetMeter batch(DecisionBudget{10, 0.0}, false);
  batch.spend(8);
  EXPECT_THROW(batch.spend(3), BudgetSpent);  // a batch that would pass it
}

TEST(BudgetMeter, NoBudgetNeverStops) {
  BudgetMeter meter(DecisionBudget{}, true);
  for (int i = 0; i < 1000; ++i) meter.spend(1000);
  EXPECT_EQ(meter.spent(), 1000000);
}

TEST(BudgetMeter, AWallClockBudgetStopsOnlyWhereTheClockIsRead) {
  // A deadline of no time at all has passed at the first evaluation.
  BudgetMeter live(DecisionBudget{0, 1e-12}, true);
  EXPECT_THROW(live.spend(1), BudgetSpent);
  BudgetMeter simulated(DecisionBudget{0, 1e-12}, false);
  EXPECT_NO_THROW(simulated.spend(1));
}

TEST(BudgetSpent, IsNeitherAnInfoschedErrorNorARuntimeError) {
  // Searches rethrow infosched errors as their own and treat
  // std::runtime_error as a failed step; the budget must pass both.
  const BudgetSpent spent;
  EXPECT_EQ(dynamic_cast<const std::runtime_error*>(static_cast<const std::exception*>(&spent)), nullptr);
}

}  // namespace
}  // namespace infosched
