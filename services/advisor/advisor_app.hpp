// grindid-advisor: follows every stream's samples and estimates, publishes the controller's
// contact model (rt/grindid/contact_model) and the process advisories (rt/grindid/advisories),
// and logs each advisory. Application class with run/stop; the rules are common/advisor's.
#pragma once

#include <atomic>

#include "advisor_options.hpp"
#include "grindid/app/stop_signal.hpp"
#include "grindid/dds/messages.hpp"
#include "grindid/dds/typed_writer.hpp"

namespace grindid::advisor_service {

class AdvisorApp {
 public:
  AdvisorApp(AdvisorOptions options, const app::StopSignal& signal);
  // Runs until stopped (or exit_after_s); returns the exit code. Throws on a start-up failure.
  int run();
  void stop() { stopped_ = true; }

 private:
  bool stop_requested() const { return stopped_ || signal_.requested(); }
  // At the stop: waits up to stop_ack_timeout_s for every reader's acknowledgements, saying how
  // long once a second.
  void wait_for_advisories_acknowledged(dds::TypedWriter<dds::AdvisoryMsg>& advisories);

  AdvisorOptions options_;
  const app::StopSignal& signal_;
  std::atomic<bool> stopped_{false};
};

}  // namespace grindid::advisor_service
