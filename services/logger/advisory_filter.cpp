#include "advisory_filter.hpp"

#include <spdlog/spdlog.h>

#include <cmath>

namespace grindid::logger {
namespace {

// As origin_filter.cpp: the first few one by one, then every 1000th.
constexpr std::uint64_t kLoggedOneByOne = 5;
constexpr std::uint64_t kLogEvery = 1000;

bool known_severity(const std::string& severity) {
  return severity == "info" || severity == "warning" || severity == "alarm";
}

}  // namespace

std::string advisory_defect(const store::AdvisoryRow& row) {
  if (!std::isfinite(row.stamp_s)) return "non-finite stamp_s";
  if (row.code.empty()) return "empty code";
  if (row.source_id.empty()) return "empty source_id";
  // Bounded on the wire (16 characters): quoting it cannot flood the line.
  if (!known_severity(row.severity)) return "unknown severity '" + row.severity + "'";
  return {};
}

bool AdvisoryFilter::admit(const store::AdvisoryRow& row) {
  const std::string defect = advisory_defect(row);
  if (defect.empty()) return true;
  ++refused_;
  if (refused_ <= kLoggedOneByOne || refused_ % kLogEvery == 0) {
    spdlog::warn("advisory {} about {} epoch {} refused ({}); {} refused so far",
                 row.code.substr(0, 64), row.source_id.substr(0, 64), row.epoch, defect, refused_);
  }
  return false;
}

}  // namespace grindid::logger
