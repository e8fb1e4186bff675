// The innovation monitors on their own: white innovations never raise an alarm, a too-large
// NIS or correlated innovations do, once, and the alarm clears when the innovations are right
// again; a single gross outlier counts only up to the cap; disabled monitors never report.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "grindid/estimation/nis_monitor.hpp"
#include "grindid/estimation/whiteness_monitor.hpp"

namespace grindid::estimation {
namespace {

TEST(NisMonitor, WhiteInnovationsNeverRaiseTheAlarm) {
  NisMonitor monitor(2.0, 512);
  std::mt19937_64 rng(1);
  std::normal_distribution<double> normal;
  int alarms = 0;
  for (int k = 0; k < 200000; ++k) {
    const double nu = normal(rng);
    alarms += monitor.observe(nu * nu) ? 1 : 0;
    EXPECT_FALSE(monitor.on()) << "sample " << k;
    if (monitor.on()) break;
  }
  EXPECT_EQ(alarms, 0);
  EXPECT_NEAR(monitor.mean(), 1.0, 0.3);
}

TEST(NisMonitor, ThreeTimesTheExpectedVarianceRaisesItOnceAndItClearsAfterwards) {
  NisMonitor monitor(2.0, 512);
  std::mt19937_64 rng(2);
  std::normal_distribution<double> normal;
  int alarms = 0;
  int raised_at = -1;
  for (int k = 0; k < 5000; ++k) {
    const double nu = std::sqrt(3.0) * normal(rng);
    if (monitor.observe(nu * nu)) {
      ++alarms;
      if (raised_at < 0) raised_at = k;
    }
  }
  EXPECT_EQ(alarms, 1);
  EXPECT_TRUE(monitor.on());
  EXPECT_GT(raised_at, 100);  // needs a share of the window, not one sample
  EXPECT_LT(raised_at, 1500);
  for (int k = 0; k < 5000; ++k) {
    const double nu = normal(rng);
    EXPECT_FALSE(monitor.observe(nu * nu));
  }
  EXPECT_FALSE(monitor.on());
}

TEST(NisMonitor, OneGrossOutlierCountsOnlyUpToTheCap) {
  NisMonitor monitor(2.0, 512);
  monitor.observe(1.0e9);
  EXPECT_NEAR(monitor.mean(), 1.0 + (NisMonitor::kCap - 1.0) / 512.0, 1e-12);
  EXPECT_FALSE(monitor.on());
}

TEST(NisMonitor, DisabledNeverReports) {
  for (const auto& monitor_args : {std::pair{0.0, 512}, std::pair{2.0, 0}}) {
    NisMonitor monitor(monitor_args.first, monitor_args.second);
    for (int k = 0; k < 5000; ++k) EXPECT_FALSE(monitor.observe(100.0));
    EXPECT_FALSE(monitor.on());
  }
}

TEST(WhitenessMonitor, WhiteInnovationsNeverRaiseTheAlarm) {
  WhitenessMonitor monitor(0.5, 512);
  std::mt19937_64 rng(3);
  std::normal_distribution<double> normal;
  int alarms = 0;
  for (int k = 0; k < 200000; ++k) alarms += monitor.observe(normal(rng)) ? 1 : 0;
  EXPECT_EQ(alarms, 0);
  EXPECT_LT(std::abs(monitor.correlation()), 0.2);
}

TEST(WhitenessMonitor, AutoregressiveInnovationsRaiseItOnceAndItClearsAfterwards) {
  WhitenessMonitor monitor(0.5, 512);
  std::mt19937_64 rng(4);
  std::normal_distribution<double> normal;
  const double phi = 0.8;
  double e = 0.0;
  int alarms = 0;
  for (int k = 0; k < 5000; ++k) {
    e = phi * e + std::sqrt(1.0 - phi * phi) * normal(rng);
    alarms += monitor.observe(e) ? 1 : 0;
  }
  EXPECT_EQ(alarms, 1);
  EXPECT_TRUE(monitor.on());
  EXPECT_NEAR(monitor.correlation(), phi, 0.15);
  for (int k = 0; k < 5000; ++k) EXPECT_FALSE(monitor.observe(normal(rng)));
  EXPECT_FALSE(monitor.on());
}

TEST(WhitenessMonitor, PairsDoNotSpanARestart) {
  // Alternating signs are perfectly anti-correlated; a restart before every sample leaves no
  // pairs, so the correlation stays 0.
  WhitenessMonitor monitor(0.5, 512);
  for (int k = 0; k < 1000; ++k) {
    monitor.restart();
    monitor.observe(k % 2 ? 1.0 : -1.0);
  }
  EXPECT_EQ(monitor.correlation(), 0.0);
}

}  // namespace
}  // namespace grindid::estimation
