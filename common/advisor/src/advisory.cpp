#include "grindid/advisor/advisory.hpp"

#include <utility>

namespace grindid::advisor {

const char* severity_name(Severity severity) {
  switch (severity) {
    case Severity::kInfo:
      return "info";
    case Severity::kWarning:
      return "warning";
    case Severity::kAlarm:
      return "alarm";
  }
  return "warning";
}

std::optional<Severity> parse_severity(const std::string& name) {
  for (const Severity s : {Severity::kInfo, Severity::kWarning, Severity::kAlarm}) {
    if (name == severity_name(s)) return s;
  }
  return std::nullopt;
}

Advisory advisory_about(const std::string& source_id, std::uint64_t epoch, double stamp_s,
                        Severity severity, std::string code, std::string message,
                        std::string estimator_id) {
  Advisory a;
  a.source_id = source_id;
  a.epoch = epoch;
  a.stamp_s = stamp_s;
  a.severity = severity;
  a.code = std::move(code);
  a.message = std::move(message);
  a.estimator_id = std::move(estimator_id);
  return a;
}

}  // namespace grindid::advisor
