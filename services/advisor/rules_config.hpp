// The advisor: section of a config file (configs/advisor.yaml documents every key) into the
// rules of common/advisor. One reader per rule section, keys named as the fields.
#pragma once

#include "grindid/advisor/advisor_rules.hpp"
#include "grindid/config/mapping_reader.hpp"

namespace grindid::advisor_service {

// Reads the advisor: mapping over the defaults; throws ConfigError naming file:line:key for an
// unknown key or a value out of range.
advisor::AdvisorRules parse_rules(const config::MappingReader& node);

}  // namespace grindid::advisor_service
