#include "grindid/advisor/fit_check.hpp"

#include <cstdio>

namespace grindid::advisor {

void FitCheck::on_estimate(const EstimateInput& input, const Validity& validity,
                           std::vector<Advisory>& out) {
  if (!rule_.enabled || !validity.in_contact) return;
  auto& track = tracks_.try_emplace(std::pair(input.estimator_id, input.stream), rule_.window_s)
                    .first->second;
  if (validity.onset) {
    track.window.restart();
    track.best = 0.0;
    track.warned = false;
  }
  const auto rmse = track.window.add(input);
  if (!rmse) return;
  if (track.best == 0.0 || *rmse < track.best) track.best = *rmse;
  const double limit = rule_.factor * track.best;
  if (!(*rmse > limit && *rmse > rule_.floor_n)) {
    track.warned = false;
    return;
  }
  if (track.warned) return;
  track.warned = true;
  char message[256];
  std::snprintf(message, sizeof message,
                "%s no longer fits the force: innovation RMSE %.3g N over %.1f s, %.1f times the "
                "best %.3g N of this contact",
                input.estimator_id.c_str(), *rmse, rule_.window_s, *rmse / track.best, track.best);
  Advisory a = advisory_about(input.stream.first, input.stream.second, input.stamp_s,
                              Severity::kWarning, "fit_degraded", message, input.estimator_id);
  a.value = *rmse;
  a.reference = track.best;
  a.limit = limit;
  out.push_back(std::move(a));
}

}  // namespace grindid::advisor
