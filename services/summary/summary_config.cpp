#include "summary_config.hpp"

#include "grindid/analysis/settled.hpp"
#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/yaml_document.hpp"

namespace grindid::summary {

SummaryOptions load_summary_config(const std::string& path) {
  SummaryOptions options;
  if (path.empty()) return options;
  const auto document = config::YamlDocument::load(path);
  const config::MappingReader root(document, document.root(), "");
  if (root.has("summary")) {
    const auto summary = root.child("summary");
    options.settled_fraction =
        summary.optional<double>("settled_fraction", analysis::kDefaultSettledFraction);
    if (!(options.settled_fraction > 0.0 && options.settled_fraction <= 1.0)) {
      summary.fail("settled_fraction", "must be in (0, 1]");
    }
    summary.reject_unknown_keys();
  }
  root.reject_unknown_keys();
  return options;
}

}  // namespace grindid::summary
