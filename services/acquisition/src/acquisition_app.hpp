// grindid-acquisition: publishes one source's samples on rt/grindid/contact_samples, the truth of
// each simulated contact segment, and the source's status (~1 Hz, then FINISHED with the total).
// A live source that stopped on bad input (a stop policy) still publishes FINISHED; run() then
// returns 1.
#pragma once

#include <atomic>
#include <functional>
#include <memory>

#include "acquisition_options.hpp"
#include "grindid/app/stop_signal.hpp"
#include "sample_source.hpp"

namespace grindid::acquisition {

class AcquisitionApp {
 public:
  AcquisitionApp(AcquisitionOptions options, const app::StopSignal& signal);
  // Publishes the whole source, then the FINISHED status; returns the exit code. Throws on a
  // start-up failure (source, QoS, DDS entities, readers not matched in time).
  int run();
  // Ends run() early (it still publishes FINISHED with what was published).
  void stop() { stopped_ = true; }

 private:
  bool stop_requested() const { return stopped_ || signal_.requested(); }

  AcquisitionOptions options_;
  const app::StopSignal& signal_;
  std::atomic<bool> stopped_{false};
};

// The source named by options.source; live sources poll stop_requested while they wait.
std::unique_ptr<SampleSource> make_source(
    const AcquisitionOptions& options, std::function<bool()> stop_requested = [] { return false; });

}  // namespace grindid::acquisition
