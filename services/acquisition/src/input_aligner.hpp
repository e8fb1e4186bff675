// Several live inputs onto one output clock. The rule:
//   - The primary input (the force sensor: netft when there is one, else the first input) sets
//     the clock: one output sample per accepted primary record, with its stream time, UTC time
//     and force.
//   - Every other (secondary) input contributes its latest record: penetration and velocity
//     (motion) and, when the primary has none, power.
//   - Its age is the primary record's arrival minus the secondary's arrival (one steady clock,
//     so inputs with unrelated clocks still compare). Older than max_staleness_s, or nothing yet:
//     the sample is stale (counted) and, by on_stale, either published force-only (motion NaN;
//     estimators reject it as non-finite, the logger stores NULL) or held back (not published).
//   - in_contact: the primary's own decision (a stream's in_contact column or contact rule; for
//     netft F > contact_min_force_n), and with a secondary's motion also x >
//     contact_min_penetration_m.
//   - Last guard before publication: a sample whose time or force is not finite, or whose time
//     does not increase, is never published (counted malformed / time_backwards).
#pragma once

#include <optional>
#include <vector>

#include "grindid/dds/conversions.hpp"
#include "live_input.hpp"
#include "sample_source.hpp"

namespace grindid::acquisition {

struct AlignerConfig {
  double max_staleness_s = 0.05;
  enum class OnStale { kPublishForceOnly, kHoldBack } on_stale = OnStale::kPublishForceOnly;
  double contact_min_penetration_m = 1.0e-6;
};

class InputAligner {
 public:
  InputAligner(AlignerConfig config, std::size_t secondary_count);

  void secondary(std::size_t index, const InputRecord& record);
  // The output sample for this primary record; nullopt when it is held back or refused.
  std::optional<SourceSample> primary(const InputRecord& record);

  const dds::SourceCounters& counters() const { return counters_; }

 private:
  AlignerConfig config_;
  std::vector<std::optional<InputRecord>> latest_;
  std::optional<double> last_time_s_;
  dds::SourceCounters counters_;  // stale, malformed, time_backwards
};

}  // namespace grindid::acquisition
