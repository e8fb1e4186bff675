// The report on a synthetic logger database: numbers against direct SQL and the analysis
// library, truth columns, intervals, verdicts, and the written files (HTML, PNG, CSV, JSON).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "grindid/analysis/batch_fit.hpp"
#include "grindid/analysis/settled.hpp"
#include "grindid/report/gnuplot.hpp"
#include "grindid/report/report_tables.hpp"
#include "grindid/report/run_report.hpp"
#include "grindid/store/database.hpp"
#include "grindid/store/queries.hpp"
#include "support/scratch_dir.hpp"
#include "test_database.hpp"
#include "text_formats.hpp"

namespace grindid::report {
namespace {

namespace fs = std::filesystem;

// One private folder per test process, removed when it ends.
fs::path scratch_dir() {
  static const grindid::test::ScratchDir dir("report-run");
  return dir.path();
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::size_t count_of(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (auto pos = text.find(needle); pos != std::string::npos; pos = text.find(needle, pos + 1))
    ++n;
  return n;
}

class ReportRun : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { db_path_ = testing::cached_database("synthetic", build); }
  static void TearDownTestSuite() {
    std::error_code ignored;
    fs::remove_all(scratch_dir(), ignored);
  }

  static void build(const std::string& path) {
    testing::TestDatabase db(path);
    expect_run(db.add_run("2024-01-01T00:00:00Z"), truth_run_);
    testing::fill_synthetic_run(db, truth_run_, {});
    testing::SyntheticRun replay;
    replay.source_id = "replay-bench";
    replay.with_truth = false;
    replay.levels = {{800, 2.0e4, 300.0}, {2000, 2.2e4, 350.0}};
    replay.seed = 11;
    replay.estimate_exponent = true;
    expect_run(db.add_run("2024-01-02T00:00:00Z"), plain_run_);
    testing::fill_synthetic_run(db, plain_run_, replay);
    expect_run(db.add_run("2024-01-03T00:00:00Z"), empty_run_);
    // A run whose only estimator answered nothing inside the contact segments.
    expect_run(db.add_run("2024-01-04T00:00:00Z"), sparse_run_);
    const std::string sparse = std::to_string(sparse_run_);
    db.exec("INSERT INTO samples SELECT " + sparse +
            ", 'sim-8', seq, stamp_s, penetration_m, velocity_mps, force_n, power_setpoint_w, "
            "in_contact FROM samples WHERE run_id = " +
            std::to_string(truth_run_));
    db.exec("INSERT INTO estimates SELECT " + sparse +
            ", estimator_id, algorithm, 'sim-8', e.seq, e.stamp_s, stiffness, damping, exponent, "
            "stiffness_sd, damping_sd, exponent_sd, predicted_force_n, innovation_n, nis, flags, "
            "update_ns FROM estimates e JOIN samples s USING (run_id, source_id, seq) WHERE "
            "e.run_id = " +
            std::to_string(truth_run_) + " AND e.estimator_id = 'ukf-a' AND s.in_contact = 0");
  }

  static void expect_run(std::int64_t got, std::int64_t wanted) {
    if (got != wanted) throw std::runtime_error("unexpected run_id " + std::to_string(got));
  }

  // With a 20 % settled window: the synthetic segments are short, and the interval and
  // significance tests below need more rows than the default 5 % window holds.
  static RunReport analyse(std::int64_t run) {
    store::Database db(db_path_, store::Database::Mode::kReadOnly);
    AnalysisOptions options;
    options.settled_fraction = 0.2;
    store::SqliteReader reader(db);
    return analyse_run(reader, run, options);
  }

  // Direct SQL: segments as islands of consecutive in-contact seqs, the settled window as the
  // last ceil(n / 5) seqs (fraction 0.2; the estimators of this run end their segments with
  // clean updates, so the window ends at the segment's end), the aggregate over the
  // estimator's rows in it.
  static double sql_window(const std::string& aggregate, const std::string& estimator, int segment,
                           bool whole_segment = false) {
    sqlite3* raw = nullptr;
    sqlite3_open_v2(db_path_.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
    const std::string first = whole_segment ? "first" : "last - (last - first + 1 + 4) / 5 + 1";
    const std::string sql =
        "WITH contact AS (SELECT seq, seq - ROW_NUMBER() OVER (ORDER BY seq) AS island "
        "  FROM samples WHERE run_id = " +
        std::to_string(truth_run_) +
        " AND in_contact = 1), "
        "segs AS (SELECT MIN(seq) AS first, MAX(seq) AS last FROM contact GROUP BY island), "
        "numbered AS (SELECT first, last, ROW_NUMBER() OVER (ORDER BY first) - 1 AS idx FROM "
        "segs), "
        "win AS (SELECT idx, " +
        first +
        " AS wfirst, last FROM numbered) "
        "SELECT " +
        aggregate +
        " FROM estimates e JOIN win w ON e.seq BETWEEN w.wfirst AND w.last "
        "LEFT JOIN samples s ON s.source_id = e.source_id AND s.seq = e.seq "
        "WHERE e.run_id = " +
        std::to_string(truth_run_) + " AND e.estimator_id = '" + estimator +
        "' AND w.idx = " + std::to_string(segment);
    sqlite3_stmt* stmt = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(raw, sql.c_str(), -1, &stmt, nullptr), SQLITE_OK)
        << sqlite3_errmsg(raw);
    double value = NAN;
    if (sqlite3_step(stmt) == SQLITE_ROW) value = sqlite3_column_double(stmt, 0);
    sqlite3_finalize(stmt);
    sqlite3_close(raw);
    return value;
  }

  static inline std::string db_path_;
  // A fresh database numbers its runs from 1.
  static constexpr std::int64_t truth_run_ = 1;
  static constexpr std::int64_t plain_run_ = 2;
  static constexpr std::int64_t empty_run_ = 3;
  static constexpr std::int64_t sparse_run_ = 4;
};

TEST_F(ReportRun, FindsEveryPowerLevelWithItsTruth) {
  const RunReport r = analyse(truth_run_);
  ASSERT_EQ(r.analyses.size(), 1u);
  const auto& a = r.analyses[0];
  ASSERT_EQ(a.segments.size(), 3u);
  EXPECT_DOUBLE_EQ(a.segments[0].power_w, 500.0);
  EXPECT_DOUBLE_EQ(a.segments[2].power_w, 3000.0);
  for (const auto& s : a.segments) {
    ASSERT_TRUE(s.truth.has_value());
    EXPECT_DOUBLE_EQ(s.truth->power_setpoint_w, s.power_w);
  }
  EXPECT_EQ(a.metrics.size(), 6u);
  EXPECT_EQ(a.comparisons.size(), 3u);
}

TEST_F(ReportRun, SettledValuesAgreeWithDirectSql) {
  const RunReport r = analyse(truth_run_);
  for (const auto& m : r.analyses[0].metrics) {
    SCOPED_TRACE(m.estimator_id + " segment " + std::to_string(m.segment));
    const double h = sql_window("AVG(e.stiffness)", m.estimator_id, m.segment);
    const double b = sql_window("AVG(e.damping)", m.estimator_id, m.segment);
    const double h2 = sql_window("AVG(e.stiffness * e.stiffness)", m.estimator_id, m.segment);
    const double count = sql_window("COUNT(*)", m.estimator_id, m.segment);
    EXPECT_NEAR(m.stiffness.settled.mean, h, 1e-9 * h);
    EXPECT_NEAR(m.damping.settled.mean, b, 1e-9 * b);
    EXPECT_EQ(static_cast<double>(m.settled_estimates), count);
    const double sd = std::sqrt((h2 - h * h) * count / (count - 1));
    EXPECT_NEAR(m.stiffness.settled.sd, sd, 1e-3 * sd);
  }
}

TEST_F(ReportRun, SettledValuesAgreeWithTheAnalysisLibrary) {
  store::Database db(db_path_, store::Database::Mode::kReadOnly);
  store::SqliteReader reader(db);
  const RunReport r = analyse_run(reader, truth_run_, AnalysisOptions{});
  for (const std::string id : {"ukf-a", "rls-b"}) {
    std::vector<analysis::SeriesPoint> series;
    for (const auto& row : store::read_estimate_series(db, id, "sim-7", truth_run_)) {
      analysis::SeriesPoint p;
      p.time_s = row.estimate.stamp_s;
      p.power_w = row.power_setpoint_w;
      p.in_contact = row.in_contact;
      p.estimate.stiffness = row.estimate.stiffness;
      p.estimate.damping = row.estimate.damping;
      p.estimate.exponent = row.estimate.exponent;
      p.estimate.flags = row.estimate.flags;
      series.push_back(p);
    }
    const auto expected = analysis::settled_by_segment(series);
    ASSERT_EQ(expected.size(), 3u);
    for (const auto& m : r.analyses[0].metrics) {
      if (m.estimator_id != id) continue;
      const auto& e = expected.at(static_cast<std::size_t>(m.segment));
      EXPECT_NEAR(m.stiffness.settled.mean, e.stiffness_mean, 1e-9 * e.stiffness_mean);
      EXPECT_NEAR(m.damping.settled.mean, e.damping_mean, 1e-9 * e.damping_mean);
      EXPECT_EQ(m.settled_estimates, e.settled_samples);
    }
  }
}

TEST_F(ReportRun, ForceNisCountsAndCostAgreeWithDirectSql) {
  const RunReport r = analyse(truth_run_);
  for (const auto& m : r.analyses[0].metrics) {
    SCOPED_TRACE(m.estimator_id + " segment " + std::to_string(m.segment));
    const double mse =
        sql_window("AVG((s.force_n - e.predicted_force_n) * (s.force_n - e.predicted_force_n))",
                   m.estimator_id, m.segment, true);
    EXPECT_NEAR(m.force_rmse_n * m.force_rmse_n, mse, 1e-9 * mse);
    EXPECT_NEAR(
        m.mean_nis,
        sql_window("AVG(CASE WHEN e.flags & 1 THEN e.nis END)", m.estimator_id, m.segment, true),
        1e-9 * m.mean_nis);
    EXPECT_EQ(static_cast<double>(m.rejected),
              sql_window("SUM((e.flags & 12) != 0)", m.estimator_id, m.segment, true));
    EXPECT_EQ(static_cast<double>(m.repaired),
              sql_window("SUM((e.flags & 16) != 0)", m.estimator_id, m.segment, true));
    EXPECT_NEAR(m.update_mean_us,
                sql_window("AVG(e.update_ns) / 1000.0", m.estimator_id, m.segment, true), 1e-6);
  }
  EXPECT_GT(r.analyses[0].metrics[0].rejected + r.analyses[0].metrics[1].rejected, 0u);
}

TEST_F(ReportRun, EstimatorTableShowsTheLastStatusCountsWithReopened) {
  const RunReport r = analyse(truth_run_);
  const Table t = estimator_table(r.analyses[0], r.data->status);
  const std::size_t id = t.column_index("estimator_id");
  ASSERT_EQ(t.rows.size(), 2u);
  // The synthetic status counts what the synthetic estimates' flags say.
  for (const auto& [key, flag] :
       std::vector<std::pair<std::string, int>>{{"status_repaired", 16}, {"status_reopened", 32}}) {
    for (const auto& row : t.rows) {
      const std::string estimator = std::get<std::string>(row[id]);
      sqlite3* raw = nullptr;
      sqlite3_open_v2(db_path_.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr);
      const std::string sql =
          "SELECT SUM((flags & " + std::to_string(flag) +
          ") != 0) FROM estimates WHERE run_id = " + std::to_string(truth_run_) +
          " AND estimator_id = '" + estimator + "'";
      sqlite3_stmt* stmt = nullptr;
      ASSERT_EQ(sqlite3_prepare_v2(raw, sql.c_str(), -1, &stmt, nullptr), SQLITE_OK);
      ASSERT_EQ(sqlite3_step(stmt), SQLITE_ROW);
      const std::int64_t from_flags = sqlite3_column_int64(stmt, 0);
      sqlite3_finalize(stmt);
      sqlite3_close(raw);
      EXPECT_EQ(std::get<std::int64_t>(row[t.column_index(key)]), from_flags)
          << estimator << " " << key;
      if (estimator == "rls-b") {
        EXPECT_GT(from_flags, 0) << key;
      }
    }
  }
}

TEST_F(ReportRun, Table2ShowsTheBatchReferenceOfEverySegment) {
  const RunReport r = analyse(truth_run_);
  const SourceAnalysis& a = r.analyses[0];
  const Table t = table2_table(a);
  ASSERT_EQ(t.rows.size(), a.segments.size());
  ASSERT_FALSE(a.any_estimates_exponent());  // the truth run's estimators have n fixed at 1
  for (const auto& segment : a.segments) {
    // Directly: the fit of the segment's in-contact samples, as read from the database.
    store::Database db(db_path_, store::Database::Mode::kReadOnly);
    std::vector<estimation::ContactMeasurement> data;
    store::RowFilter filter;
    filter.run_id = truth_run_;
    for (const auto& s : store::read_samples(db, filter)) {
      if (s.in_contact && s.seq >= segment.seq_first && s.seq <= segment.seq_last) {
        data.push_back({s.stamp_s, s.penetration_m, s.velocity_mps, s.force_n});
      }
    }
    ASSERT_GT(data.size(), 100u);
    const analysis::BatchFit direct = analysis::batch_fit(data, false, 1.0);
    const auto& row = t.rows.at(static_cast<std::size_t>(segment.index));
    const auto cell = [&](const std::string& key) {
      return std::get<double>(row.at(t.column_index(key)));
    };
    SCOPED_TRACE("segment " + std::to_string(segment.index));
    EXPECT_NEAR(cell("stiffness_batch"), direct.stiffness, 1e-9 * direct.stiffness);
    EXPECT_NEAR(cell("stiffness_batch_sd"), direct.stiffness_sd, 1e-9 * direct.stiffness_sd);
    EXPECT_NEAR(cell("damping_batch"), direct.damping, 1e-9 * std::abs(direct.damping));
    EXPECT_NEAR(cell("damping_batch_sd"), direct.damping_sd, 1e-9 * direct.damping_sd);
    EXPECT_GT(cell("stiffness_batch_sd"), 0.0);
    // The synthetic force is the truth's model plus noise: the fit finds the truth's h.
    EXPECT_NEAR(cell("stiffness_batch"), segment.truth->stiffness, 0.02 * segment.truth->stiffness);
  }
}

TEST_F(ReportRun, IntervalsContainTheMeanAndRespectAutocorrelation) {
  const RunReport r = analyse(truth_run_);
  for (const auto& m : r.analyses[0].metrics) {
    for (const ParameterMetrics* p : {&m.stiffness, &m.damping}) {
      EXPECT_GT(p->settled.half_width, 0.0);
      EXPECT_LE(p->settled.lower(), p->settled.mean);
      EXPECT_GE(p->settled.upper(), p->settled.mean);
      // The fake estimates are AR(1) with phi >= 0.95: far fewer effective samples than rows.
      EXPECT_LT(p->settled.effective_count, 0.2 * static_cast<double>(p->settled.count));
    }
  }
}

TEST_F(ReportRun, TruthColumnsShowTheErrors) {
  const RunReport r = analyse(truth_run_);
  const Table t = settled_table(r.analyses[0], 0.95);
  for (const std::string key : {"stiffness_truth", "stiffness_error_pct", "stiffness_truth_in_ci",
                                "damping_truth", "damping_error_pct", "damping_truth_in_ci"}) {
    EXPECT_NO_THROW(t.column_index(key)) << key;
  }
  // No estimator of this run estimates n: a fixed exponent is no result, so no n columns.
  EXPECT_THROW(t.column_index("exponent"), std::out_of_range);
  const std::size_t truth = t.column_index("stiffness_truth");
  const std::size_t error = t.column_index("stiffness_error_pct");
  const std::size_t id = t.column_index("estimator_id");
  ASSERT_EQ(t.rows.size(), 6u);
  EXPECT_DOUBLE_EQ(std::get<double>(t.rows[0][truth]), 1.64e4);
  for (const auto& row : t.rows) {
    // ukf-a converges within a fraction of the 4 s segment: settled well within 1 %.
    if (std::get<std::string>(row[id]) == "ukf-a") {
      EXPECT_LT(std::fabs(std::get<double>(row[error])), 1.0);
    }
  }
  const Table table2 = table2_table(r.analyses[0]);
  EXPECT_NO_THROW(table2.column_index("damping_truth"));
  EXPECT_NO_THROW(table2.column_index("stiffness_ukf-a"));
}

TEST_F(ReportRun, NoTruthColumnsWithoutTruth) {
  const RunReport r = analyse(plain_run_);
  ASSERT_EQ(r.analyses.size(), 1u);
  EXPECT_EQ(r.analyses[0].source->source_id, "replay-bench");
  EXPECT_FALSE(r.analyses[0].has_truth());
  EXPECT_THROW(settled_table(r.analyses[0], 0.95).column_index("stiffness_truth"),
               std::out_of_range);
  EXPECT_THROW(table2_table(r.analyses[0]).column_index("damping_truth"), std::out_of_range);
  // rls-b estimates n here (rls-log): n columns appear, without truth.
  EXPECT_NO_THROW(settled_table(r.analyses[0], 0.95).column_index("exponent_ci_low"));
  EXPECT_NO_THROW(table2_table(r.analyses[0]).column_index("exponent_rls-b"));
  EXPECT_NO_THROW(dynamics_table(r.analyses[0]).column_index("jitter_exponent_pct"));
}

TEST_F(ReportRun, VerdictPrefersTheSteadierFasterEstimator) {
  const RunReport r = analyse(truth_run_);
  const auto& a = r.analyses[0];
  for (std::size_t s = 0; s < a.segments.size(); ++s) {
    SCOPED_TRACE(a.verdicts[s]);
    EXPECT_NE(a.verdicts[s].find("steadier: ukf-a"), std::string::npos);
    EXPECT_NE(a.verdicts[s].find("faster to settle: ukf-a"), std::string::npos);
    const auto metrics = a.metrics_of(static_cast<int>(s));
    ASSERT_EQ(metrics.size(), 2u);
    const SegmentMetrics& rls = *metrics[0];  // estimators are ordered by id: rls-b, ukf-a
    const SegmentMetrics& ukf = *metrics[1];
    EXPECT_LT(ukf.stiffness.jitter, rls.stiffness.jitter);
    EXPECT_LT(ukf.settling_time_s(), rls.settling_time_s());
  }
  for (const auto& c : a.comparisons) {
    EXPECT_TRUE(c.steadiness.excludes_zero());
    EXPECT_TRUE(c.settling_significant);
  }
}

TEST_F(ReportRun, WritesHtmlWithEmbeddedPlotsAndParsableTables) {
  const fs::path out = scratch_dir() / "out";
  fs::remove_all(out);
  const RunReport r = analyse(truth_run_);
  ReportOptions options;
  options.plots.width = 800;
  options.plots.height = 400;
  const WrittenFiles files = write_run_report(r, options, out);

  ASSERT_TRUE(fs::exists(files.html));
  const std::string html = read_file(files.html);
  EXPECT_EQ(count_of(html, "<img "), files.png.size());
  EXPECT_EQ(count_of(html, "src=\"data:image/png;base64,iVBORw0KGgo"), files.png.size());
  EXPECT_EQ(html.find("src=\"plots/"), std::string::npos);  // nothing links outside the page
  EXPECT_NE(html.find("Verdict per power level"), std::string::npos);

  ASSERT_EQ(files.png.size(), 7u);  // h, b over time; settled h, b; their errors; innovation/NIS
  for (const auto& png : files.png) {
    SCOPED_TRACE(png.string());
    ASSERT_TRUE(fs::exists(png));
    EXPECT_GT(fs::file_size(png), 5000u);
    EXPECT_EQ(read_file(png).substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  }

  ASSERT_EQ(files.csv.size(), 6u);
  for (const auto& csv : files.csv) {
    SCOPED_TRACE(csv.string());
    const auto rows = testing::parse_csv(read_file(csv));
    ASSERT_GE(rows.size(), 2u);
    for (const auto& row : rows) EXPECT_EQ(row.size(), rows[0].size());
  }
  for (const auto& json : files.json) {
    SCOPED_TRACE(json.string());
    testing::JsonChecker checker(read_file(json));
    EXPECT_NO_THROW(checker.check());
  }
  testing::JsonChecker whole(read_file(files.folder / "report.json"));
  EXPECT_NO_THROW(whole.check());
  EXPECT_GT(whole.objects(), 20u);
  const std::string text = read_file(files.text);
  EXPECT_NE(text.find("b truth"), std::string::npos);
  EXPECT_NE(text.find("Geyer"), std::string::npos);
}

TEST_F(ReportRun, EmptyAndSparseRunsStillGiveAReport) {
  const fs::path out = scratch_dir() / "out-sparse";
  fs::remove_all(out);
  const RunReport empty = analyse(empty_run_);
  EXPECT_TRUE(empty.analyses.empty());
  EXPECT_NE(summary_text(empty).find("no samples or estimates"), std::string::npos);
  const WrittenFiles empty_files = write_run_report(empty, ReportOptions{}, out);
  EXPECT_TRUE(fs::exists(empty_files.html));
  EXPECT_TRUE(empty_files.png.empty());

  const RunReport sparse = analyse(sparse_run_);
  ASSERT_EQ(sparse.analyses.size(), 1u);
  const auto& a = sparse.analyses[0];
  EXPECT_EQ(a.segments.size(), 3u);
  for (const auto& m : a.metrics) {
    EXPECT_EQ(m.estimates, 0u);
    EXPECT_TRUE(std::isnan(m.stiffness.settled.mean));
  }
  // It answered nothing in contact: no settled value, said in the verdict.
  EXPECT_NE(a.verdicts[0].find("no settled value: ukf-a no updates"), std::string::npos)
      << a.verdicts[0];
  // Only the traces over time have data; figures without a point are left out, not failed.
  const WrittenFiles files = write_run_report(sparse, ReportOptions{}, out);
  EXPECT_EQ(files.png.size(), 2u);
  testing::JsonChecker json(read_file(files.folder / "report.json"));
  EXPECT_NO_THROW(json.check());
}

TEST_F(ReportRun, GnuplotFailuresAreReportedWithItsMessages) {
  const fs::path work = scratch_dir() / "gnuplot-errors";
  fs::create_directories(work);
  try {
    Gnuplot missing("/nonexistent/gnuplot", "pngcairo", work);
    FAIL() << "a missing gnuplot was accepted";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot start"), std::string::npos) << e.what();
  }
  Gnuplot gnuplot("gnuplot", "pngcairo", work);
  try {
    gnuplot.run("broken", "plot sin(x) with nonsense_style\n");
    FAIL() << "a broken script passed";
  } catch (const PlotError& e) {
    EXPECT_NE(std::string(e.what()).find("broken.gp"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("exit"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace grindid::report
