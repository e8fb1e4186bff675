#include "grindid/advisor/power_check.hpp"

#include <cmath>
#include <string>

namespace grindid::advisor {

void PowerCheck::on_sample(const SampleInput& sample, std::vector<Advisory>& out) {
  if (!rule_.enabled || !sample.in_contact || !(sample.power_w > rule_.limit_w)) return;
  const auto [it, first] = warned_power_.emplace(sample.stream, sample.power_w);
  if (!first && it->second == sample.power_w) return;  // this level was warned about
  it->second = sample.power_w;
  Advisory a = advisory_about(sample.stream.first, sample.stream.second, sample.stamp_s,
                              Severity::kWarning, "power_above_limit",
                              "grinding at " + std::to_string(std::lround(sample.power_w)) +
                                  " W, above the " + std::to_string(std::lround(rule_.limit_w)) +
                                  " W limit: the contact force may damage the surface (burning)");
  a.value = sample.power_w;
  a.limit = rule_.limit_w;
  out.push_back(std::move(a));
}

}  // namespace grindid::advisor
