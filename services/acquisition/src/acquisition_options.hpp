// What grindid-acquisition runs with: the config file (service:, dds:, simulation:, input:, live:)
// with command-line overrides applied.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>

#include "grindid/app/cli.hpp"
#include "grindid/config/input_mapping.hpp"
#include "grindid/sim/simulation_config.hpp"
#include "live_options.hpp"

namespace grindid::acquisition {

// Command-line values; unset ones leave the config's value.
struct CommandLine {
  app::CommonOptions common;
  std::optional<std::string> qos_file;
  std::optional<std::string> source;
  std::optional<std::string> input_file;
  std::optional<std::string> source_id;
  std::optional<std::uint64_t> seed;
  std::optional<double> speed;
  std::optional<int> wait_readers;
  std::optional<double> wait_timeout_s;
  std::optional<std::string> netft_address;
  std::optional<std::string> listen;
};

void add_command_line(CLI::App& cli, CommandLine& line);
// The end of --help: live sources, their config keys and the alignment rule in brief.
std::string live_help_footer();

struct AcquisitionOptions {
  int domain_id = 0;
  std::string qos_file;  // resolved (see grindid::dds::resolve_qos_file)
  std::string participant_profile;
  std::string source = "sim";  // sim, replay, or live: netft, stream, live (several inputs)
  std::string input_file;      // replay
  std::string source_id;       // empty: the source's default
  double speed = 1.0;          // 0: as fast as the readers allow
  int wait_readers = 0;        // matched sample readers to wait for before publishing
  double wait_timeout_s = 10.0;
  double ack_timeout_s = 10.0;  // for wait_for_acknowledgments at the end
  // After SIGTERM the final acknowledgement waits end at most this much later (with the
  // teardown, the process exits within 2 s whatever the readers do).
  double stop_ack_timeout_s = 0.5;
  // The samples writer keeps the last history_s seconds of the stream for readers that join late
  // or come back (a restarted logger), sized at history_rate_hz (0: the simulation's
  // sample_rate_hz; set it for a faster live source) times the speed when above 1.
  double history_s = 60.0;
  double history_rate_hz = 0.0;
  // Seconds of the stream (at the same rate) the queue between the source and the DDS writer
  // holds: a writer stall shorter than this loses nothing (configs/qos.xml: what held the writer
  // up, and for how long). Live and real-time paced sources drop (and count) what does not fit;
  // --speed 0 waits for room instead.
  double queue_s = 30.0;
  // --speed 0 only: the writer waits for every reader to acknowledge each half history of
  // samples (so none is overwritten before a slow reader has it), but at most this long; a
  // reader that stays silent longer no longer holds the source back (it sees a seq gap).
  double ack_stall_timeout_s = 10.0;
  double status_period_s = 1.0;
  double progress_period_s = 2.0;
  sim::SimulationConfig simulation;
  std::optional<config::InputMapping> input;  // replay and stream: the config's input: node
  LiveOptions live;                           // netft, stream, live
};

// Samples the writer's history holds (history_s at the stream's rate, at least 1).
std::size_t history_samples(const AcquisitionOptions& options);
// Samples the queue to the writer holds (queue_s at the stream's rate, at least 1).
std::size_t queue_samples(const AcquisitionOptions& options);

// netft, stream and live read live inputs (LiveSource).
bool is_live_source(const std::string& source);

// Reads the config (when given) and applies the command line. Throws ConfigError naming
// file:line:key, or std::invalid_argument for an inconsistent command line.
AcquisitionOptions load_options(const CommandLine& line);

}  // namespace grindid::acquisition
