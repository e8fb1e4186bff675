// The launch file (YAML) of grindid-launch:
//
//   domain: 42                  # optional; --domain overrides; passed to every child as --domain N
//   stop_timeout_s: 5           # SIGTERM -> SIGKILL grace
//   finish_timeout_s: 60        # how long workers may take to finish after the sources ended
//   vars: {db: grindid.db}      # ${db} in executables/args; --set db=x.db overrides
//   processes:
//     - name: logger
//       executable: grindid-logger      # relative: next to grindid-launch, else PATH
//       args: [--db, "${db}"]
//       role: recorder                  # source | worker | service | recorder
//       start_delay_s: 0.5              # optional pause before starting this one
//       pass_domain: true               # optional; false for programs without --domain
//   after:                              # run one by one once everything ended well
//     - name: summary
//       executable: grindid-summary
//       args: [--db, "${db}"]
//
// Built-in variables: ${CONFIG_DIR} (the launch file's folder), ${BIN_DIR} (grindid-launch's).
#pragma once

#include <map>
#include <string>

#include "launch_spec.hpp"

namespace grindid::config {
class YamlDocument;
}

namespace grindid::launch {

// Throws config::ConfigError naming file, line and key (unknown keys and roles, duplicate names,
// no source, undefined ${variables}). overrides replace or add vars entries.
LaunchSpec parse_launch_spec(const config::YamlDocument& document, const std::string& bin_dir,
                             const std::map<std::string, std::string>& overrides = {});

}  // namespace grindid::launch
