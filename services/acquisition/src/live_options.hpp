// The `live:` node of the acquisition config: the inputs of a live source and how they are
// aligned and policed.
//   live:
//     inputs:
//       - kind: netft
//         address: 192.168.1.1           # HOST[:PORT], port default 49152
//         counts_per_force: 1000000      # the sensor's calibration (its web page lists them)
//         counts_per_torque: 1000000
//         normal_axis: z                 # x, y, z, -x, -y, -z: the contact normal
//         force_offset_n: 0              # a fixed tare subtracted; 0 publishes what was sent
//         clock: sensor                  # sensor: ft_sequence / ft_rate_hz; arrival: receive time
//         ft_rate_hz: 7000
//         contact_min_force_n: 0.5       # in_contact = F > this
//       - kind: stream
//         listen: tcp://0.0.0.0:5000     # or udp://HOST:PORT, or "-" for standard input
//     max_staleness_s: 0.05              # secondary inputs older than this make a sample stale
//     on_stale: force_only               # publish with motion NaN, or hold (not published)
//     on_bad_input: skip                 # or stop
//     silence_timeout_s: 1.0
//     on_silence: wait                   # or stop
//     on_disconnect: stop                # a TCP peer that goes away ends the stream, or wait
#pragma once

#include <vector>

#include "grindid/config/mapping_reader.hpp"
#include "input_aligner.hpp"
#include "live_input.hpp"
#include "netft_input.hpp"

namespace grindid::acquisition {

struct StreamEndpoint {
  std::string endpoint;  // "-", tcp://HOST:PORT, udp://HOST:PORT
};

struct LiveInputSpec {
  enum class Kind { kNetft, kStream } kind = Kind::kNetft;
  NetftConfig netft;
  StreamEndpoint stream;
};

struct LiveOptions {
  std::vector<LiveInputSpec> inputs;
  AlignerConfig aligner;
  InputPolicy policy;
};

// Throws ConfigError naming file:line:key.
LiveOptions parse_live_options(const config::MappingReader& node);

// "z" -> (2, +1), "-x" -> (0, -1); nullopt for anything else.
std::optional<std::pair<int, double>> parse_axis(const std::string& text);

}  // namespace grindid::acquisition
