// grindid-monitor's YAML config: the shared `dds:` node and a `monitor:` node.
//   monitor:
//     refresh_hz: 5          # live redraws per second
//     stale_after_s: 3       # silent this long -> "stale"
//     rate_window_s: 2       # rates over this window
//     estimate_depth: 8      # KEEP_LAST depth of the estimates reader
//     discovery_wait_s: 3    # --once: longest wait for the domain to show itself
//     advisories_active_s: 60   # an advisory is shown this long after it was published
//     advisories_per_source: 8  # the newest this many active advisories of a source
#pragma once

#include <string>

#include "grindid/dds/settings.hpp"
#include "grindid/monitor/monitor_model.hpp"

namespace grindid::monitor {

struct MonitorConfig {
  dds::DdsSettings dds = dds::default_dds_settings();
  double refresh_hz = 5.0;
  MonitorSettings model;
  int estimate_depth = 8;
  double discovery_wait_s = 3.0;
};

// Defaults for an empty path; ConfigError (file:line: key: ...) for bad or unknown keys.
MonitorConfig load_monitor_config(const std::string& path);

}  // namespace grindid::monitor
