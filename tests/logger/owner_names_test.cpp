#include "owner_names.hpp"

#include <gtest/gtest.h>

#include "origin_filter.hpp"

namespace grindid::logger {
namespace {

TEST(SourceNames, AreTheOwnerNamesAndAreRebuiltOnlyWhenTheStreamChanges) {
  SourceNames names;
  EXPECT_TRUE(names.update("cell-1", 7));
  EXPECT_EQ(names.owner(), source_owner("cell-1", 7));
  EXPECT_EQ(names.source_id(), "cell-1");
  EXPECT_FALSE(names.update("cell-1", 7));
  EXPECT_TRUE(names.update("cell-1", 8));  // a new epoch is a new stream
  EXPECT_EQ(names.owner(), source_owner("cell-1", 8));
  EXPECT_TRUE(names.update("cell-2", 8));
  EXPECT_EQ(names.owner(), source_owner("cell-2", 8));
}

TEST(EstimateNames, FollowTheEstimatorAndItsSourceStream) {
  EstimateNames names;
  EXPECT_TRUE(names.update("ukf", "cell-1", 7));
  EXPECT_EQ(names.owner(), estimator_owner("ukf"));
  EXPECT_EQ(names.stream(), "ukf of " + source_owner("cell-1", 7));
  EXPECT_FALSE(names.update("ukf", "cell-1", 7));
  EXPECT_TRUE(names.update("rls", "cell-1", 7));
  EXPECT_EQ(names.owner(), estimator_owner("rls"));
  EXPECT_EQ(names.stream(), "rls of " + source_owner("cell-1", 7));
  EXPECT_TRUE(names.update("rls", "cell-1", 9));
  EXPECT_EQ(names.stream(), "rls of " + source_owner("cell-1", 9));
  EXPECT_EQ(names.owner(), estimator_owner("rls"));
}

}  // namespace
}  // namespace grindid::logger
