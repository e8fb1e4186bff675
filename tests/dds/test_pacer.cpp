#include <gtest/gtest.h>

#include <atomic>

#include "pacer.hpp"

namespace grindid::acquisition {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_to_release(double speed, double span_s) {
  Pacer pacer(speed, [] { return false; });
  const auto started = Clock::now();
  for (double t = 10.0; t <= 10.0 + span_s + 1e-9; t += 0.01) EXPECT_TRUE(pacer.wait_until_due(t));
  return std::chrono::duration<double>(Clock::now() - started).count();
}

TEST(Pacer, RealTime) {
  EXPECT_NEAR(seconds_to_release(1.0, 0.3), 0.3, 0.05);
}

TEST(Pacer, FasterByTheSpeedFactor) {
  EXPECT_NEAR(seconds_to_release(4.0, 0.8), 0.2, 0.05);
}

TEST(Pacer, SpeedZeroDoesNotWait) {
  EXPECT_LT(seconds_to_release(0.0, 100.0), 0.05);
}

TEST(Pacer, StopEndsTheWait) {
  std::atomic<bool> stop{false};
  Pacer pacer(1.0, [&] { return stop.load(); });
  EXPECT_TRUE(pacer.wait_until_due(0.0));
  stop = true;
  const auto started = Clock::now();
  EXPECT_FALSE(pacer.wait_until_due(60.0));
  EXPECT_LT(Clock::now() - started, std::chrono::milliseconds(200));
}

}  // namespace
}  // namespace grindid::acquisition
