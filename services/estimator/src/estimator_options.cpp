#include "estimator_options.hpp"

#include "grindid/config/estimator_entry.hpp"
#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/yaml_document.hpp"
#include "grindid/dds/batches.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/settings.hpp"
#include "grindid/dds/wire_ids.hpp"
#include "grindid/estimation/estimator.hpp"

namespace grindid::estimator {
namespace {

void read_service(const config::MappingReader& node, EstimatorOptions& options) {
  options.source_id = node.optional<std::string>("source_id", options.source_id);
  options.exit_when_finished =
      node.optional<bool>("exit_when_finished", options.exit_when_finished);
  options.skip_no_contact = node.optional<bool>("skip_no_contact", options.skip_no_contact);
  options.status_period_s =
      node.optional_positive<double>("status_period_s", options.status_period_s);
  options.progress_period_s =
      node.optional_positive<double>("progress_period_s", options.progress_period_s);
  options.ack_timeout_s = node.optional_positive<double>("ack_timeout_s", options.ack_timeout_s);
  options.stop_ack_timeout_s =
      node.optional_positive<double>("stop_ack_timeout_s", options.stop_ack_timeout_s);
  options.wait_readers = node.optional_non_negative<int>("wait_readers", options.wait_readers);
  options.wait_timeout_s = node.optional_positive<double>("wait_timeout_s", options.wait_timeout_s);
  options.checkpoint_dir = node.optional<std::string>("checkpoint_dir", options.checkpoint_dir);
  options.checkpoint_period_s =
      node.optional_positive<double>("checkpoint_period_s", options.checkpoint_period_s);
  options.source_lost_grace_s =
      node.optional_positive<double>("source_lost_grace_s", options.source_lost_grace_s);
  options.estimate_batch =
      node.optional_positive<std::size_t>("estimate_batch", options.estimate_batch);
  if (options.estimate_batch > dds::kMaxBatchPoints) {
    node.fail("estimate_batch", "at most " + std::to_string(dds::kMaxBatchPoints) +
                                    " (what an EstimateBatch_ holds)");
  }
  options.estimates_history =
      node.optional_positive<std::size_t>("estimates_history", options.estimates_history);
  node.reject_unknown_keys();
}

}  // namespace

void add_command_line(CLI::App& cli, CommandLine& line) {
  app::add_common_options(cli, line.common);
  app::add_qos_option(cli, line.qos_file);
  app::add_deployment_options(cli, line.common.deployment);
  cli.add_option("--id", line.id, "estimator instance name (default: the algorithm)");
  std::string algorithms;
  for (const auto& name : estimation::known_algorithms()) {
    algorithms += (algorithms.empty() ? "" : ", ") + name;
  }
  cli.add_option("--algorithm", line.algorithm, algorithms + " (overrides the config)");
  cli.add_option("--source-id", line.source_id,
                 "follow only this source (default: the first seen)");
  cli.add_flag("--exit-when-finished", line.exit_when_finished,
               "exit (code 0) once the source FINISHED and every sample was answered; if the "
               "source vanishes without FINISHED, exit with code 3 after --source-lost-grace-s");
  cli.add_option("--source-lost-grace-s", line.source_lost_grace_s,
                 "with --exit-when-finished: seconds the followed source may send nothing (no "
                 "sample, no status) and be unmatched before the estimator gives up on it "
                 "(default 30, at least the 2.5 s after which a source counts as lost)")
      ->check(CLI::PositiveNumber);
  cli.add_flag("--skip-no-contact", line.skip_no_contact,
               "answer samples with in_contact false as skipped without feeding the estimator");
  cli.add_option("--wait-readers", line.wait_readers,
                 "wait for this many matched estimate readers before answering samples")
      ->check(CLI::NonNegativeNumber);
  cli.add_option("--wait-timeout", line.wait_timeout_s,
                 "seconds to wait for --wait-readers before giving up")
      ->check(CLI::PositiveNumber);
  cli.add_option("--checkpoint-dir", line.checkpoint_dir,
                 "folder of the filter-state checkpoints (<id>.checkpoint; default: checkpoints "
                 "in the working directory, \"\" turns them off); a restart with the same --id "
                 "resumes from it on the same stream");
  cli.add_option("--estimate-batch", line.estimate_batch,
                 "at most this many estimates per EstimateBatch_, 1-256 (default 16; the "
                 "history keeps service.estimates_history estimates either way, so a larger "
                 "batch keeps fewer batches: see configs/estimator.yaml)")
      ->check(CLI::Range(std::size_t{1}, dds::kMaxBatchPoints));
  cli.add_option("--checkpoint-period", line.checkpoint_period_s,
                 "seconds between checkpoints while samples are answered (default 1)")
      ->check(CLI::PositiveNumber);
}

EstimatorOptions load_options(const CommandLine& line) {
  EstimatorOptions options;
  options.estimator.algorithm = "ukf";
  dds::DdsSettings dds_settings = dds::default_dds_settings();
  const std::string& file = line.common.config_file;
  if (!file.empty()) {
    const auto doc = config::YamlDocument::load(file);
    const config::MappingReader root(doc, doc.root(), "");
    dds_settings = dds::parse_dds_settings_of(root, file);
    if (root.has("estimator")) options.estimator = config::parse_estimator(root.child("estimator"));
    if (root.has("service")) read_service(root.child("service"), options);
    root.reject_unknown_keys();
  }

  options.domain_id = app::resolve_domain(line.common, dds_settings.domain);
  options.qos_file = dds::resolve_qos_file(line.qos_file.value_or(""), dds_settings.qos_file);
  options.participant_profile = dds_settings.participant_profile;
  dds::use_deployment_of("estimator", line.common.deployment, dds_settings);
  if (line.algorithm) options.estimator.algorithm = *line.algorithm;
  if (line.id) options.estimator.id = *line.id;
  if (options.estimator.id.empty()) options.estimator.id = options.estimator.algorithm;
  if (line.source_id) options.source_id = *line.source_id;
  if (line.exit_when_finished) options.exit_when_finished = true;
  if (line.skip_no_contact) options.skip_no_contact = true;
  if (line.wait_readers) options.wait_readers = *line.wait_readers;
  if (line.wait_timeout_s) options.wait_timeout_s = *line.wait_timeout_s;
  if (line.checkpoint_dir) options.checkpoint_dir = *line.checkpoint_dir;
  if (line.checkpoint_period_s) options.checkpoint_period_s = *line.checkpoint_period_s;
  if (line.source_lost_grace_s) options.source_lost_grace_s = *line.source_lost_grace_s;
  if (line.estimate_batch) options.estimate_batch = *line.estimate_batch;
  // Validates the (possibly overridden) algorithm and tuning before any DDS entity exists.
  estimation::make_estimator(options.estimator);
  dds::check_wire_id("estimator.id / --id", options.estimator.id);
  dds::check_wire_id("service.source_id / --source-id", options.source_id);
  return options;
}

std::size_t estimate_history_batches(const EstimatorOptions& options) {
  const auto batch = std::max<std::size_t>(options.estimate_batch, 1);
  return std::max<std::size_t>((options.estimates_history + batch - 1) / batch, 1);
}

}  // namespace grindid::estimator
