// The command line of the latency listeners (grindid-feed-latency-bench,
// grindid-estimate-latency-bench): where to listen, for how long, and what warm-up to leave out.
#pragma once

#include <CLI/CLI.hpp>
#include <string>

namespace grindid::bench {

struct ListenerOptions {
  int domain = 0;
  std::string qos;
  double seconds = 10.0;
  double skip_s = 1.0;
};

inline void add_listener_options(CLI::App& cli, ListenerOptions& options) {
  cli.add_option("--domain", options.domain, "DDS domain id");
  cli.add_option("--qos", options.qos, "Fast DDS XML profiles (grindid's qos.xml)")->required();
  cli.add_option("--seconds", options.seconds, "how long to listen");
  cli.add_option("--skip-s", options.skip_s, "sample time to leave out at the start (warm-up)");
}

}  // namespace grindid::bench
