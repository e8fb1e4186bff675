// One piece of advice about the process, with the values behind it: what grindid-advisor
// publishes (rt/grindid/advisories), logs and the logger stores.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

namespace grindid::advisor {

enum class Severity { kInfo, kWarning, kAlarm };

// "info", "warning", "alarm": the names on the wire and in the database.
const char* severity_name(Severity severity);
// The severity of one of those names; nullopt for any other text (a reader's invalid sample).
std::optional<Severity> parse_severity(const std::string& name);

struct Advisory {
  std::string source_id;  // the stream it is about: (source_id, epoch)
  std::uint64_t epoch = 0;
  double stamp_s = 0.0;  // the sample time it refers to (s since the source started)
  Severity severity = Severity::kWarning;
  std::string code;          // power_above_limit, stiffness_drift, ... (advisor_rules.hpp)
  std::string message;       // one line for people
  std::string estimator_id;  // the estimator it is about, empty for the source's own
  double value = 0.0;        // what was seen (W, N/m^n, N*s/m^(n+1), N, s)
  double reference = 0.0;    // what it is compared with (settled value, other estimator, ...)
  double limit = 0.0;        // the threshold it crossed, in the unit of value - reference
};

// An advisory about the stream (source_id, epoch) at sample time stamp_s; the caller fills in
// the values behind it.
Advisory advisory_about(const std::string& source_id, std::uint64_t epoch, double stamp_s,
                        Severity severity, std::string code, std::string message,
                        std::string estimator_id = {});

}  // namespace grindid::advisor
