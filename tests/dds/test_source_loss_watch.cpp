// When an estimator that exits when finished gives up on a source that vanished.
#include <gtest/gtest.h>

#include "source_loss_watch.hpp"

namespace grindid::estimator {
namespace {

using namespace std::chrono_literals;
using Clock = SourceLossWatch::Clock;

const dds::SourceWatchdogSettings kSettings{800ms, 2500ms};

TEST(SourceLossWatch, GivesUpOnALostSourceAfterTheGrace) {
  SourceLossWatch watch("ukf-1", 4s, kSettings);
  const auto t0 = Clock::now();
  for (auto t = t0; t < t0 + 1s; t += 2ms) watch.on_sample("sim-7", t);
  const auto last = t0 + 1s - 2ms;
  for (auto t = last; t < last + 4s; t += 100ms) {
    watch.check("sim-7", t);
    EXPECT_FALSE(watch.gave_up("sim-7", false, t)) << "after " << (t - last).count() << " ns";
  }
  watch.check("sim-7", last + 4s);
  EXPECT_TRUE(watch.gave_up("sim-7", false, last + 4s));
}

TEST(SourceLossWatch, NeverGivesUpOnAFinishedOrStillReportingSource) {
  SourceLossWatch watch("ukf-1", 3s, kSettings);
  const auto t0 = Clock::now();
  watch.on_sample("done", t0);
  watch.on_status("done", true, 1, t0);
  watch.on_sample("idle", t0);
  for (auto t = t0; t < t0 + 20s; t += 1s) watch.on_status("idle", false, 1, t);
  watch.check("done", t0 + 20s);
  EXPECT_FALSE(watch.gave_up("done", false, t0 + 20s));
  watch.check("idle", t0 + 20s);
  EXPECT_FALSE(watch.gave_up("idle", false, t0 + 20s));  // silent, not lost: its status still comes
}

TEST(SourceLossWatch, WaitsAtLeastUntilTheSourceCountsAsLostAndNotWithoutASource) {
  SourceLossWatch watch("ukf-1", 100ms, kSettings);
  EXPECT_EQ(watch.grace(), 2500ms);
  const auto t0 = Clock::now();
  watch.on_sample("sim-7", t0);
  watch.check("sim-7", t0 + 2s);
  EXPECT_FALSE(watch.gave_up("sim-7", false, t0 + 2s));
  EXPECT_FALSE(watch.gave_up("", false, t0 + 60s));  // following nothing yet: keep waiting
  watch.check("sim-7", t0 + 2500ms);
  EXPECT_TRUE(watch.gave_up("sim-7", false, t0 + 2500ms));
}

TEST(SourceLossWatch, NeverGivesUpWhileTheSourcesWriterIsStillMatched) {
  SourceLossWatch watch("ukf", 3s);
  const auto t0 = SourceLossWatch::Clock::time_point{} + 100s;
  watch.on_sample("sim-7", t0);
  watch.check("sim-7", t0 + 3s);
  EXPECT_FALSE(watch.gave_up("sim-7", true, t0 + 60s));  // stalled, not gone
  EXPECT_TRUE(watch.gave_up("sim-7", false, t0 + 60s));
}

}  // namespace
}  // namespace grindid::estimator
