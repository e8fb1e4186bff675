// grindid-summary: the settled estimates of a recorded run, per power level, next to the truth.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <iostream>

#include "db_summary.hpp"
#include "grindid/app/cli.hpp"
#include "grindid/app/logging.hpp"
#include "grindid/app/main_guard.hpp"
#include "grindid/store/store_reader.hpp"
#include "grindid/store/store_uri.hpp"
#include "summary_config.hpp"

// Distinct from 1 (an error): the database was read, but a settled value is missing.
constexpr int kExitIncomplete = 3;

int main(int argc, char** argv) {
  CLI::App cli{
      "Prints, per source and contact segment (power level), every estimator's settled "
      "stiffness h and damping b (mean over the last part of the segment) next to the "
      "simulator's truth, read from a grindid-logger database."};
  grindid::app::CommonOptions common;
  grindid::app::add_common_options(cli, common, false);
  std::string db_path;
  std::optional<std::int64_t> run_id;
  std::optional<std::string> source_id;
  std::optional<double> settled_fraction;
  cli.add_option("--db", db_path, grindid::store::kStoreHelp)->required();
  cli.add_option("--run", run_id, "only this run (default: every run)");
  cli.add_option("--source", source_id, "only this source id (default: every source)");
  cli.add_option("--settled-fraction", settled_fraction,
                 "tail of each contact segment that is averaged (default 0.05)")
      ->check(CLI::Range(0.0, 1.0));
  bool allow_incomplete = false;
  cli.add_flag("--allow-incomplete", allow_incomplete,
               "exit 0 even when a segment has no settled value (an estimator that did not "
               "answer the end of a segment, or never updated in it); by default that exits 3");
  CLI11_PARSE(cli, argc, argv);

  return grindid::app::guarded_main("grindid-summary", [&] {
    grindid::app::setup_logging("grindid-summary", common.log_level);
    auto options = grindid::summary::load_summary_config(common.config_file);
    if (run_id) options.run_id = run_id;
    if (source_id) options.source_id = source_id;
    if (settled_fraction) options.settled_fraction = *settled_fraction;
    const auto db = grindid::store::open_store_reader(db_path);
    const auto summaries = grindid::summary::summarize(*db, options);
    std::cout << grindid::summary::format_summary(summaries)
              << grindid::summary::format_advisories(
                     grindid::summary::read_advisories(*db, options))
              << std::flush;
    for (const auto& line : grindid::summary::cut_off_streams(summaries)) spdlog::warn("{}", line);
    const auto missing = grindid::summary::segments_without_settled_value(summaries);
    for (const auto& line : missing) spdlog::warn("no settled value: {}", line);
    if (missing.empty() || allow_incomplete) return 0;
    spdlog::error("{} segment(s) without a settled value (--allow-incomplete accepts that)",
                  missing.size());
    return kExitIncomplete;
  });
}
