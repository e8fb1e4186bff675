// SilenceRule (advisor_rules.hpp): a source that stopped publishing without FINISHED (and whose
// acquisition no longer vouches for it by its status, or whose status counts a stalled input),
// or an estimator that stopped answering a source that still publishes, for silence_s of wall
// time. Once per silence; heard again (a sample, an estimate), it may warn again.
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
  // FINISHED: the stream ended cleanly, its silence is no fault. RUNNING: the acquisition lives
  // (see SilenceRule for when that vouches for a source without samples).
  void on_status(const SourceStatusInput& status, Clock::time_point arrived);
  void check(Clock::time_point now, std::vector<Advisory>& out);

 private:
  struct Heard {
    Clock::time_point at;
    double stamp_s = 0.0;
    bool warned = false;
  };
  struct Source : Heard {
    bool sampled = false;  // only a source that sent samples can fall silent
    bool finished = false;
    bool status_heard = false;
    Clock::time_point status_at;
    std::uint64_t silences = 0;           // as its latest status counted
    std::uint64_t silences_sampling = 0;  // ... the latest status when a sample came
  };

  bool quiet(const Heard& heard, Clock::time_point now) const;
  // Its RUNNING status, recent and counting no input silence since its samples stopped.
  bool vouched_for_by_status(const Source& source, Clock::time_point now) const;

  SilenceRule rule_;
  std::map<StreamKey, Source> sources_;
  std::map<std::pair<std::string, StreamKey>, Heard> estimators_;
};

}  // namespace grindid::advisor
