#include "grindid/advisor/advisor.hpp"

#include <algorithm>
#include <iterator>

namespace grindid::advisor {

Advisor::Advisor(AdvisorRules rules)
    : rules_(std::move(rules)),
      power_(rules_.power),
      drift_(rules_.drift),
      disagreement_(rules_.disagreement),
      fit_(rules_.fit),
      silence_(rules_.silence) {}

void Advisor::on_sample(const SampleInput& sample, Clock::time_point arrived) {
  auto& history = power_history_[sample.stream];
  if (history.from_seq.empty() || history.from_seq.rbegin()->second != sample.power_w) {
    history.from_seq[sample.seq] = sample.power_w;
  }
  history.last_seq = std::max(history.last_seq, sample.seq);
  power_.on_sample(sample, pending_);
  silence_.on_sample(sample, arrived);
}

void Advisor::on_estimate(const EstimateInput& input, Clock::time_point arrived) {
  silence_.on_estimate(input, arrived);
  auto& validity =
      validity_.try_emplace(std::pair(input.estimator_id, input.stream), rules_.validity)
          .first->second;
  const Validity v = validity.assess(input);
  if (const auto power = power_of(input.stream, input.seq)) {
    drift_.on_estimate(input, v, *power, pending_);
  }
  disagreement_.on_estimate(input, v, pending_);
  fit_.on_estimate(input, v, pending_);
}

std::optional<double> Advisor::power_of(const StreamKey& stream, std::uint64_t seq) const {
  const auto history = power_history_.find(stream);
  if (history == power_history_.end() || seq > history->second.last_seq) return std::nullopt;
  auto at = history->second.from_seq.upper_bound(seq);
  if (at == history->second.from_seq.begin()) return std::nullopt;
  return std::prev(at)->second;
}

std::vector<Advisory> Advisor::take() {
  std::vector<Advisory> out;
  out.swap(pending_);
  return out;
}

}  // namespace grindid::advisor
