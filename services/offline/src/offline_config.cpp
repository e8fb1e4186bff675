#include "offline_config.hpp"

#include "grindid/config/estimator_entry.hpp"
#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/yaml_document.hpp"

namespace grindid::offline {

OfflineConfig load_offline_config(const std::string& path) {
  return parse_offline_config(config::YamlDocument::load(path));
}

OfflineConfig parse_offline_config(const config::YamlDocument& doc) {
  const config::MappingReader root(doc, doc.root(), "");
  OfflineConfig c;
  const config::MappingReader input = root.child("input");
  c.input = config::parse_input_mapping(input);
  // The estimators need both sides of F = h x^n + b x^n x-dot.
  const auto channels = config::preprocess_config(c.input).channels;
  if (!channels.force) input.child("columns").fail_here("grindid-offline needs a force role");
  if (preprocess::select_motion_path(config::preprocess_config(c.input)) ==
      preprocess::MotionPath::kNone) {
    input.child("columns").fail_here(
        "grindid-offline needs a motion role (penetration, displacement or acceleration)");
  }
  c.estimators = config::parse_estimators(root, "estimators");

  if (const auto output = root.optional_child("output")) {
    const auto decimation = output->optional<std::uint64_t>("decimation", 1);
    if (decimation == 0) output->fail("decimation", "must be >= 1");
    c.decimation = static_cast<std::size_t>(decimation);
  }
  if (const auto analysis = root.optional_child("analysis")) {
    c.settled_fraction = analysis->optional<double>("settled_fraction", c.settled_fraction);
    if (!(c.settled_fraction > 0.0 && c.settled_fraction <= 1.0)) {
      analysis->fail("settled_fraction", "must be within (0, 1]");
    }
  }
  if (const auto run = root.optional_child("run")) {
    c.progress_interval_s =
        run->optional_positive<double>("progress_interval_s", c.progress_interval_s);
    c.skip_no_contact = run->optional<bool>("skip_no_contact", c.skip_no_contact);
  }
  root.reject_unknown_keys();
  return c;
}

}  // namespace grindid::offline
