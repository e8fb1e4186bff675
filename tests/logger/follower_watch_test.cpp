#include "follower_watch.hpp"

#include <gtest/gtest.h>

namespace grindid::logger {
namespace {

using namespace std::chrono_literals;
using Clock = FollowerWatch::Clock;

TEST(FollowerWatch, ASecondCellThatNoEstimatorFollowsIsWarnedAboutOnce) {
  FollowerWatch watch(5s);
  const auto t0 = Clock::time_point{} + 100s;
  watch.on_source("cell-1", t0);
  watch.on_source("cell-2", t0);
  for (int s = 0; s <= 6; ++s) {
    watch.on_estimator("ukf", "cell-1", t0 + std::chrono::seconds(s));
    watch.on_estimator("rls", "cell-1", t0 + std::chrono::seconds(s));
    const auto lines = watch.check(t0 + std::chrono::seconds(s));
    if (s < 5) {
      EXPECT_TRUE(lines.empty()) << s;
    } else if (s == 5) {
      ASSERT_EQ(lines.size(), 1u);
      EXPECT_TRUE(lines[0].unfollowed);
      EXPECT_EQ(lines[0].message,
                "source cell-2: no estimator follows it (rls follows cell-1, ukf follows cell-1); "
                "start one with source_id: cell-2");
    } else {
      EXPECT_TRUE(lines.empty()) << "warned again at " << s;
    }
  }
  watch.on_estimator("ukf-2", "cell-2", t0 + 7s);
  const auto lines = watch.check(t0 + 7s);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_FALSE(lines[0].unfollowed);
  EXPECT_EQ(lines[0].message, "source cell-2: followed by ukf-2 now");
}

TEST(FollowerWatch, AnEstimatorThatWentQuietFollowsNothingAndAFinishedSourceNeedsNobody) {
  FollowerWatch watch(5s);
  const auto t0 = Clock::time_point{} + 100s;
  watch.on_source("cell-1", t0);
  watch.on_estimator("ukf", "cell-1", t0);
  EXPECT_TRUE(watch.check(t0 + 5s).empty());
  const auto lines = watch.check(t0 + 6s);  // ukf's last status is 6 s old
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_NE(lines[0].message.find("no estimator is running"), std::string::npos)
      << lines[0].message;

  FollowerWatch finished(5s);
  finished.on_source("cell-1", t0);
  finished.on_source_finished("cell-1");
  EXPECT_TRUE(finished.check(t0 + 60s).empty());
}

}  // namespace
}  // namespace grindid::logger
