// grindid-report: the A/B comparison of the estimators recorded in a logger database.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <optional>

#include "grindid/app/cli.hpp"
#include "grindid/app/logging.hpp"
#include "grindid/app/main_guard.hpp"
#include "grindid/report/report_options.hpp"
#include "grindid/report/run_data.hpp"
#include "grindid/report/run_report.hpp"
#include "grindid/store/store_reader.hpp"
#include "grindid/store/store_uri.hpp"

namespace {

namespace fs = std::filesystem;
using namespace grindid;

struct Options {
  app::CommonOptions common;
  std::string db_file;
  std::optional<std::int64_t> run_id;
  std::string out_dir;
  bool summary = false;
  bool no_plots = false;
};

std::vector<std::int64_t> selected_runs(store::StoreReader& db, const Options& options) {
  const std::vector<std::int64_t> all = report::run_ids(db);
  if (options.run_id) {
    if (std::find(all.begin(), all.end(), *options.run_id) == all.end()) {
      throw std::runtime_error(db.location() + ": no run " + std::to_string(*options.run_id) +
                               " (runs: " + std::to_string(all.size()) + ")");
    }
    return {*options.run_id};
  }
  if (all.empty()) throw std::runtime_error(db.location() + ": the database holds no runs");
  return all;
}

int run(const Options& options) {
  report::ReportOptions settings;
  if (!options.common.config_file.empty()) {
    settings = report::load_report_options(options.common.config_file);
  }
  if (options.no_plots) settings.plots.enabled = false;
  const auto store = store::open_store_reader(options.db_file);
  store::StoreReader& db = *store;
  const auto runs = selected_runs(db, options);

  if (options.summary) {
    for (std::int64_t id : runs) {
      std::cout << report::summary_text(report::analyse_run(db, id, settings.analysis));
    }
    return 0;
  }
  if (options.out_dir.empty()) throw std::runtime_error("--out DIR is required (or use --summary)");
  std::vector<report::WrittenFiles> written;
  for (std::int64_t id : runs) {
    spdlog::info("run {}: analysing {}", id, db.location());
    const report::RunReport analysed = report::analyse_run(db, id, settings.analysis);
    written.push_back(report::write_run_report(
        analysed, settings, options.out_dir, [](const std::string& m) { spdlog::info("{}", m); }));
    const auto& files = written.back();
    spdlog::info("run {}: {} ({} CSV, {} JSON, {} PNG)", id, files.html.string(), files.csv.size(),
                 files.json.size(), files.png.size());
  }
  const fs::path index = report::write_index(written, options.out_dir);
  spdlog::info("index: {}", index.string());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  CLI::App cli{
      "grindid-report: compares the recorded estimators per power level (Table 2 and "
      "Figure 4 of the paper, generalised) and writes tables, plots and an HTML page"};
  app::add_common_options(cli, options.common, /*with_domain=*/false);
  cli.add_option("--db", options.db_file, store::kStoreHelp)->required();
  cli.add_option("--run", options.run_id, "run_id to report (default: every run)");
  cli.add_option("--out", options.out_dir, "output folder (run-<id>/report.html, tables, plots)");
  cli.add_flag("--summary", options.summary,
               "print the Table-2 comparison to stdout and write no files");
  cli.add_flag("--no-plots", options.no_plots, "skip gnuplot (tables and HTML only)");
  CLI11_PARSE(cli, argc, argv);
  return app::guarded_main("grindid-report", [&] {
    app::setup_logging("grindid-report", options.common.log_level);
    return run(options);
  });
}
