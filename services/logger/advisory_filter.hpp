// What the logger refuses of rt/grindid/advisories: an advisory no advisor sends (a non-finite
// sample time, no code or source, a severity other than info, warning, alarm) would be a row the
// report cannot place or count. Each refusal is counted and logged now and then, never one line
// per row, so a hostile publisher can neither store such rows nor flood the log.
#pragma once

#include <cstdint>
#include <string>

#include "grindid/store/rows.hpp"

namespace grindid::logger {

// Why the row cannot be stored, or "" when it can.
std::string advisory_defect(const store::AdvisoryRow& row);

class AdvisoryFilter {
 public:
  // True when the row may be stored; otherwise counts it and logs the first few refusals, then
  // every 1000th.
  bool admit(const store::AdvisoryRow& row);
  std::uint64_t refused() const { return refused_; }

 private:
  std::uint64_t refused_ = 0;
};

}  // namespace grindid::logger
