// grindid-estimator: one estimator instance on the sample stream. Answers every sample received
// with an EstimateV2_ (flags say whether it was fused, skipped or rejected) and reports an
// EstimatorStatusV3_ ~1 Hz. Samples are processed on the run() thread, not in a middleware
// listener, because a KEEP_ALL estimate write may block until the estimate readers catch up.
#pragma once

#include <atomic>

#include "estimator_options.hpp"
#include "grindid/app/stop_signal.hpp"

namespace grindid::estimator {

class EstimatorApp {
 public:
  EstimatorApp(EstimatorOptions options, const app::StopSignal& signal);
  // Runs until stopped or, with exit_when_finished, until the stream is complete (0) or its
  // source was lost for the grace (kExitSourceLost); returns the exit code. Throws on a
  // start-up failure (QoS, DDS entities).
  int run();
  void stop() { stopped_ = true; }

 private:
  bool stop_requested() const { return stopped_ || signal_.requested(); }

  EstimatorOptions options_;
  const app::StopSignal& signal_;
  std::atomic<bool> stopped_{false};
};

}  // namespace grindid::estimator
