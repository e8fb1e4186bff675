// grindid-acquisition: publishes a simulated, replayed or live contact stream over DDS.
#include <CLI/CLI.hpp>

#include "acquisition_app.hpp"
#include "grindid/app/logging.hpp"
#include "grindid/app/main_guard.hpp"
#include "grindid/dds/log_bridge.hpp"

int main(int argc, char** argv) {
  return grindid::app::guarded_main("grindid-acquisition", [&]() -> int {
    CLI::App cli{
        "Publishes contact samples (simulated, replayed from CSV, or live from an ATI Net F/T "
        "sensor and/or a CSV line feed) on rt/grindid/contact_samples, with the source status "
        "(including bad-input counters) and the simulated truth."};
    grindid::acquisition::CommandLine line;
    grindid::acquisition::add_command_line(cli, line);
    cli.footer(grindid::acquisition::live_help_footer());
    CLI11_PARSE(cli, argc, argv);

    grindid::app::setup_logging("grindid-acquisition", line.common.log_level);
    grindid::dds::FastDdsLogBridge fastdds_log;
    grindid::app::StopSignal signal;
    grindid::acquisition::AcquisitionApp app(grindid::acquisition::load_options(line), signal);
    return app.run();
  });
}
