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
    "(mean +- sd of the last 5 % of the segment, before its lift-off) next to the truth when the "
    "file has it.\n"
    "With --write-sim FILE it instead writes a simulated grinding CSV (five power levels, "
    "Table 2 truth) that --input can read with configs/offline.yaml:\n"
    "  grindid-offline --write-sim sim.csv --exponent 1.5 --seed 3\n"
    "  grindid-offline --config configs/offline.yaml --input sim.csv --output estimates.csv\n"
    "--raw writes the raw sensor channels a rig records instead of (x, x-dot, F): 3-axis "
    "acceleration in g (ax_g, ay_g, az_g), a depth gauge in um with a first-order lag "
    "(gauge_um), 3-axis dynamometer forces in N with slowly drifting offsets (Fx_N, Fy_N, Fz_N), "
    "at --rate Hz; the contact normal is z. configs/offline-rig.yaml maps such a file "
    "(fusion of acceleration and gauge, automatic force tare).\n"
    "--flexible makes the motion come from one dynamics: the tool tip as the robot's lightly "
    "damped mode (mass-spring, robot_mode_hz) in series with the Hunt-Crossley contact, "
    "excited by process forces, instead of a prescribed penetration:\n"
    "  grindid-offline --write-sim rig.csv --raw --flexible --lead-in 4 --rate 2048\n"
    "  grindid-offline --config configs/offline-rig.yaml --input rig.csv";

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
    auto* raw = cli.add_flag("--raw", simulation.raw,
                             "write raw sensor channels (acceleration g, gauge um, forces N with "
                             "drifting offsets) instead of x, x-dot, F");
    auto* flexible = cli.add_flag("--flexible", simulation.flexible,
                                  "flexible-manipulator dynamics (robot mode in series with the "
                                  "contact) instead of a prescribed penetration");
    auto* rate = cli.add_option("--rate", simulation.sample_rate_hz,
                                "simulated sensor sample rate, Hz (default 512)")
                     ->check(CLI::PositiveNumber);
    auto* lead_in = cli.add_option("--lead-in", simulation.lead_in_s,
                                   "free air before the first pass, s (default 0; a rig "
                                   "recording starts with a few seconds of it)")
                        ->check(CLI::NonNegativeNumber);
    for (auto* option : {sim_config, exponent, seed, contact, raw, flexible, rate, lead_in}) {
      option->needs(write_sim);
    }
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
