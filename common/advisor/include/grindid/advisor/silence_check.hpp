// SilenceRule (advisor_rules.hpp): a source that stopped publishing without FINISHED, or an
// estimator that stopped answering a source that still publishes, for silence_s of wall time.
// Once per silence; heard again, it may warn again.
#pragma once

#include <chrono>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "grindid/advisor/advisor_inputs.hpp"
#include "grindid/advisor/advisor_rules.hpp"
#include "grindid/advisor/advisory.hpp"

namespace grindid::advisor {

class SilenceCheck {
 public:
  using Clock = std::chrono::steady_clock;

  explicit SilenceCheck(SilenceRule rule) : rule_(rule) {}

  void on_sample(const SampleInput& sample, Clock::time_point arrived);
  void on_estimate(const EstimateInput& input, Clock::time_point arrived);
  // The stream ended cleanly: its silence is no fault.
  void on_finished(const StreamKey& stream);
  void check(Clock::time_point now, std::vector<Advisory>& out);

 private:
  struct Heard {
    Clock::time_point at;
    double stamp_s = 0.0;
    bool warned = false;
  };
  struct Source : Heard {
    bool finished = false;
  };

  bool quiet(const Heard& heard, Clock::time_point now) const;

  SilenceRule rule_;
  std::map<StreamKey, Source> sources_;
  std::map<std::pair<std::string, StreamKey>, Heard> estimators_;
};

}  // namespace grindid::advisor
