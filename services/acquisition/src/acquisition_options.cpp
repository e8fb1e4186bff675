#include "acquisition_options.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "grindid/config/input_mapping.hpp"
#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/simulation_entry.hpp"
#include "grindid/config/yaml_document.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/settings.hpp"

namespace grindid::acquisition {
namespace {

const char* const kSources = "sim, replay, netft, stream or live";
// Ten minutes at 512 Hz are ~300 k samples (tens of MB); more is a typo, not a plan.
constexpr double kMaxQueueSeconds = 600.0;

bool known_source(const std::string& source) {
  return source == "sim" || source == "replay" || is_live_source(source);
}

void read_service(const config::MappingReader& node, AcquisitionOptions& options) {
  options.source = node.optional<std::string>("source", options.source);
  if (!known_source(options.source)) {
    node.fail("source", "unknown source '" + options.source + "' (expected " + kSources + ")");
  }
  options.input_file = node.optional<std::string>("input_file", options.input_file);
  options.source_id = node.optional<std::string>("source_id", options.source_id);
  options.speed = node.optional<double>("speed", options.speed);
  if (options.speed < 0.0) node.fail("speed", "must be >= 0 (0: as fast as the readers allow)");
  options.wait_readers = node.optional_non_negative<int>("wait_readers", options.wait_readers);
  options.wait_timeout_s = node.optional_positive<double>("wait_timeout_s", options.wait_timeout_s);
  options.ack_timeout_s = node.optional_positive<double>("ack_timeout_s", options.ack_timeout_s);
  options.stop_ack_timeout_s =
      node.optional_positive<double>("stop_ack_timeout_s", options.stop_ack_timeout_s);
  options.history_s = node.optional_positive<double>("history_s", options.history_s);
  options.history_rate_hz =
      node.optional_non_negative<double>("history_rate_hz", options.history_rate_hz);
  options.queue_s = node.optional_positive<double>("queue_s", options.queue_s);
  if (!(options.queue_s <= kMaxQueueSeconds)) {
    node.fail("queue_s", "must be at most " + std::to_string(static_cast<int>(kMaxQueueSeconds)) +
                             " s (the queue is held in memory)");
  }
  options.ack_stall_timeout_s =
      node.optional_positive<double>("ack_stall_timeout_s", options.ack_stall_timeout_s);
  options.status_period_s =
      node.optional_positive<double>("status_period_s", options.status_period_s);
  options.progress_period_s =
      node.optional_positive<double>("progress_period_s", options.progress_period_s);
  node.reject_unknown_keys();
}

bool has_input(const LiveOptions& live, LiveInputSpec::Kind kind) {
  for (const auto& spec : live.inputs) {
    if (spec.kind == kind) return true;
  }
  return false;
}

// The command line's --netft-address / --listen / --input - set the first input of their kind,
// or add one (netft first: it is the force input and sets the clock).
void apply_live_command_line(const CommandLine& line, AcquisitionOptions& options) {
  auto& inputs = options.live.inputs;
  auto first_of = [&](LiveInputSpec::Kind kind) -> LiveInputSpec* {
    for (auto& spec : inputs) {
      if (spec.kind == kind) return &spec;
    }
    return nullptr;
  };
  if (line.netft_address) {
    if (auto* spec = first_of(LiveInputSpec::Kind::kNetft)) {
      spec->netft.address = *line.netft_address;
    } else {
      LiveInputSpec added;
      added.kind = LiveInputSpec::Kind::kNetft;
      added.netft.address = *line.netft_address;
      inputs.insert(inputs.begin(), added);
    }
  }
  std::optional<std::string> endpoint = line.listen;
  if (!endpoint && line.input_file && *line.input_file == "-") endpoint = "-";
  if (endpoint) {
    if (auto* spec = first_of(LiveInputSpec::Kind::kStream)) {
      spec->stream.endpoint = *endpoint;
    } else {
      LiveInputSpec added;
      added.kind = LiveInputSpec::Kind::kStream;
      added.stream.endpoint = *endpoint;
      inputs.push_back(added);
    }
  }
}

void check_live_inputs(const AcquisitionOptions& options) {
  const auto& live = options.live;
  if (options.source == "netft" && !has_input(live, LiveInputSpec::Kind::kNetft)) {
    throw std::invalid_argument(
        "--source netft needs --netft-address HOST[:PORT] (or a live.inputs entry of kind netft)");
  }
  if (options.source == "stream" && !has_input(live, LiveInputSpec::Kind::kStream)) {
    throw std::invalid_argument(
        "--source stream needs --input - or --listen tcp://HOST:PORT|udp://HOST:PORT (or a "
        "live.inputs entry of kind stream)");
  }
  if (options.source == "live" && live.inputs.empty()) {
    throw std::invalid_argument(
        "--source live needs live.inputs in the config (or --netft-address / --listen)");
  }
}

// Samples that many seconds of the stream are: at history_rate_hz (or the simulation's rate),
// times the speed above 1, at least 1.
std::size_t samples_in(double seconds, const AcquisitionOptions& options) {
  const double rate =
      options.history_rate_hz > 0.0 ? options.history_rate_hz : options.simulation.sample_rate_hz;
  const double samples = std::ceil(seconds * rate * std::max(1.0, options.speed));
  return static_cast<std::size_t>(std::max(1.0, samples));
}

}  // namespace

std::size_t history_samples(const AcquisitionOptions& options) {
  return samples_in(options.history_s, options);
}

std::size_t queue_samples(const AcquisitionOptions& options) {
  return samples_in(options.queue_s, options);
}

bool is_live_source(const std::string& source) {
  return source == "netft" || source == "stream" || source == "live";
}

void add_command_line(CLI::App& cli, CommandLine& line) {
  app::add_common_options(cli, line.common);
  app::add_qos_option(cli, line.qos_file);
  app::add_deployment_options(cli, line.common.deployment);
  cli.add_option("--source", line.source,
                 "sim, replay, netft (ATI Net F/T), stream (CSV lines) or live (live.inputs)")
      ->check(CLI::IsMember({"sim", "replay", "netft", "stream", "live"}));
  cli.add_option("--input", line.input_file,
                 "CSV file to replay, or - : CSV lines from standard input (--source stream); "
                 "columns per the config's input:")
      ->check(CLI::ExistingFile | CLI::IsMember({"-"}));
  cli.add_option("--netft-address", line.netft_address,
                 "Net F/T sensor HOST[:PORT] (port default 49152) for --source netft");
  cli.add_option("--listen", line.listen,
                 "tcp://HOST:PORT or udp://HOST:PORT: accept a CSV line feed (--source stream, or "
                 "the motion input next to --netft-address)");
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

std::string live_help_footer() {
  return R"(Live sources (a live source runs until Ctrl-C / SIGTERM, then publishes FINISHED):
  --source netft --netft-address HOST[:PORT]
      ATI Net F/T raw data transfer over UDP (port default 49152): asks the sensor to stream,
      publishes each in-order record's normal force (penetration and velocity NaN without a
      motion input), sends "stop" on exit. Config live.inputs[] kind: netft: counts_per_force,
      counts_per_torque (default 1000000), normal_axis (x y z -x -y -z, default z),
      force_offset_n (default 0: the force exactly as sent), clock (sensor|arrival).
  --source stream --input - | --listen tcp://HOST:PORT | --listen udp://HOST:PORT
      CSV lines (header first) with the input: column mapping, from standard input, one TCP
      peer at a time, or datagrams of whole lines. Port 0 picks a free port (logged).
  --netft-address ... --listen ...
      Both: force from the sensor, motion from the feed, on the sensor's clock; the feed's
      latest line is used while it is younger than live.max_staleness_s (default 0.05 s), else
      the sample is stale: published force-only (live.on_stale: force_only) or held back (hold).
  Bad input (wrong-size datagram, NaN, time going backwards, sequence gaps, duplicates, late
  datagrams, sensor status errors, silence, a vanished TCP peer) is counted in
  rt/grindid/source_status, logged at a limited rate, never published; live.on_bad_input,
  on_silence, on_disconnect choose skip/wait or stop. See configs/acquisition.yaml.)";
}

