#include "acquisition_options.hpp"

#include <stdexcept>

#include "grindid/config/input_mapping.hpp"
#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/simulation_entry.hpp"
#include "grindid/config/yaml_document.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/settings.hpp"

namespace grindid::acquisition {
namespace {

void read_service(const config::MappingReader& node, AcquisitionOptions& options) {
  options.source = node.optional<std::string>("source", options.source);
  if (options.source != "sim" && options.source != "replay") {
    node.fail("source", "unknown source '" + options.source + "' (expected sim or replay)");
  }
  options.input_file = node.optional<std::string>("input_file", options.input_file);
  options.source_id = node.optional<std::string>("source_id", options.source_id);
  options.speed = node.optional<double>("speed", options.speed);
  if (options.speed < 0.0) node.fail("speed", "must be >= 0 (0: as fast as the readers allow)");
  options.wait_readers = node.optional_non_negative<int>("wait_readers", options.wait_readers);
  options.wait_timeout_s = node.optional_positive<double>("wait_timeout_s", options.wait_timeout_s);
  options.ack_timeout_s = node.optional_positive<double>("ack_timeout_s", options.ack_timeout_s);
  options.status_period_s =
      node.optional_positive<double>("status_period_s", options.status_period_s);
  options.progress_period_s =
      node.optional_positive<double>("progress_period_s", options.progress_period_s);
  node.reject_unknown_keys();
}

}  // namespace

void add_command_line(CLI::App& cli, CommandLine& line) {
  app::add_common_options(cli, line.common);
  app::add_qos_option(cli, line.qos_file);
  app::add_deployment_options(cli, line.common.deployment);
  cli.add_option("--source", line.source, "sim or replay")->check(CLI::IsMember({"sim", "replay"}));
  cli.add_option("--input", line.input_file, "CSV file to replay (columns per the config's input:)")
      ->check(CLI::ExistingFile);
  cli.add_option("--source-id", line.source_id, "stream name (default sim-<seed> / replay-<stem>)");
  cli.add_option("--seed", line.seed, "simulation seed (overrides simulation.seed)");
  cli.add_option("--speed", line.speed, "1 real time, 2 twice as fast, 0 as fast as readers allow")
      ->check(CLI::NonNegativeNumber);
  cli.add_option("--wait-readers", line.wait_readers,
                 "wait for this many matched sample readers before publishing")
      ->check(CLI::NonNegativeNumber);
  cli.add_option("--wait-timeout", line.wait_timeout_s,
                 "seconds to wait for --wait-readers before giving up")
      ->check(CLI::PositiveNumber);
}

AcquisitionOptions load_options(const CommandLine& line) {
  AcquisitionOptions options;
  dds::DdsSettings dds_settings = dds::default_dds_settings();
  const std::string& file = line.common.config_file;
  if (!file.empty()) {
    const auto doc = config::YamlDocument::load(file);
    const config::MappingReader root(doc, doc.root(), "");
    dds_settings = dds::parse_dds_settings_of(root);
    dds_settings.qos_file = dds::resolve_config_path(file, dds_settings.qos_file);
    if (root.has("service")) read_service(root.child("service"), options);
    if (root.has("simulation"))
      options.simulation = config::parse_simulation(root.child("simulation"));
    if (root.has("input")) options.input = config::parse_input_mapping(root.child("input"));
    options.input_file = dds::resolve_config_path(file, options.input_file);
    root.reject_unknown_keys();
  }

  options.domain_id = app::resolve_domain(line.common, dds_settings.domain);
  options.qos_file = dds::resolve_qos_file(line.qos_file.value_or(""), dds_settings.qos_file);
  options.participant_profile = dds_settings.participant_profile;
  dds::use_deployment_of("acquisition", line.common.deployment, dds_settings);
  if (line.source) options.source = *line.source;
  if (line.input_file) options.input_file = *line.input_file;
  if (line.source_id) options.source_id = *line.source_id;
  if (line.seed) options.simulation.seed = *line.seed;
  if (line.speed) options.speed = *line.speed;
  if (line.wait_readers) options.wait_readers = *line.wait_readers;
  if (line.wait_timeout_s) options.wait_timeout_s = *line.wait_timeout_s;
  // Without an input: node the replay reads the simulator's own CSV columns.
  if (!options.input) options.input = config::simulator_input_mapping();
  if (options.source == "replay" && options.input_file.empty()) {
    throw std::invalid_argument("--source replay needs --input FILE.csv (or service.input_file)");
  }
  return options;
}

}  // namespace grindid::acquisition
