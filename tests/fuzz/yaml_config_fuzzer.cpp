// libFuzzer target: the YAML configuration loaders on arbitrary text. The document goes through
// grindid-offline's loader (input mapping, estimators, output/analysis/run) and through the
// shared section parsers the acquisition and estimator loaders call (estimator:, simulation:,
// input:), followed by the unknown-key check as in those loaders. ConfigError (file, line, key)
// is the designed answer to bad configuration; any other exception, a crash or a sanitizer
// report is a finding.
#include <cstdint>
#include <string>

#include "fuzz_failure.hpp"
#include "grindid/config/config_error.hpp"
#include "grindid/config/estimator_entry.hpp"
#include "grindid/config/input_mapping.hpp"
#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/simulation_entry.hpp"
#include "grindid/config/yaml_document.hpp"
#include "offline_config.hpp"

namespace {

using grindid::config::ConfigError;
using grindid::config::MappingReader;
using grindid::config::YamlDocument;

// The sections of the acquisition and estimator configs that the shared parsers read.
void parse_service_sections(const YamlDocument& doc) {
  const MappingReader root(doc, doc.root(), "");
  if (root.has("estimator")) grindid::config::parse_estimator(root.child("estimator"));
  if (root.has("estimators")) grindid::config::parse_estimators(root, "estimators");
  if (root.has("simulation")) grindid::config::parse_simulation(root.child("simulation"));
  if (root.has("input")) grindid::config::parse_input_mapping(root.child("input"));
  root.reject_unknown_keys();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const YamlDocument doc = YamlDocument::parse(text, "fuzz.yaml");
    try {
      grindid::offline::parse_offline_config(doc);
    } catch (const ConfigError&) {
    }
    parse_service_sections(doc);
  } catch (const ConfigError&) {
    // A clear error naming file, line and key.
  } catch (...) {
    grindid::fuzz::unexpected_exception("configuration loader");
  }
  return 0;
}
