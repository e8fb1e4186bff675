#include "grindid/app/rate_limited_log.hpp"

#include <gtest/gtest.h>

namespace grindid::app {
namespace {

using namespace std::chrono_literals;

TEST(RateLimitedLog, LogsABurstPerPeriodAndCountsTheRest) {
  spdlog::set_level(spdlog::level::off);  // what is printed is not the point here
  RateLimitedLog log(1000ms, 2);
  const auto t0 = RateLimitedLog::Clock::now();
  EXPECT_TRUE(log.log(spdlog::level::warn, "malformed", "a", t0));
  EXPECT_TRUE(log.log(spdlog::level::warn, "malformed", "b", t0 + 1ms));
  EXPECT_FALSE(log.log(spdlog::level::warn, "malformed", "c", t0 + 2ms));
  EXPECT_FALSE(log.log(spdlog::level::warn, "malformed", "d", t0 + 3ms));
  EXPECT_EQ(log.suppressed("malformed"), 2u);
  // Another kind has its own budget.
  EXPECT_TRUE(log.log(spdlog::level::warn, "lost", "e", t0 + 3ms));
  // A new period: logged again, and the suppressed count is reported and reset.
  EXPECT_TRUE(log.log(spdlog::level::warn, "malformed", "f", t0 + 1001ms));
  EXPECT_EQ(log.suppressed("malformed"), 0u);
  spdlog::set_level(spdlog::level::info);
}

}  // namespace
}  // namespace grindid::app
