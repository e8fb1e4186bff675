// One run from database to files: analysis of every source, tables, plots, HTML page.
#pragma once

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "grindid/report/plots.hpp"
#include "grindid/report/report_options.hpp"
#include "grindid/report/run_data.hpp"
#include "grindid/report/source_analysis.hpp"
#include "grindid/report/table.hpp"

namespace grindid::report {

struct RunReport {
  std::unique_ptr<const RunData> data;     // the analyses point into it: keep it on the heap
  std::vector<SourceAnalysis> analyses;    // one per source
  std::vector<std::vector<Table>> tables;  // per source (aligned with analyses), report order
  std::vector<Table> advisory_tables;      // of the whole run (advisory_tables.hpp)
};

RunReport analyse_run(store::StoreReader& db, std::int64_t run_id, const AnalysisOptions& options);

struct WrittenFiles {
  std::filesystem::path folder;
  std::filesystem::path html;
  std::filesystem::path text;
  std::vector<std::filesystem::path> csv, json, png;
};

using Progress = std::function<void(const std::string& message)>;

// Writes DIR/run-<id>/: report.html (PNGs embedded), report.txt, report.json, tables/*.csv and
// *.json, plots/*.png. Throws PlotError when gnuplot fails (its messages quoted).
WrittenFiles write_run_report(const RunReport& report, const ReportOptions& options,
                              const std::filesystem::path& out_dir, const Progress& progress = {});

// DIR/index.html linking the run pages.
std::filesystem::path write_index(const std::vector<WrittenFiles>& runs,
                                  const std::filesystem::path& out_dir);

// The Table-2 comparison for stdout: the advisories' counts, then per power level each
// estimator's settled b and h next to the truth, the largest error against the truth and the
// verdicts.
std::string summary_text(const RunReport& report);

}  // namespace grindid::report
