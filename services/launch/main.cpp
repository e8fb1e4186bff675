// grindid-launch: starts the processes a launch file names and ends them in order.
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <map>

#include "executable_path.hpp"
#include "grindid/app/cli.hpp"
#include "grindid/app/logging.hpp"
#include "grindid/app/main_guard.hpp"
#include "grindid/app/stop_signal.hpp"
#include "grindid/config/yaml_document.hpp"
#include "launch_file.hpp"
#include "launcher.hpp"

int main(int argc, char** argv) {
  CLI::App cli{
      "Starts the processes of a launch file (each output line prefixed with its name), ends "
      "the run when the sources end: waits for the workers, then stops the recorders with "
      "SIGTERM and runs the after: commands. Ctrl-C/SIGTERM stops everything (SIGKILL after "
      "stop_timeout_s). Exit 0 when every process succeeded."};
  grindid::app::CommonOptions common;
  grindid::app::add_common_options(cli, common);
  std::string launch_file;
  std::vector<std::string> assignments;
  std::string colour = "auto";
  cli.add_option("launch_file", launch_file, "launch YAML, e.g. configs/demo.yaml")
      ->check(CLI::ExistingFile);
  cli.add_option("--set", assignments, "NAME=VALUE: set a ${NAME} variable (repeatable)");
  cli.add_option("--color", colour, "colour the name prefixes: auto, always, never")
      ->check(CLI::IsMember({"auto", "always", "never"}))
      ->capture_default_str();
  CLI11_PARSE(cli, argc, argv);

  return grindid::app::guarded_main("grindid-launch", [&] {
    grindid::app::setup_logging("grindid-launch", common.log_level);
    // --config is the launch file too, so every executable reads its file the same way.
    if (launch_file.empty()) launch_file = common.config_file;
    if (launch_file.empty()) throw std::invalid_argument("no launch file (see --help)");
    std::map<std::string, std::string> overrides;
    for (const auto& assignment : assignments) {
      const auto equals = assignment.find('=');
      if (equals == std::string::npos || equals == 0) {
        throw std::invalid_argument("--set expects NAME=VALUE, got '" + assignment + "'");
      }
      overrides[assignment.substr(0, equals)] = assignment.substr(equals + 1);
    }
    grindid::launch::LauncherOptions options;
    options.bin_dir = grindid::launch::own_bin_dir();
    options.domain_id = common.domain_id;
    options.colour = colour == "always" || (colour == "auto" && isatty(STDOUT_FILENO));
    auto spec = grindid::launch::parse_launch_spec(grindid::config::YamlDocument::load(launch_file),
                                                   options.bin_dir, overrides);
    grindid::app::StopSignal stop_signal;
    grindid::launch::Launcher launcher(std::move(spec), options);
    return launcher.run(&stop_signal);
  });
}
