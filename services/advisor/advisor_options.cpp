#include "advisor_options.hpp"

#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/yaml_document.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/settings.hpp"
#include "grindid/dds/wire_ids.hpp"
#include "rules_config.hpp"

namespace grindid::advisor_service {

void add_command_line(CLI::App& cli, CommandLine& line) {
  app::add_common_options(cli, line.common);
  app::add_qos_option(cli, line.qos_file);
  app::add_deployment_options(cli, line.common.deployment);
  cli.add_option("--feed-estimator", line.feed_estimator,
                 "estimator id that feeds rt/grindid/contact_model (default: advisor.feed."
                 "estimator_id, empty = the one whose force prediction fits best)");
  cli.add_option("--power-limit", line.power_limit_w,
                 "advise about grinding above this power, W (default: advisor.power.limit_w, "
                 "2000)")
      ->check(CLI::PositiveNumber);
  cli.add_option("--exit-after", line.exit_after_s,
                 "stop after this many seconds (default: run "
                 "until SIGINT/SIGTERM)")
      ->check(CLI::PositiveNumber);
}

AdvisorOptions load_options(const CommandLine& line) {
  AdvisorOptions options;
  dds::DdsSettings dds_settings = dds::default_dds_settings();
  const std::string& file = line.common.config_file;
  if (!file.empty()) {
    const auto doc = config::YamlDocument::load(file);
    const config::MappingReader root(doc, doc.root(), "");
    dds_settings = dds::parse_dds_settings_of(root, file);
    if (root.has("advisor")) options.rules = parse_rules(root.child("advisor"));
    if (root.has("service")) {
      const auto service = root.child("service");
      options.stop_ack_timeout_s =
          service.optional_positive<double>("stop_ack_timeout_s", options.stop_ack_timeout_s);
      service.reject_unknown_keys();
    }
    root.reject_unknown_keys();
  }
  options.domain_id = app::resolve_domain(line.common, dds_settings.domain);
  options.qos_file = dds::resolve_qos_file(line.qos_file.value_or(""), dds_settings.qos_file);
  options.participant_profile = dds_settings.participant_profile;
  dds::use_deployment_of("advisor", line.common.deployment, dds_settings);
  if (line.feed_estimator) options.rules.feed.estimator_id = *line.feed_estimator;
  if (line.power_limit_w) options.rules.power.limit_w = *line.power_limit_w;
  if (line.exit_after_s) options.exit_after_s = *line.exit_after_s;
  dds::check_wire_id("advisor.feed.estimator_id / --feed-estimator",
                     options.rules.feed.estimator_id);
  return options;
}

}  // namespace grindid::advisor_service
