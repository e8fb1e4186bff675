#include "live_options.hpp"

namespace grindid::acquisition {
namespace {

template <class Choice>
Choice choose(const config::MappingReader& node, const std::string& key,
              const std::string& fallback,
              const std::vector<std::pair<std::string, Choice>>& choices) {
  const auto value = node.optional<std::string>(key, fallback);
  std::string names;
  for (const auto& [name, choice] : choices) {
    if (name == value) return choice;
    names += (names.empty() ? "" : ", ") + name;
  }
  node.fail(key, "unknown value '" + value + "' (expected " + names + ")");
}

NetftConfig parse_netft(const config::MappingReader& node) {
  NetftConfig c;
  c.address = node.required<std::string>("address");
  c.counts_per_force = node.optional_positive<double>("counts_per_force", c.counts_per_force);
  c.counts_per_torque = node.optional_positive<double>("counts_per_torque", c.counts_per_torque);
  const auto axis = node.optional<std::string>("normal_axis", "z");
  const auto parsed = parse_axis(axis);
  if (!parsed)
    node.fail("normal_axis", "unknown axis '" + axis + "' (expected x, y, z, -x, -y or -z)");
  c.normal_axis = parsed->first;
  c.normal_sign = parsed->second;
  c.force_offset_n = node.optional<double>("force_offset_n", c.force_offset_n);
  c.clock = choose<NetftConfig::Clock>(
      node, "clock", "sensor",
      {{"sensor", NetftConfig::Clock::kSensor}, {"arrival", NetftConfig::Clock::kArrival}});
  c.ft_rate_hz = node.optional_positive<double>("ft_rate_hz", c.ft_rate_hz);
  c.contact_min_force_n = node.optional<double>("contact_min_force_n", c.contact_min_force_n);
  return c;
}

}  // namespace

std::optional<std::pair<int, double>> parse_axis(const std::string& text) {
  std::string name = text;
  double sign = 1.0;
  if (!name.empty() && (name[0] == '-' || name[0] == '+')) {
    sign = name[0] == '-' ? -1.0 : 1.0;
    name = name.substr(1);
  }
  if (name == "x") return std::make_pair(0, sign);
  if (name == "y") return std::make_pair(1, sign);
  if (name == "z") return std::make_pair(2, sign);
  return std::nullopt;
}

LiveOptions parse_live_options(const config::MappingReader& node) {
  LiveOptions o;
  if (node.has("inputs")) {
    for (const auto& entry : node.sequence("inputs")) {
      LiveInputSpec spec;
      spec.kind = choose<LiveInputSpec::Kind>(
          entry, "kind", "",
          {{"netft", LiveInputSpec::Kind::kNetft}, {"stream", LiveInputSpec::Kind::kStream}});
      if (spec.kind == LiveInputSpec::Kind::kNetft) {
        spec.netft = parse_netft(entry);
      } else {
        spec.stream.endpoint = entry.required<std::string>("listen");
      }
      o.inputs.push_back(spec);
    }
  }
  o.aligner.max_staleness_s =
      node.optional_positive<double>("max_staleness_s", o.aligner.max_staleness_s);
  o.aligner.on_stale =
      choose<AlignerConfig::OnStale>(node, "on_stale", "force_only",
                                     {{"force_only", AlignerConfig::OnStale::kPublishForceOnly},
                                      {"hold", AlignerConfig::OnStale::kHoldBack}});
  o.policy.stop_on_bad_input =
      choose<bool>(node, "on_bad_input", "skip", {{"skip", false}, {"stop", true}});
  o.policy.silence_timeout_s =
      node.optional_positive<double>("silence_timeout_s", o.policy.silence_timeout_s);
  o.policy.stop_on_silence =
      choose<bool>(node, "on_silence", "wait", {{"wait", false}, {"stop", true}});
  o.policy.stop_on_disconnect =
      choose<bool>(node, "on_disconnect", "stop", {{"stop", true}, {"wait", false}});
  return o;
}

}  // namespace grindid::acquisition
