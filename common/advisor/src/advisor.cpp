#include "grindid/advisor/advisor.hpp"

namespace grindid::advisor {

Advisor::Advisor(AdvisorRules rules)
    : rules_(std::move(rules)),
      power_(rules_.power),
      drift_(rules_.drift),
      disagreement_(rules_.disagreement),
      fit_(rules_.fit),
      silence_(rules_.silence) {}

void Advisor::on_sample(const SampleInput& sample, Clock::time_point arrived) {
  power_w_[sample.stream] = sample.power_w;
  power_.on_sample(sample, pending_);
  silence_.on_sample(sample, arrived);
}

void Advisor::on_estimate(const EstimateInput& input, Clock::time_point arrived) {
  silence_.on_estimate(input, arrived);
  auto& validity =
      validity_.try_emplace(std::pair(input.estimator_id, input.stream), rules_.validity)
          .first->second;
  const Validity v = validity.assess(input);
  const auto power = power_w_.find(input.stream);
  drift_.on_estimate(input, v, power == power_w_.end() ? 0.0 : power->second, pending_);
  disagreement_.on_estimate(input, v, pending_);
  fit_.on_estimate(input, v, pending_);
}

std::vector<Advisory> Advisor::take() {
  std::vector<Advisory> out;
  out.swap(pending_);
  return out;
}

}  // namespace grindid::advisor
