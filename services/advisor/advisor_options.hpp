// What grindid-advisor runs with: the config file (advisor:, dds:) with command-line overrides.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "grindid/advisor/advisor_rules.hpp"
#include "grindid/app/cli.hpp"

namespace grindid::advisor_service {

struct CommandLine {
  app::CommonOptions common;
  std::optional<std::string> qos_file;
  std::optional<std::string> feed_estimator;
  std::optional<double> power_limit_w;
  std::optional<double> exit_after_s;
};

void add_command_line(CLI::App& cli, CommandLine& line);

struct AdvisorOptions {
  int domain_id = 0;
  std::string qos_file;
  std::string participant_profile;
  advisor::AdvisorRules rules;
  // Stop by itself after this much wall time (0: run until stopped); for tests and scripts.
  double exit_after_s = 0.0;
  // At the stop, how long the readers get to acknowledge the advisories (service.
  // stop_ack_timeout_s). Longer than the other services' 0.5 s: the logger is stopped after the
  // advisor, its advisories go with the advisor's writer, and at --speed 0 the logger is seconds
  // behind; bounded below grindid-launch's stop_timeout_s (10 s), so a dead reader still
  // matched until its lease ends holds the stop up at most this long.
  double stop_ack_timeout_s = 5.0;
};

// Throws ConfigError naming file:line:key.
AdvisorOptions load_options(const CommandLine& line);

}  // namespace grindid::advisor_service
