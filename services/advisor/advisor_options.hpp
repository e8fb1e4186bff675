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
};

// Throws ConfigError naming file:line:key.
AdvisorOptions load_options(const CommandLine& line);

}  // namespace grindid::advisor_service
