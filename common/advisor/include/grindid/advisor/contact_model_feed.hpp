// The model a force controller reads (rt/grindid/contact_model): per stream, the latest h, b, n
// and their sds from one estimator, with the sample it refers to and a validity flag
// (model_validity.hpp). The estimator is the configured one, or, when none is, the one whose
// force prediction fits best: the smallest innovation RMSE over the last window, switching only
// to one better by switch_margin. One model per estimate of the chosen estimator: the sample
// rate.
#pragma once

#include <map>
#include <optional>
#include <string>

#include "grindid/advisor/advisor_inputs.hpp"
#include "grindid/advisor/advisor_rules.hpp"
#include "grindid/advisor/innovation_window.hpp"
#include "grindid/advisor/model_validity.hpp"

namespace grindid::advisor {

struct ContactModel {
  StreamKey stream;
  std::uint64_t seq = 0;
  double stamp_s = 0.0;
  std::string estimator_id;
  double stiffness = 0.0;
  double damping = 0.0;
  double exponent = 1.0;
  double stiffness_sd = 0.0;
  double damping_sd = 0.0;
  double exponent_sd = 0.0;
  bool valid = false;
  std::string reason;  // empty when valid
};

class ContactModelFeed {
 public:
  ContactModelFeed(FeedRule feed, ValidityRule validity)
      : feed_(std::move(feed)), validity_(validity) {}

  // The model to publish for this estimate, when it comes from the stream's chosen estimator.
  std::optional<ContactModel> on_estimate(const EstimateInput& input);
  // The estimator feeding the stream (empty before its first estimate).
  std::string chosen(const StreamKey& stream) const;

 private:
  struct EstimatorState {
    ModelValidity validity;
    InnovationWindow window;
  };
  struct StreamState {
    std::string chosen;
    std::map<std::string, EstimatorState> estimators;
  };
  // Best mode: re-chooses when an estimator completes a window.
  void choose(StreamState& stream, const std::string& completed_by);

  FeedRule feed_;
  ValidityRule validity_;
  std::map<StreamKey, StreamState> streams_;
};

}  // namespace grindid::advisor