AcquisitionOptions load_options(const CommandLine& line) {
  AcquisitionOptions options;
  dds::DdsSettings dds_settings = dds::default_dds_settings();
  const std::string& file = line.common.config_file;
  if (!file.empty()) {
    const auto doc = config::YamlDocument::load(file);
    const config::MappingReader root(doc, doc.root(), "");
    dds_settings = dds::parse_dds_settings_of(root, file);
    if (root.has("service")) read_service(root.child("service"), options);
    if (root.has("simulation"))
      options.simulation = config::parse_simulation(root.child("simulation"));
    if (root.has("input")) options.input = config::parse_input_mapping(root.child("input"));
    if (root.has("live")) options.live = parse_live_options(root.child("live"));
    options.input_file = dds::resolve_config_path(file, options.input_file);
    root.reject_unknown_keys();
  }

  options.domain_id = app::resolve_domain(line.common, dds_settings.domain);
  options.qos_file = dds::resolve_qos_file(line.qos_file.value_or(""), dds_settings.qos_file);
  options.participant_profile = dds_settings.participant_profile;
  dds::use_deployment_of("acquisition", line.common.deployment, dds_settings);
  if (line.source) options.source = *line.source;
  if (line.input_file && *line.input_file != "-") options.input_file = *line.input_file;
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
  if (line.input_file && *line.input_file == "-" && !is_live_source(options.source)) {
    throw std::invalid_argument("--input - (standard input) needs --source stream");
  }
  apply_live_command_line(line, options);
  if (is_live_source(options.source)) check_live_inputs(options);
  return options;
}

}  // namespace grindid::acquisition
