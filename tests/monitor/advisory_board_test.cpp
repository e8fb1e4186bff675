// The monitor's advisories with a fake clock: which are active, their order, counts, the
// per-source cut, invalid samples, and how the view shows them (alarms stand out).
#include "grindid/monitor/advisory_board.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "grindid/monitor/monitor_model.hpp"
#include "grindid/monitor/monitor_view.hpp"

namespace grindid::monitor {
namespace {

using namespace std::chrono_literals;
using advisor::Severity;

const TimePoint t0 = TimePoint{} + 1000s;

AdvisoryUpdate advisory(const std::string& source, const std::string& code,
                        const std::string& severity = "warning",
                        const std::string& estimator = "ukf") {
  AdvisoryUpdate a;
  a.source_id = source;
  a.epoch = 0x1a2b3c4d;
  a.estimator_id = estimator;
  a.code = code;
  a.severity = severity;
  a.message = code + " of " + source;
  a.stamp_s = 12.5;
  return a;
}

std::uint64_t of(const SeverityCounts& counts, Severity s) {
  return counts[severity_index(s)];
}

TEST(AdvisoryBoard, ShowsTheActiveOnesPerSourceNewestFirst) {
  AdvisoryBoard board;
  EXPECT_EQ(board.add(advisory("cell-2", "power_above_limit"), t0), "");
  EXPECT_EQ(board.add(advisory("cell-1", "stiffness_drift"), t0 + 1s), "");
  EXPECT_EQ(board.add(advisory("cell-1", "source_silent", "alarm", ""), t0 + 3s), "");
  EXPECT_EQ(board.add(advisory("cell-1", "fit_degraded", "info"), t0 + 2s), "");
  const auto s = board.summary(t0 + 4s);
  ASSERT_EQ(s.active.size(), 4u);
  EXPECT_EQ(s.active[0].code, "source_silent");
  EXPECT_EQ(s.active[0].severity, Severity::kAlarm);
  EXPECT_DOUBLE_EQ(s.active[0].age_s, 1.0);
  EXPECT_EQ(s.active[1].code, "fit_degraded");
  EXPECT_EQ(s.active[2].code, "stiffness_drift");
  EXPECT_EQ(s.active[3].source_id, "cell-2");
  EXPECT_DOUBLE_EQ(s.active[3].age_s, 4.0);
  EXPECT_EQ(of(s.active_counts, Severity::kAlarm), 1u);
  EXPECT_EQ(of(s.active_counts, Severity::kWarning), 2u);
  EXPECT_EQ(of(s.active_counts, Severity::kInfo), 1u);
  EXPECT_EQ(s.invalid, 0u);
}

TEST(AdvisoryBoard, ANewerOneOfTheSameCodeAndEstimatorReplacesTheOlder) {
  AdvisoryBoard board;
  auto first = advisory("cell-1", "stiffness_drift");
  first.message = "first";
  auto second = first;
  second.message = "second";
  board.add(first, t0);
  board.add(second, t0 + 1s);
  board.add(advisory("cell-1", "stiffness_drift", "warning", "rls"), t0 + 1s);
  auto older = first;
  older.message = "older, arriving late";
  board.add(older, t0 - 5s);
  const auto s = board.summary(t0 + 2s);
  ASSERT_EQ(s.active.size(), 2u);
  for (const auto& row : s.active) {
    if (row.estimator_id == "ukf") {
      EXPECT_EQ(row.message, "second");
    }
  }
  EXPECT_EQ(of(s.received_counts, Severity::kWarning), 4u);
  EXPECT_EQ(of(s.active_counts, Severity::kWarning), 2u);
}

TEST(AdvisoryBoard, AnAdvisoryIsActiveForItsWindowAfterItWasPublished) {
  AdvisorySettings settings;
  settings.active_for = 10s;
  AdvisoryBoard board(settings);
  board.add(advisory("cell-1", "power_above_limit"), t0);
  // Published before the monitor heard it (a writer's history): its age counts from then.
  board.add(advisory("cell-1", "damping_drift"), t0 - 8s);
  EXPECT_EQ(board.summary(t0 + 1s).active.size(), 2u);
  const auto later = board.summary(t0 + 3s);
  ASSERT_EQ(later.active.size(), 1u);
  EXPECT_EQ(later.active[0].code, "power_above_limit");
  EXPECT_TRUE(board.summary(t0 + 11s).active.empty());
  EXPECT_EQ(of(board.summary(t0 + 11s).received_counts, Severity::kWarning), 2u);
}

TEST(AdvisoryBoard, ShowsAtMostTheNewestFewPerSourceAndCountsTheRest) {
  AdvisorySettings settings;
  settings.max_per_source = 2;
  AdvisoryBoard board(settings);
  for (int i = 0; i < 5; ++i) {
    board.add(advisory("cell-1", "code_" + std::to_string(i)), t0 + std::chrono::seconds(i));
  }
  board.add(advisory("cell-2", "power_above_limit"), t0);
  const auto s = board.summary(t0 + 5s);
  ASSERT_EQ(s.active.size(), 3u);
  EXPECT_EQ(s.active[0].code, "code_4");
  EXPECT_EQ(s.active[1].code, "code_3");
  EXPECT_EQ(s.active[2].source_id, "cell-2");
  EXPECT_EQ(s.hidden, 3u);
  EXPECT_EQ(of(s.active_counts, Severity::kWarning), 6u);
}

TEST(AdvisoryBoard, InvalidSamplesAreCountedAndSkipped) {
  AdvisoryBoard board;
  EXPECT_NE(board.add(advisory("cell-1", "power_above_limit", "urgent"), t0).find("urgent"),
            std::string::npos);
  EXPECT_NE(board.add(advisory("", "power_above_limit"), t0), "");
  EXPECT_NE(board.add(advisory("cell-1", ""), t0), "");
  auto nan_stamp = advisory("cell-1", "power_above_limit");
  nan_stamp.stamp_s = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(board.add(nan_stamp, t0), "");
  EXPECT_EQ(board.add(advisory("cell-1", "power_above_limit"), t0), "");
  const auto s = board.summary(t0);
  EXPECT_EQ(s.invalid, 4u);
  ASSERT_EQ(s.active.size(), 1u);
  EXPECT_EQ(of(s.received_counts, Severity::kWarning), 1u);
}

TEST(MonitorModel, AnAlarmIsAlsoAnEvent) {
  MonitorModel m;
  EXPECT_EQ(m.on_advisory(advisory("cell-1", "power_above_limit"), t0, t0), "");
  EXPECT_EQ(m.on_advisory(advisory("cell-1", "estimator_silent", "alarm", "rls"), t0, t0), "");
  EXPECT_NE(m.on_advisory(advisory("cell-1", "x", "loud"), t0, t0), "");
  const auto s = m.snapshot(t0 + 1s);
  ASSERT_EQ(s.events.size(), 1u);
  EXPECT_EQ(s.events[0].text, "ALARM estimator_silent on source cell-1 (rls)");
  EXPECT_EQ(s.advisories.active.size(), 2u);
  EXPECT_EQ(s.advisories.invalid, 1u);
}

TEST(MonitorView, ListsTheActiveAdvisoriesWithCountsAndAlarmsStandOut) {
  MonitorModel m;
  m.on_advisory(advisory("cell-1", "stiffness_drift"), t0, t0);
  m.on_advisory(advisory("cell-1", "source_silent", "alarm", ""), t0 + 1s, t0 + 1s);
  m.on_advisory(advisory("cell-1", "bad", "loud"), t0, t0);
  ViewOptions view;
  const std::string text = render(m.snapshot(t0 + 2s), view);
  EXPECT_NE(text.find("ADVISORIES (2 active: 1 alarm, 1 warning, 0 info; received 2: 1 alarm, "
                      "1 warning, 0 info; 1 invalid skipped)"),
            std::string::npos)
      << text;
  const auto alarm = text.find("cell-1@2b3c4d  ALARM");
  const auto warning = text.find("cell-1@2b3c4d  warning   stiffness_drift");
  ASSERT_NE(alarm, std::string::npos) << text;
  ASSERT_NE(warning, std::string::npos) << text;
  EXPECT_LT(alarm, warning);  // newest first
  EXPECT_NE(text.find("source_silent of cell-1"), std::string::npos);
  EXPECT_EQ(text.find("\x1b[1;31m"), std::string::npos);  // no colour in plain text

  view.ansi = true;
  const std::string screen = render(m.snapshot(t0 + 2s), view);
  const auto red = screen.find("\x1b[1;31m  cell-1@2b3c4d  ALARM");
  ASSERT_NE(red, std::string::npos) << screen;
  EXPECT_EQ(screen.find("\x1b[1;31m", red + 1), std::string::npos);  // the warning is not red
}

TEST(MonitorView, SaysWhenNoAdvisoryIsActive) {
  MonitorModel m;
  const std::string text = render(m.snapshot(t0), ViewOptions{});
  EXPECT_NE(text.find("ADVISORIES (0 active"), std::string::npos) << text;
  EXPECT_NE(text.find("(none active)"), std::string::npos);
}

}  // namespace
}  // namespace grindid::monitor
