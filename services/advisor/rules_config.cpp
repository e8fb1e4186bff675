#include "rules_config.hpp"

namespace grindid::advisor_service {
namespace {

using config::MappingReader;

void read(const MappingReader& n, advisor::ValidityRule& r) {
  r.settle_s = n.optional_non_negative<double>("settle_s", r.settle_s);
  r.max_stiffness_rel_sd =
      n.optional_positive<double>("max_stiffness_rel_sd", r.max_stiffness_rel_sd);
  r.max_damping_rel_sd = n.optional_positive<double>("max_damping_rel_sd", r.max_damping_rel_sd);
  n.reject_unknown_keys();
}

void read(const MappingReader& n, advisor::FeedRule& r) {
  r.estimator_id = n.optional<std::string>("estimator_id", r.estimator_id);
  r.window_s = n.optional_positive<double>("window_s", r.window_s);
  r.switch_margin = n.optional_non_negative<double>("switch_margin", r.switch_margin);
  if (!(r.switch_margin < 1.0)) n.fail("switch_margin", "must be below 1");
  n.reject_unknown_keys();
}

void read(const MappingReader& n, advisor::PowerRule& r) {
  r.enabled = n.optional<bool>("enabled", r.enabled);
  r.limit_w = n.optional_positive<double>("limit_w", r.limit_w);
  n.reject_unknown_keys();
}

void read(const MappingReader& n, advisor::DriftRule& r) {
  r.enabled = n.optional<bool>("enabled", r.enabled);
  r.reference_after_s = n.optional_non_negative<double>("reference_after_s", r.reference_after_s);
  r.stiffness_band = n.optional_positive<double>("stiffness_band", r.stiffness_band);
  r.damping_band = n.optional_positive<double>("damping_band", r.damping_band);
  r.sigmas = n.optional_non_negative<double>("sigmas", r.sigmas);
  r.hold_s = n.optional_non_negative<double>("hold_s", r.hold_s);
  n.reject_unknown_keys();
}

void read(const MappingReader& n, advisor::DisagreementRule& r) {
  r.enabled = n.optional<bool>("enabled", r.enabled);
  r.sigmas = n.optional_non_negative<double>("sigmas", r.sigmas);
  r.stiffness_floor = n.optional_non_negative<double>("stiffness_floor", r.stiffness_floor);
  r.damping_floor = n.optional_non_negative<double>("damping_floor", r.damping_floor);
  r.hold_s = n.optional_non_negative<double>("hold_s", r.hold_s);
  n.reject_unknown_keys();
}

void read(const MappingReader& n, advisor::FitRule& r) {
  r.enabled = n.optional<bool>("enabled", r.enabled);
  r.window_s = n.optional_positive<double>("window_s", r.window_s);
  r.factor = n.optional_positive<double>("factor", r.factor);
  if (!(r.factor > 1.0)) n.fail("factor", "must be above 1");
  r.floor_n = n.optional_non_negative<double>("floor_n", r.floor_n);
  n.reject_unknown_keys();
}

void read(const MappingReader& n, advisor::SilenceRule& r) {
  r.enabled = n.optional<bool>("enabled", r.enabled);
  r.silence_s = n.optional_positive<double>("silence_s", r.silence_s);
  r.status_timeout_s = n.optional_positive<double>("status_timeout_s", r.status_timeout_s);
  n.reject_unknown_keys();
}

template <class Rule>
void read_section(const MappingReader& node, const char* key, Rule& rule) {
  if (node.has(key)) read(node.child(key), rule);
}

}  // namespace

advisor::AdvisorRules parse_rules(const MappingReader& node) {
  advisor::AdvisorRules rules;
  read_section(node, "validity", rules.validity);
  read_section(node, "feed", rules.feed);
  read_section(node, "power", rules.power);
  read_section(node, "drift", rules.drift);
  read_section(node, "disagreement", rules.disagreement);
  read_section(node, "fit", rules.fit);
  read_section(node, "silence", rules.silence);
  node.reject_unknown_keys();
  return rules;
}

}  // namespace grindid::advisor_service
