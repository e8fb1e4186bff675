#include "grindid/advisor/disagreement_check.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace grindid::advisor {
namespace {

// Estimates of two estimators refer to the same moment when their samples are this close
// (they answer the same samples; one may lag the other by a few).
constexpr double kSameMomentS = 0.05;

}  // namespace

void DisagreementCheck::on_estimate(const EstimateInput& input, const Validity& validity,
                                    std::vector<Advisory>& out) {
  if (!rule_.enabled) return;
  auto& stream = latest_[input.stream];
  auto& mine = stream[input.estimator_id];
  mine = Latest{input.stamp_s, input.estimate, validity.valid};
  if (!validity.valid) return;
  for (const auto& [other, latest] : stream) {
    if (other == input.estimator_id || !latest.valid ||
        std::abs(latest.stamp_s - input.stamp_s) > kSameMomentS) {
      continue;
    }
    const auto& a = input.estimate;
    const auto& b = latest.estimate;
    compare(input, other, "stiffness h", "stiffness", rule_.stiffness_floor, a.stiffness,
            a.stiffness_sd, b.stiffness, b.stiffness_sd, out);
    compare(input, other, "damping b", "damping", rule_.damping_floor, a.damping, a.damping_sd,
            b.damping, b.damping_sd, out);
  }
}

void DisagreementCheck::compare(const EstimateInput& input, const std::string& other,
                                const char* name, const char* parameter, double floor, double a,
                                double a_sd, double b, double b_sd, std::vector<Advisory>& out) {
  // One episode per unordered pair.
  const bool mine_first = input.estimator_id < other;
  auto& episode =
      episodes_[std::tuple(input.stream, mine_first ? input.estimator_id : other,
                           mine_first ? other : input.estimator_id, std::string(parameter))];
  const double difference = std::abs(a - b);
  const double scale = 0.5 * (std::abs(a) + std::abs(b));
  const bool beyond =
      difference > floor * scale && difference > rule_.sigmas * std::hypot(a_sd, b_sd);
  if (!beyond) episode.rearm();
  if (!episode.update(beyond, input.stamp_s, rule_.hold_s)) return;
  char message[256];
  std::snprintf(message, sizeof message,
                "%s: %s says %.5g, %s says %.5g (%.1f %% apart, %.1f combined sd)", name,
                input.estimator_id.c_str(), a, other.c_str(), b, 100.0 * difference / scale,
                difference / std::hypot(a_sd, b_sd));
  Advisory advisory =
      advisory_about(input.stream.first, input.stream.second, input.stamp_s, Severity::kWarning,
                     "estimators_disagree", message, input.estimator_id);
  advisory.value = a;
  advisory.reference = b;
  advisory.limit = std::max(floor * scale, rule_.sigmas * std::hypot(a_sd, b_sd));
  out.push_back(std::move(advisory));
}

}  // namespace grindid::advisor
