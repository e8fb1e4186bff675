// The report on a simulated run recorded with grindid_store's writer: the simulator's truth,
// the estimation core with the shipped offline tuning (ukf, ukf-n, rls, rls-log), the report's
// truth matching, error columns and exponent columns.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>

#include "grindid/config/estimator_entry.hpp"
#include "grindid/config/yaml_document.hpp"
#include "grindid/estimation/estimator.hpp"
#include "grindid/report/report_tables.hpp"
#include "grindid/report/run_report.hpp"
#include "grindid/sim/grinding_simulator.hpp"
#include "grindid/store/record_writer.hpp"
#include "support/scratch_dir.hpp"
#include "test_database.hpp"

namespace grindid::report {
namespace {

namespace fs = std::filesystem;

// Records one simulated run into path as the logger would.
void record_simulated_run(const std::string& path) {
  const auto doc = config::YamlDocument::load(GRINDID_OFFLINE_CONFIG);
  const config::MappingReader root(doc, doc.root(), "");
  const auto configs = config::parse_estimators(root, "estimators");
  std::vector<std::unique_ptr<estimation::Estimator>> estimators;
  for (const auto& c : configs) estimators.push_back(estimation::make_estimator(c));

  sim::SimulationConfig sim_config;
  sim_config.contact_s = 5.0;  // shorter passes keep the test fast
  sim_config.seed = 3;
  sim::GrindingSimulator simulator(sim_config);
  const std::string source = "sim-3";

  store::RecordWriter writer(path, store::RunStart{85, "testhost", "sim_report_test"});
  int segment = -1;
  while (const auto s = simulator.next()) {
    store::SampleRow sample;
    sample.source_id = source;
    sample.seq = s->seq;
    sample.stamp_s = s->time_s;
    sample.penetration_m = s->penetration_m;
    sample.velocity_mps = s->velocity_mps;
    sample.force_n = s->force_n;
    sample.power_setpoint_w = s->power_w;
    sample.in_contact = s->in_contact;
    writer.add(sample);
    if (s->segment >= 0 && s->segment != segment) {
      segment = s->segment;
      store::TruthRow truth;
      truth.source_id = source;
      truth.seq_begin = s->seq;
      truth.stamp_s = s->time_s;
      truth.power_setpoint_w = s->power_w;
      truth.stiffness = s->true_stiffness;
      truth.damping = s->true_damping;
      truth.exponent = s->true_exponent;
      writer.add(truth);
    }
    const estimation::ContactMeasurement m{s->time_s, s->penetration_m, s->velocity_mps,
                                           s->force_n};
    for (std::size_t i = 0; i < estimators.size(); ++i) {
      const auto begin = std::chrono::steady_clock::now();
      const estimation::Estimate e = estimators[i]->update(m);
      const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                          std::chrono::steady_clock::now() - begin)
                          .count();
      store::EstimateRow row;
      row.estimator_id = configs[i].id;
      row.algorithm = configs[i].algorithm;
      row.source_id = source;
      row.seq = s->seq;
      row.stamp_s = s->time_s;
      row.stiffness = e.stiffness;
      row.damping = e.damping;
      row.exponent = e.exponent;
      row.stiffness_sd = e.stiffness_sd;
      row.damping_sd = e.damping_sd;
      row.exponent_sd = e.exponent_sd;
      row.predicted_force_n = e.predicted_force_n;
      row.innovation_n = e.innovation_n;
      row.nis = e.nis;
      row.flags = e.flags;
      row.update_ns = static_cast<std::uint32_t>(ns);
      writer.add(row);
    }
  }
  for (std::size_t i = 0; i < estimators.size(); ++i) {
    store::StatusRow status;
    status.estimator_id = configs[i].id;
    status.algorithm = configs[i].algorithm;
    status.updates = estimators[i]->counters().updates;
    status.skipped = estimators[i]->counters().skipped;
    status.rejected = estimators[i]->counters().rejected;
    status.repaired = estimators[i]->counters().repaired;
    status.reopened = estimators[i]->counters().reopened;
    status.samples_received = simulator.total_samples();
    status.config_summary = estimators[i]->summary();
    status.finished = true;
    writer.add(status);
  }
  writer.close();
}

class SimulatedRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    db_path_ = testing::cached_database("simulated", record_simulated_run);
  }
  static RunReport analyse() {
    store::Database db(db_path_, store::Database::Mode::kReadOnly);
    store::SqliteReader reader(db);
    return analyse_run(reader, 1, AnalysisOptions{});
  }
  static inline std::string db_path_;
};

