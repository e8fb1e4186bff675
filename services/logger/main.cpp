// grindid-logger: records every grindid topic of a DDS domain into an SQLite database or a
// PostgreSQL server.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>

#include "grindid/app/cli.hpp"
#include "grindid/app/logging.hpp"
#include "grindid/app/main_guard.hpp"
#include "grindid/app/stop_signal.hpp"
#include "grindid/dds/log_bridge.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/settings.hpp"
#include "grindid/store/database.hpp"
#include "grindid/store/store_uri.hpp"
#include "logger_app.hpp"
#include "logger_config.hpp"

int main(int argc, char** argv) {
  CLI::App cli{
      "Records contact samples, estimates, estimator status, source status and simulator truth "
      "into SQLite or PostgreSQL until SIGINT/SIGTERM, then drains, commits and closes the run "
      "row."};
  grindid::app::CommonOptions common;
  grindid::app::add_common_options(cli, common);
  std::string db_path;
  std::string qos_file;
  cli.add_option("--db", db_path,
                 std::string(grindid::store::kStoreHelp) + " (overrides logger.db)");
  grindid::app::add_qos_option(cli, qos_file);
  grindid::app::add_deployment_options(cli, common.deployment);
  bool overwrite = false;
  cli.add_flag("--overwrite", overwrite,
               "start a new database file (delete FILE and its -wal/-shm) instead of appending; a "
               "PostgreSQL database is kept (a warning says so)");
  CLI11_PARSE(cli, argc, argv);

  return grindid::app::guarded_main("grindid-logger", [&] {
    grindid::app::setup_logging("grindid-logger", common.log_level);
    auto config = grindid::logger::load_logger_config(common.config_file);
    if (!db_path.empty()) config.db_path = db_path;
    const int domain = grindid::app::resolve_domain(common, config.dds.domain);
    grindid::dds::use_deployment_of("logger", common.deployment, config.dds);
    grindid::dds::load_qos_profiles(grindid::dds::resolve_qos_file(qos_file, config.dds.qos_file));
    if (overwrite) {
      const auto store = grindid::store::parse_store_uri(config.db_path);
      if (store.kind == grindid::store::StoreUri::Kind::kSqlite) {
        grindid::store::remove_database_files(store.target);
      } else {
        // A shared database is never wiped by one logger: its runs stay apart by run_id.
        spdlog::warn(
            "--overwrite: {} is a PostgreSQL database, kept as it is (this run is "
            "added to it)",
            store.display);
      }
    }
    grindid::dds::FastDdsLogBridge fastdds_log;
    grindid::app::StopSignal stop_signal;
    grindid::logger::LoggerApp logger(config, domain);
    return logger.run(&stop_signal);
  });
}
