// What grindid-estimator runs with: the config file (estimator:, service:, dds:) with
// command-line overrides applied.
#pragma once

#include <CLI/CLI.hpp>
#include <optional>
#include <string>

#include "grindid/app/cli.hpp"
#include "grindid/estimation/estimator.hpp"

namespace grindid::estimator {

// Command-line values; unset ones leave the config's value.
struct CommandLine {
  app::CommonOptions common;
  std::optional<std::string> qos_file;
  std::optional<std::string> id;
  std::optional<std::string> algorithm;
  std::optional<std::string> source_id;
  bool exit_when_finished = false;
  bool skip_no_contact = false;
  std::optional<int> wait_readers;
  std::optional<double> wait_timeout_s;
  std::optional<std::string> checkpoint_dir;
  std::optional<double> checkpoint_period_s;
  std::optional<double> source_lost_grace_s;
  std::optional<std::size_t> estimate_batch;
};

void add_command_line(CLI::App& cli, CommandLine& line);

struct EstimatorOptions {
  int domain_id = 0;
  std::string qos_file;  // resolved (see grindid::dds::resolve_qos_file)
  std::string participant_profile;
  estimation::EstimatorConfig estimator;  // validated by make_estimator
  std::string source_id;                  // empty: follow the first source seen
  bool exit_when_finished = false;
  bool skip_no_contact = false;  // answer in_contact=false samples without feeding the core
  // Estimate readers (e.g. the logger) to wait for before answering samples, so a short stream
  // is not answered and gone before they discovered this estimator. Samples wait meanwhile.
  int wait_readers = 0;
  double wait_timeout_s = 10.0;
  // With exit_when_finished: how long the followed source may send nothing (it died without
  // FINISHED) before the estimator ends with kExitSourceLost (source_loss_watch.hpp).
  double source_lost_grace_s = 30.0;
  double status_period_s = 1.0;
  double progress_period_s = 5.0;
  double ack_timeout_s = 10.0;
  // After SIGTERM the final acknowledgement waits end at most this much later (see
  // dds::AckDeadline).
  double stop_ack_timeout_s = 0.5;
  // Checkpoints of the filter state (checkpoint_keeper.hpp): <checkpoint_dir>/<id>.checkpoint,
  // relative to the working directory; "" turns them off. Rewritten every checkpoint_period_s
  // while samples are answered and at the end.
  std::string checkpoint_dir = "checkpoints";
  double checkpoint_period_s = 1.0;
  // At most this many estimates per EstimateBatch_ (1..256). The estimates writer keeps
  // estimates_history estimates, in estimates_history / estimate_batch batches (rounded up):
  // its memory is bounded by the estimates, and a batch in real time holds one estimate, so a
  // small estimate_batch keeps a long history of a real-time stream (16: 30720 batches, 60 s
  // at 512 Hz) and a large one costs fewer writes at speed 0 (256: 16 times fewer, 1920
  // batches, 3.75 s of a real-time stream).
  std::size_t estimate_batch = 16;
  std::size_t estimates_history = 491520;
};

// The depth of the estimates writer's history, in batches.
std::size_t estimate_history_batches(const EstimatorOptions& options);

// Reads the config (when given) and applies the command line. Throws ConfigError naming
// file:line:key, or std::invalid_argument naming the bad estimator field.
EstimatorOptions load_options(const CommandLine& line);

}  // namespace grindid::estimator