TEST_F(SimulatedRun, MatchesEveryPassToItsTruth) {
  const RunReport r = analyse();
  ASSERT_EQ(r.analyses.size(), 1u);
  const auto& a = r.analyses[0];
  const auto levels = sim::table2_levels();
  ASSERT_EQ(a.segments.size(), levels.size());
  for (std::size_t i = 0; i < levels.size(); ++i) {
    ASSERT_TRUE(a.segments[i].truth) << i;
    EXPECT_DOUBLE_EQ(a.segments[i].power_w, levels[i].power_w);
    EXPECT_DOUBLE_EQ(a.segments[i].truth->stiffness, levels[i].stiffness);
    EXPECT_DOUBLE_EQ(a.segments[i].truth->damping, levels[i].damping);
  }
  EXPECT_EQ(a.metrics.size(), 4 * levels.size());
  EXPECT_EQ(a.comparisons.size(), 6 * levels.size());
}

TEST_F(SimulatedRun, ErrorColumnsAreAgainstTheTruth) {
  const RunReport r = analyse();
  const auto& a = r.analyses[0];
  const Table t = settled_table(a, 0.95);
  const std::size_t id = t.column_index("estimator_id");
  const std::size_t h = t.column_index("stiffness");
  const std::size_t h_truth = t.column_index("stiffness_truth");
  const std::size_t h_error = t.column_index("stiffness_error_pct");
  const std::size_t n_truth = t.column_index("exponent_truth");  // ukf-n, rls-log estimate n
  ASSERT_EQ(t.rows.size(), a.metrics.size());
  for (const auto& row : t.rows) {
    const double mean = std::get<double>(row[h]);
    const double truth = std::get<double>(row[h_truth]);
    EXPECT_NEAR(std::get<double>(row[h_error]), (mean / truth - 1.0) * 100.0, 1e-9);
    EXPECT_DOUBLE_EQ(std::get<double>(row[n_truth]), 1.0);
    // The stiffness is identified to far better than the 2 % between neighbouring levels, so a
    // pass matched to the wrong truth could not hide under this bound.
    if (std::get<std::string>(row[id]) == "ukf") {
      EXPECT_LT(std::fabs(mean / truth - 1.0), 0.01);
    }
  }
}

TEST_F(SimulatedRun, WritesExponentFiguresAndTheSummary) {
  const RunReport r = analyse();
  const grindid::test::ScratchDir scratch("sim-report");
  const fs::path out = scratch.path() / "report";
  ReportOptions options;
  options.plots.width = 700;
  options.plots.height = 350;
  const WrittenFiles files = write_run_report(r, options, out);
  bool exponent_plot = false;
  for (const auto& png : files.png) {
    if (png.filename().string().find("exponent_time") != std::string::npos) exponent_plot = true;
  }
  EXPECT_TRUE(exponent_plot);
  EXPECT_EQ(files.png.size(), 10u);  // h, b, n: time, settled, error; innovation/NIS
  std::error_code ignored;
  fs::remove_all(out, ignored);
  const std::string summary = summary_text(r);
  for (const std::string expected :
       {"b ukf", "b rls-log", "h truth", "n ukf-n", "Verdicts", "3000"}) {
    EXPECT_NE(summary.find(expected), std::string::npos) << expected << "\n" << summary;
  }
}

}  // namespace
}  // namespace grindid::report
