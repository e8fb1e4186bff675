// grindid-advisor: the controller's contact model and the process advisories.
#include <CLI/CLI.hpp>

#include "advisor_app.hpp"
#include "grindid/app/logging.hpp"
#include "grindid/app/main_guard.hpp"
#include "grindid/dds/log_bridge.hpp"

int main(int argc, char** argv) {
  return grindid::app::guarded_main("grindid-advisor", [&]() -> int {
    CLI::App cli{
        "Follows rt/grindid/contact_samples and rt/grindid/estimates; publishes the contact model "
        "for force controllers on rt/grindid/contact_model (latest h, b, n with their sds, the "
        "estimator and a validity flag, at the sample rate) and process advisories on "
        "rt/grindid/advisories (power above the limit, stiffness or damping drift, estimators "
        "disagreeing, the model no longer fitting, a silent source or estimator). Rules and "
        "thresholds: configs/advisor.yaml."};
    grindid::advisor_service::CommandLine line;
    grindid::advisor_service::add_command_line(cli, line);
    CLI11_PARSE(cli, argc, argv);

    grindid::app::setup_logging("grindid-advisor", line.common.log_level);
    grindid::dds::FastDdsLogBridge fastdds_log;
    grindid::app::StopSignal signal;
    grindid::advisor_service::AdvisorApp app(grindid::advisor_service::load_options(line), signal);
    return app.run();
  });
}
