// The run's advisories (grindid-advisor, as the logger stored them) as report tables: how many
// of each code and severity, and the list by sample time with the values behind each.
#pragma once

#include <string>
#include <vector>

#include "grindid/report/table.hpp"
#include "grindid/store/rows.hpp"

namespace grindid::report {

// One row per (code, severity) with its count (store::count_advisories' order).
Table advisory_count_table(const std::vector<store::AdvisoryRow>& advisories);
// One row per advisory, sorted by sample time (then source, epoch, estimator, code).
Table advisory_list_table(const std::vector<store::AdvisoryRow>& advisories);

// Both, counts first; none for a run without advisories.
std::vector<Table> advisory_tables(const std::vector<store::AdvisoryRow>& advisories);

// "no advisories", or "advisories: 2 power_above_limit (warning), 1 fit_degraded (warning)".
std::string advisory_count_line(const std::vector<store::AdvisoryRow>& advisories);

}  // namespace grindid::report
