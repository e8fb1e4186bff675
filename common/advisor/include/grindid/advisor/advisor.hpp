// The process advisor: every rule of advisor_rules.hpp on the samples and estimates of every
// stream. Feed it what arrives; take the advisories it raised. Sample-time rules (power, drift,
// disagreement, fit) decide on the data alone, so a replay at any speed gives the same
// advisories; the silence rule runs on the wall clock passed to check().
#pragma once

#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "grindid/advisor/advisor_inputs.hpp"
#include "grindid/advisor/advisor_rules.hpp"
#include "grindid/advisor/advisory.hpp"
#include "grindid/advisor/disagreement_check.hpp"
#include "grindid/advisor/drift_check.hpp"
#include "grindid/advisor/fit_check.hpp"
#include "grindid/advisor/model_validity.hpp"
#include "grindid/advisor/power_check.hpp"
#include "grindid/advisor/silence_check.hpp"

namespace grindid::advisor {

class Advisor {
 public:
  using Clock = SilenceCheck::Clock;

  explicit Advisor(AdvisorRules rules);

  void on_sample(const SampleInput& sample, Clock::time_point arrived = Clock::now());
  void on_estimate(const EstimateInput& input, Clock::time_point arrived = Clock::now());
  void on_source_status(const SourceStatusInput& status, Clock::time_point arrived = Clock::now()) {
    silence_.on_status(status, arrived);
  }
  // The wall-clock rules.
  void check(Clock::time_point now = Clock::now()) { silence_.check(now, pending_); }

  // The advisories raised since the last call, in the order raised.
  std::vector<Advisory> take();

  const AdvisorRules& rules() const { return rules_; }

 private:
  AdvisorRules rules_;
  PowerCheck power_;
  DriftCheck drift_;
  DisagreementCheck disagreement_;
  FitCheck fit_;
  SilenceCheck silence_;
  std::map<std::pair<std::string, StreamKey>, ModelValidity> validity_;
  // The power set point of each stream by sample: where it changed, and the last seq seen. The
  // estimates of a sample may arrive before or after it (two topics), so an estimate takes the
  // power of its own sample, and none while that sample has not been seen.
  struct PowerHistory {
    std::map<std::uint64_t, double> from_seq;  // first seq of each set point
    std::uint64_t last_seq = 0;
  };
  std::optional<double> power_of(const StreamKey& stream, std::uint64_t seq) const;
  std::map<StreamKey, PowerHistory> power_history_;
  std::vector<Advisory> pending_;
};

}  // namespace grindid::advisor
