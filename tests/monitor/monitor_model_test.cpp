// The monitor's table model with a fake clock: rates, ages, counts and presence changes.
#include "grindid/monitor/monitor_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "grindid/estimation/estimator.hpp"
#include "grindid/monitor/monitor_view.hpp"

namespace grindid::monitor {
namespace {

using namespace std::chrono_literals;

const TimePoint t0 = TimePoint{} + 1000s;

EstimateUpdate estimate(const std::string& id, std::uint64_t seq, double h = 1.64e4) {
  EstimateUpdate e;
  e.estimator_id = id;
  e.algorithm = "ukf";
  e.source_id = "sim-1";
  e.seq = seq;
  e.stiffness = h;
  e.stiffness_sd = 12.0;
  e.damping = 222.2;
  e.damping_sd = 1.5;
  e.exponent = 1.0;
  e.exponent_sd = 0.0;
  e.flags = estimation::kUpdated;
  return e;
}

// Feeds `rate` estimates per second for `seconds`, starting at seq, from writer w.
std::uint64_t feed(MonitorModel& m, const std::string& id, const std::string& w, TimePoint start,
                   double rate, double seconds, std::uint64_t seq = 0) {
  const int n = static_cast<int>(rate * seconds);
  for (int i = 0; i < n; ++i) {
    const auto at = start + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(i / rate));
    m.on_estimate(estimate(id, seq++), w, at);
  }
  return seq;
}

const EstimatorRow& row(const Snapshot& s, const std::string& id) {
  for (const auto& r : s.estimators) {
    if (r.estimator_id == id) return r;
  }
  throw std::runtime_error("no row " + id);
}

bool has_event(const Snapshot& s, const std::string& text) {
  for (const auto& e : s.events) {
    if (e.text.find(text) != std::string::npos) return true;
  }
  return false;
}

TEST(MonitorModel, StartsEmpty) {
  MonitorModel m;
  const Snapshot s = m.snapshot(t0);
  EXPECT_TRUE(s.estimators.empty());
  EXPECT_TRUE(s.sources.empty());
  EXPECT_EQ(m.estimator_count(), 0u);
  EXPECT_FALSE(m.last_appearance());
}

TEST(MonitorModel, MeasuresTheUpdateRateFromSeq) {
  MonitorModel m;
  feed(m, "ukf-1", "w1", t0, 512.0, 3.0);
  const Snapshot s = m.snapshot(t0 + 3s);
  EXPECT_NEAR(row(s, "ukf-1").rate_hz, 512.0, 5.0);
  EXPECT_EQ(row(s, "ukf-1").latest->seq, 1535u);
  EXPECT_TRUE(has_event(s, "ukf-1 appeared"));
}

TEST(MonitorModel, RateCountsEstimatesTheReaderNeverSaw) {
  // A shallow KEEP_LAST reader may overwrite estimates: seq still tells how many were made.
  MonitorModel m;
  for (int i = 0; i < 200; ++i) m.on_estimate(estimate("rls-1", 4u * i), "w", t0 + i * 10ms);
  EXPECT_NEAR(row(m.snapshot(t0 + 2s), "rls-1").rate_hz, 400.0, 5.0);
}

TEST(MonitorModel, RateFallsToZeroAndAgeGrowsWhenEstimatesStop) {
  MonitorModel m;
  feed(m, "ukf-1", "w1", t0, 100.0, 1.0);
  const TimePoint last = t0 + 990ms;
  Snapshot s = m.snapshot(last + 500ms);
  EXPECT_NEAR(row(s, "ukf-1").estimate_age_s, 0.5, 1e-6);
  EXPECT_EQ(row(s, "ukf-1").presence, Presence::kActive);
  s = m.snapshot(last + 10s);
  EXPECT_DOUBLE_EQ(row(s, "ukf-1").rate_hz, 0.0);
  EXPECT_NEAR(row(s, "ukf-1").estimate_age_s, 10.0, 1e-6);
}

TEST(MonitorModel, SilentEstimatorsGoStaleAndComeBack) {
  MonitorModel m;
  const auto seq = feed(m, "ukf-1", "w1", t0, 100.0, 1.0);
  Snapshot s = m.snapshot(t0 + 5s);
  EXPECT_EQ(row(s, "ukf-1").presence, Presence::kStale);
  EXPECT_TRUE(has_event(s, "ukf-1 went stale"));
  feed(m, "ukf-1", "w1", t0 + 6s, 100.0, 0.5, seq);
  s = m.snapshot(t0 + 6500ms);
  EXPECT_EQ(row(s, "ukf-1").presence, Presence::kActive);
  EXPECT_TRUE(row(s, "ukf-1").is_new);
  EXPECT_TRUE(has_event(s, "ukf-1 reappeared"));
}

TEST(MonitorModel, GoneOnlyWhenEveryWriterLeft) {
  MonitorModel m;
  feed(m, "ukf-1", "estimates-w", t0, 100.0, 0.5);
  EstimatorStatusUpdate status;
  status.estimator_id = "ukf-1";
  status.algorithm = "ukf";
  m.on_estimator_status(status, "status-w", t0 + 500ms);
  feed(m, "rls-1", "rls-w", t0, 100.0, 0.5);

  m.on_writer_lost("estimates-w", t0 + 600ms);
  Snapshot s = m.snapshot(t0 + 700ms);
  EXPECT_EQ(row(s, "ukf-1").presence, Presence::kActive);  // its status writer is still there
  m.on_writer_lost("status-w", t0 + 800ms);
  m.on_writer_lost("unknown-writer", t0 + 800ms);
  s = m.snapshot(t0 + 900ms);
  EXPECT_EQ(row(s, "ukf-1").presence, Presence::kGone);
  EXPECT_TRUE(std::isnan(row(s, "ukf-1").rate_hz));
  EXPECT_EQ(row(s, "rls-1").presence, Presence::kActive);
  EXPECT_TRUE(has_event(s, "ukf-1 disappeared"));
  EXPECT_FALSE(has_event(s, "rls-1 disappeared"));
  // The row stays, shown as gone, with its last values.
  EXPECT_DOUBLE_EQ(row(s, "ukf-1").latest->stiffness, 1.64e4);
}

TEST(MonitorModel, CountsComeFromStatusWhenKnownElseFromFlags) {
  MonitorModel m;
  EstimateUpdate e = estimate("rls-1", 0);
  e.flags = estimation::kRejectedGate;
  m.on_estimate(e, "w", t0);
  e.seq = 1;
  e.flags = estimation::kUpdated | estimation::kCovarianceRepaired | estimation::kReopened;
  m.on_estimate(e, "w", t0 + 1ms);
  Snapshot s = m.snapshot(t0 + 2ms);
  EXPECT_EQ(row(s, "rls-1").rejected, 1u);
  EXPECT_EQ(row(s, "rls-1").repaired, 1u);
  EXPECT_EQ(row(s, "rls-1").reopened, 1u);

  EstimatorStatusUpdate status;
  status.estimator_id = "rls-1";
  status.rejected = 17;
  status.repaired = 4;
  status.reopened = 6;
  status.finished = true;
  m.on_estimator_status(status, "sw", t0 + 3ms);
  s = m.snapshot(t0 + 4ms);
  EXPECT_EQ(row(s, "rls-1").rejected, 17u);
  EXPECT_EQ(row(s, "rls-1").repaired, 4u);
  EXPECT_EQ(row(s, "rls-1").reopened, 6u);
  EXPECT_EQ(row(s, "rls-1").presence, Presence::kFinished);
  EXPECT_TRUE(has_event(s, "rls-1 finished"));
}

TEST(MonitorModel, TracksSourcesFromTheirStatus) {
  MonitorModel m;
  SourceStatusUpdate src;
  src.source_id = "sim-1";
  src.source_kind = "sim";
  src.rate_hz = 512.0;
  src.in_contact = true;
  src.power_setpoint_w = 1500.0;
  src.samples_published = 1000;
  m.on_source_status(src, "src-w", t0);
  Snapshot s = m.snapshot(t0 + 400ms);
  ASSERT_EQ(s.sources.size(), 1u);
  EXPECT_DOUBLE_EQ(s.sources[0].status.rate_hz, 512.0);
  EXPECT_NEAR(s.sources[0].age_s, 0.4, 1e-9);
  EXPECT_EQ(s.sources[0].presence, Presence::kActive);
  src.finished = true;
  m.on_source_status(src, "src-w", t0 + 1s);
  s = m.snapshot(t0 + 1100ms);
  EXPECT_EQ(s.sources[0].presence, Presence::kFinished);
  m.on_writer_lost("src-w", t0 + 2s);
  EXPECT_EQ(m.snapshot(t0 + 2100ms).sources[0].presence, Presence::kGone);
}

TEST(MonitorModel, ASourceWhoseSamplesStopShowsSilentWithinOneSecondOnce) {
  MonitorModel m;
  SourceStatusUpdate src;
  src.source_id = "sim-1";
  src.samples_published = 512;
  for (auto t = t0; t < t0 + 1s; t += 2ms) m.on_source_sample("sim-1", t);
  m.on_source_status(src, "src-w", t0 + 1s);
  EXPECT_EQ(m.snapshot(t0 + 1s + 500ms).sources[0].presence, Presence::kActive);
  // Its status still comes (an idle or dying source), its samples do not.
  Snapshot s = m.snapshot(t0 + 1s + 900ms);
  EXPECT_EQ(s.sources[0].presence, Presence::kSilent);
  EXPECT_TRUE(has_event(s, "source sim-1 silent"));
  s = m.snapshot(t0 + 1s + 950ms);
  int silent_events = 0;
  for (const auto& e : s.events) silent_events += e.text.find("silent") != std::string::npos;
  EXPECT_EQ(silent_events, 1);
  for (auto t = t0 + 2s; t < t0 + 2100ms; t += 2ms) m.on_source_sample("sim-1", t);
  s = m.snapshot(t0 + 2100ms);
  EXPECT_EQ(s.sources[0].presence, Presence::kActive);
  EXPECT_TRUE(has_event(s, "source sim-1 running again"));
}

TEST(MonitorModel, ASourceKnownOnlyFromItsStatusIsNeverSilent) {
  MonitorModel m;
  SourceStatusUpdate src;
  src.source_id = "sim-1";
  for (int i = 0; i < 5; ++i) m.on_source_status(src, "src-w", t0 + i * 1s);
  EXPECT_EQ(m.snapshot(t0 + 4900ms).sources[0].presence, Presence::kActive);
}

TEST(MonitorModel, KeepsOnlyTheNewestEvents) {
  MonitorSettings settings;
  settings.max_events = 3;
  MonitorModel m(settings);
  for (int i = 0; i < 6; ++i) m.on_estimate(estimate("e" + std::to_string(i), 0), "w", t0);
  const Snapshot s = m.snapshot(t0);
  ASSERT_EQ(s.events.size(), 3u);
  EXPECT_EQ(s.events.back().text, "e5 appeared");
}

TEST(MonitorView, PlainSnapshotListsEveryRow) {
  MonitorModel m;
  feed(m, "ukf-1", "w1", t0, 100.0, 1.0);
  feed(m, "rls-1", "w2", t0, 100.0, 1.0);
  m.on_writer_lost("w2", t0 + 1s);
  SourceStatusUpdate src;
  src.source_id = "sim-9";
  src.source_kind = "sim";
  src.rate_hz = 512.0;
  m.on_source_status(src, "w3", t0);
  ViewOptions view;
  view.domain_id = 42;
  const std::string text = render(m.snapshot(t0 + 1200ms), view);
  EXPECT_EQ(text.find('\x1b'), std::string::npos);  // plain: no escape codes
  EXPECT_NE(text.find("domain 42"), std::string::npos);
  EXPECT_NE(text.find("ukf-1"), std::string::npos);
  EXPECT_NE(text.find("rls-1"), std::string::npos);
  EXPECT_NE(text.find("gone"), std::string::npos);
  EXPECT_NE(text.find("sim-9"), std::string::npos);
  EXPECT_NE(text.find("16400 +- 12"), std::string::npos);
  EXPECT_NE(text.find("512.0"), std::string::npos);
  view.ansi = true;
  EXPECT_EQ(render(m.snapshot(t0 + 1200ms), view).rfind("\x1b[H\x1b[2J", 0), 0u);
}

TEST(MonitorView, FormatsValuesWithSd) {
  EXPECT_EQ(value_with_sd(222.2, 1.5), "222.2 +- 1.5");
  EXPECT_EQ(value_with_sd(NAN, 1.0), "-");
  EXPECT_EQ(value_with_sd(1.0, NAN), "1");
}

TEST(MonitorView, AStreamIsNamedWithTheLastSixHexDigitsOfItsEpoch) {
  EXPECT_EQ(stream_name("sim-7", 0x1234abcdef), "sim-7@abcdef");
  EXPECT_EQ(stream_name("sim-7", 5), "sim-7@000005");
  EXPECT_EQ(stream_name("sim-7", 0), "sim-7");  // recorded before epochs: no epoch to show
}

}  // namespace
}  // namespace grindid::monitor
