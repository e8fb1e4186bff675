#include "batch_plan.hpp"

#include <gtest/gtest.h>

namespace grindid::acquisition {
namespace {

TEST(BatchPlan, RealTimeKeepsOneBatchPerSampleOfHistoryAndNeverWaits) {
  const auto plan = plan_batches(30720, true);
  EXPECT_EQ(plan.history_batches, 30720u);  // batches of one sample still hold 60 s at 512 Hz
  EXPECT_EQ(plan.max_batch, 16u);
  EXPECT_EQ(plan.ack_window, 0u);
}

TEST(BatchPlan, SpeedZeroHoldsTheSameSamplesInFullBatches) {
  const auto plan = plan_batches(30720, false);
  EXPECT_EQ(plan.max_batch, 256u);
  EXPECT_EQ(plan.history_batches, 120u);
  EXPECT_GE(plan.history_batches * plan.max_batch, 30720u);
  EXPECT_EQ(plan.ack_window, 60u);
  const auto rounded_up = plan_batches(30721, false);
  EXPECT_EQ(rounded_up.history_batches, 121u);
}

TEST(BatchPlan, ATinyHistoryStillHasAWindowOfOneBatch) {
  const auto plan = plan_batches(10, false);
  EXPECT_EQ(plan.history_batches, 2u);
  EXPECT_EQ(plan.ack_window, 1u);
  EXPECT_EQ(plan_batches(0, true).history_batches, 1u);
}

}  // namespace
}  // namespace grindid::acquisition
