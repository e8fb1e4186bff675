// grindid-monitor: live terminal view of the estimators and sources on a DDS domain.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <ctime>
#include <iostream>
#include <optional>

#include "dds_feed.hpp"
#include "grindid/app/cli.hpp"
#include "grindid/app/logging.hpp"
#include "grindid/app/main_guard.hpp"
#include "grindid/app/stop_signal.hpp"
#include "grindid/dds/log_bridge.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/monitor/monitor_view.hpp"
#include "monitor_config.hpp"

namespace {

namespace app = grindid::app;
namespace dds = grindid::dds;
namespace monitor = grindid::monitor;
using namespace std::chrono_literals;

struct Options {
  app::CommonOptions common;
  std::string qos_file;
  bool once = false;
  std::optional<double> duration_s;
  std::optional<double> wait_s;
  bool plain = false;
};

std::string wall_clock() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%H:%M:%S", &local);
  return buffer;
}

// --once: wait until the domain has shown itself (something heard, nothing new for a second,
// at least 1.5 s for a rate), at most `wait`, then print one plain snapshot.
int print_once(monitor::MonitorModel& model, int domain, std::chrono::duration<double> wait,
               const app::StopSignal& stop) {
  const auto start = monitor::Clock::now();
  while (!stop.requested()) {
    const auto now = monitor::Clock::now();
    const auto last = model.last_appearance();
    const bool settled =
        last && model.estimator_count() > 0 && now - start >= 1500ms && now - *last >= 1000ms;
    if (settled || now - start >= wait) break;
    stop.wait_for(100ms);
  }
  monitor::ViewOptions view;
  view.domain_id = domain;
  view.clock_text = wall_clock();
  std::cout << monitor::render(model.snapshot(monitor::Clock::now()), view) << std::flush;
  return 0;
}

int run_live(monitor::MonitorModel& model, int domain, double refresh_hz, const Options& options,
             const app::StopSignal& stop) {
  const auto period = std::chrono::duration<double>(1.0 / refresh_hz);
  const auto start = monitor::Clock::now();
  monitor::ViewOptions view;
  view.ansi = !options.plain;
  view.domain_id = domain;
  view.footer = "Ctrl-C to quit";
  while (!stop.requested()) {
    const auto now = monitor::Clock::now();
    if (options.duration_s && now - start >= std::chrono::duration<double>(*options.duration_s))
      break;
    view.clock_text = wall_clock();
    std::cout << monitor::render(model.snapshot(now), view);
    if (options.plain) std::cout << "\n";
    std::cout << std::flush;
    stop.wait_for(std::chrono::duration_cast<std::chrono::milliseconds>(period));
  }
  return 0;
}

int run(const Options& options) {
  monitor::MonitorConfig config = monitor::load_monitor_config(options.common.config_file);
  const int domain = app::resolve_domain(options.common, config.dds.domain);
  dds::use_deployment_of("monitor", options.common.deployment, config.dds);
  dds::load_qos_profiles(dds::resolve_qos_file(options.qos_file, config.dds.qos_file));
  dds::FastDdsLogBridge fastdds_log;
  app::StopSignal stop;
  monitor::MonitorModel model(config.model);  // outlives the feed that writes into it
  dds::ParticipantOptions participant_options;
  participant_options.domain_id = domain;
  participant_options.profile = config.dds.participant_profile;
  participant_options.name = "grindid-monitor";
  dds::Participant participant(participant_options);
  monitor::FeedOptions feed_options;
  feed_options.estimate_depth = config.estimate_depth;
  monitor::DdsFeed feed(participant, model, feed_options);
  spdlog::info("watching domain {}", domain);
  if (options.once) {
    const double wait = options.wait_s.value_or(config.discovery_wait_s);
    return print_once(model, domain, std::chrono::duration<double>(wait), stop);
  }
  return run_live(model, domain, config.refresh_hz, options, stop);
}

}  // namespace

int main(int argc, char** argv) {
  Options options;
  options.common.log_level = "warn";  // log lines would tear the live screen
  CLI::App cli{
      "grindid-monitor: live view of every estimator and source on a DDS domain "
      "(latest h, b, n +- sd, rates, rejected/repaired/reopened counts, ages, presence)"};
  app::add_common_options(cli, options.common);
  app::add_qos_option(cli, options.qos_file);
  app::add_deployment_options(cli, options.common.deployment);
  cli.add_flag("--once", options.once,
               "print one plain snapshot after discovery (at most --wait seconds) and exit");
  cli.add_option("--wait", options.wait_s, "--once: longest discovery wait in seconds (default 3)")
      ->check(CLI::PositiveNumber);
  cli.add_option("--duration", options.duration_s, "stop the live view after S seconds")
      ->check(CLI::PositiveNumber);
  cli.add_flag("--plain", options.plain,
               "live view without cursor codes: frames are appended (for logs and pipes)");
  CLI11_PARSE(cli, argc, argv);
  return app::guarded_main("grindid-monitor", [&] {
    app::setup_logging("grindid-monitor", options.common.log_level);
    return run(options);
  });
}
