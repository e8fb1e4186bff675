#include "grindid/advisor/contact_model_feed.hpp"

namespace grindid::advisor {

std::optional<ContactModel> ContactModelFeed::on_estimate(const EstimateInput& input) {
  if (!feed_.estimator_id.empty() && input.estimator_id != feed_.estimator_id) return std::nullopt;
  auto& stream = streams_[input.stream];
  auto found = stream.estimators.find(input.estimator_id);
  if (found == stream.estimators.end()) {
    found = stream.estimators
                .emplace(input.estimator_id,
                         EstimatorState{ModelValidity(validity_), InnovationWindow(feed_.window_s)})
                .first;
  }
  auto& estimator = found->second;
  const Validity validity = estimator.validity.assess(input);
  if (validity.onset) estimator.window.restart();
  if (estimator.window.add(input)) choose(stream, input.estimator_id);
  if (stream.chosen.empty()) stream.chosen = input.estimator_id;
  if (stream.chosen != input.estimator_id) return std::nullopt;

  const auto& e = input.estimate;
  ContactModel model;
  model.stream = input.stream;
  model.seq = input.seq;
  model.stamp_s = input.stamp_s;
  model.estimator_id = input.estimator_id;
  model.stiffness = e.stiffness;
  model.damping = e.damping;
  model.exponent = e.exponent;
  model.stiffness_sd = e.stiffness_sd;
  model.damping_sd = e.damping_sd;
  model.exponent_sd = e.exponent_sd;
  model.valid = validity.valid;
  model.reason = validity.reason;
  return model;
}

void ContactModelFeed::choose(StreamState& stream, const std::string& completed_by) {
  if (!feed_.estimator_id.empty()) return;
  const auto rmse_of = [&](const std::string& id) -> std::optional<double> {
    const auto it = stream.estimators.find(id);
    return it == stream.estimators.end() ? std::nullopt : it->second.window.last();
  };
  const auto candidate = rmse_of(completed_by);
  if (!candidate || stream.chosen == completed_by) return;
  const auto current = rmse_of(stream.chosen);
  if (!current || *candidate < (1.0 - feed_.switch_margin) * *current) stream.chosen = completed_by;
}

std::string ContactModelFeed::chosen(const StreamKey& stream) const {
  const auto it = streams_.find(stream);
  return it == streams_.end() ? std::string() : it->second.chosen;
}

}  // namespace grindid::advisor
