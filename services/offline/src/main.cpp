// grindid-offline: every configured estimator over a contact CSV, side by side; writes their
// estimates as CSV and prints the settled estimates per power level, like the paper's Table 2.
#include <spdlog/spdlog.h>

#include <iostream>

#include "grindid/app/cli.hpp"
#include "grindid/app/logging.hpp"
#include "grindid/app/main_guard.hpp"
#include "grindid/app/stop_signal.hpp"
#include "offline_config.hpp"
#include "offline_run.hpp"
#include "write_simulation.hpp"

namespace {

constexpr const char* kName = "grindid-offline";

constexpr const char* kDescription =
    "Runs every estimator of --config over --input (a contact CSV), writes their estimates to "
    "--output and prints, per contact segment (power level), each estimator's settled estimate "
    "(mean +- sd of the last 20 % of the segment) next to the truth when the file has it.\n"
    "With --write-sim FILE it instead writes a simulated grinding CSV (five power levels, "
    "Table 2 truth) that --input can read with configs/offline.yaml:\n"
    "  grindid-offline --write-sim sim.csv --exponent 1.5 --seed 3\n"
    "  grindid-offline --config configs/offline.yaml --input sim.csv --output estimates.csv";

}  // namespace

int main(int argc, char** argv) {
  return grindid::app::guarded_main(kName, [&]() -> int {
    CLI::App cli{kDescription, kName};
    grindid::app::CommonOptions common;
    grindid::app::add_common_options(cli, common, /*with_domain=*/false);

    std::string input;
    std::string output;
    std::optional<std::size_t> decimation;
    grindid::offline::SimulationRequest simulation;
    auto* input_option =
        cli.add_option("--input", input, "contact CSV to process")->check(CLI::ExistingFile);
    auto* output_option = cli.add_option("--output", output, "estimate CSV to write (optional)");
    auto* decimation_option =
        cli.add_option("--decimation", decimation,
                       "write every k-th sample's estimates (overrides output.decimation)");
    decimation_option->check(CLI::PositiveNumber);
    auto* write_sim = cli.add_option("--write-sim", simulation.output_path,
                                     "write a simulated contact CSV to this file and exit");
    auto* sim_config = cli.add_option("--sim-config", simulation.config_path,
                                      "YAML with a `simulation:` mapping (e.g. configs/sim.yaml)")
                           ->check(CLI::ExistingFile);
    auto* exponent = cli.add_option("--exponent", simulation.exponent, "simulated exponent n");
    auto* seed = cli.add_option("--seed", simulation.seed, "simulation seed");
    auto* contact = cli.add_option("--contact-s", simulation.contact_s,
                                   "simulated contact duration per power level, s");
    for (auto* option : {sim_config, exponent, seed, contact}) option->needs(write_sim);
    write_sim->excludes(input_option)->excludes(output_option)->excludes(decimation_option);
    CLI11_PARSE(cli, argc, argv);

    grindid::app::setup_logging(kName, common.log_level);
    if (!simulation.output_path.empty()) {
      grindid::offline::write_simulation(simulation);
      return 0;
    }
    if (common.config_file.empty() || input.empty()) {
      spdlog::error("--config and --input are required (or --write-sim); see --help");
      return 2;
    }

    auto config = grindid::offline::load_offline_config(common.config_file);
    if (decimation) config.decimation = *decimation;
    spdlog::info("{} estimators over {} (decimation {})", config.estimators.size(), input,
                 config.decimation);

    const grindid::app::StopSignal stop;
    const auto result = grindid::offline::run_offline(config, {input, output},
                                                      [&stop] { return stop.requested(); });
    std::cout << grindid::analysis::format_settled_table(result.table) << std::flush;
    if (result.interrupted) {
      spdlog::warn("interrupted by signal {}: results cover the rows read so far",
                   stop.signal_number());
      return 1;
    }
    return 0;
  });
}
