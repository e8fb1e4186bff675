#include <string>

#include "grindid/estimation/estimator.hpp"

namespace grindid::estimation {

std::string describe_flags(std::uint32_t flags) {
  static const struct {
    std::uint32_t bit;
    const char* name;
  } kNames[] = {
      {kUpdated, "updated"},
      {kSkippedNoContact, "skipped_no_contact"},
      {kRejectedGate, "rejected_gate"},
      {kRejectedNonFinite, "rejected_non_finite"},
      {kCovarianceRepaired, "covariance_repaired"},
      {kReopened, "reopened"},
      {kDownweighted, "downweighted"},
      {kSaturated, "saturated"},
      {kNisHigh, "nis_high"},
      {kCorrelated, "correlated"},
      {kResumed, "resumed"},
  };
  std::string text;
  std::uint32_t known = 0;
  for (const auto& entry : kNames) {
    known |= entry.bit;
    if (flags & entry.bit) text += (text.empty() ? "" : "|") + std::string(entry.name);
  }
  if (flags & ~known) {
    text += (text.empty() ? "" : "|") + std::string("unknown_0x");
    static const char* kHex = "0123456789abcdef";
    std::string hex;
    for (std::uint32_t rest = flags & ~known; rest != 0; rest >>= 4)
      hex.insert(0, 1, kHex[rest & 15]);
    text += hex;
  }
  return text.empty() ? "none" : text;
}

}  // namespace grindid::estimation
