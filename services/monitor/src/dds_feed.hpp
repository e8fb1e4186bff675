// The monitor's only DDS part: readers on the estimates, estimator status and source status
// topics, and a best-effort one on the samples (to see a source fall silent), feeding
// MonitorModel from the middleware's listener threads.
#pragma once

#include <memory>
#include <string>

#include "grindid/dds/participant.hpp"
#include "grindid/monitor/monitor_model.hpp"

namespace grindid::monitor {

struct FeedOptions {
  // Reader history for estimates: the monitor only shows the latest, so a small KEEP_LAST
  // depth suffices (the seq numbers still give the true rate when some are overwritten).
  int estimate_depth = 8;
};

class DdsFeed {
 public:
  // Creates the readers from the qos.xml reader profiles (loaded beforehand). Throws DdsError.
  DdsFeed(dds::Participant& participant, MonitorModel& model, const FeedOptions& options = {});
  ~DdsFeed();
  DdsFeed(const DdsFeed&) = delete;
  DdsFeed& operator=(const DdsFeed&) = delete;

  // Writers currently matched on the estimates topic (for discovery waits).
  std::size_t matched_estimate_writers() const;

 private:
  class Readers;
  std::unique_ptr<Readers> readers_;
};

}  // namespace grindid::monitor
