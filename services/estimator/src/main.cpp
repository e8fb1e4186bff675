// grindid-estimator: one online contact-parameter estimator on the DDS sample stream.
#include <CLI/CLI.hpp>

#include "estimator_app.hpp"
#include "grindid/app/logging.hpp"
#include "grindid/app/main_guard.hpp"
#include "grindid/dds/log_bridge.hpp"

int main(int argc, char** argv) {
  return grindid::app::guarded_main("grindid-estimator", [&]() -> int {
    CLI::App cli{
        "Runs one estimator on rt/grindid/contact_samples and publishes an estimate for every "
        "sample on rt/grindid/estimates, with its status on rt/grindid/estimator_status."};
    grindid::estimator::CommandLine line;
    grindid::estimator::add_command_line(cli, line);
    CLI11_PARSE(cli, argc, argv);

    grindid::app::setup_logging("grindid-estimator", line.common.log_level);
    grindid::dds::FastDdsLogBridge fastdds_log;
    grindid::app::StopSignal signal;
    grindid::estimator::EstimatorApp app(grindid::estimator::load_options(line), signal);
    return app.run();
  });
}
