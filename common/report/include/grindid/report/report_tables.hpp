// The report's tables, built from a SourceAnalysis. Every table carries source_id so tables of
// several sources concatenate cleanly.
#pragma once

#include <vector>

#include "grindid/report/source_analysis.hpp"
#include "grindid/report/table.hpp"

namespace grindid::report {

// Like the paper's Table 2: per power level, each estimator's settled b and h (and n) side by
// side, with the truth when the run has one.
Table table2_table(const SourceAnalysis& analysis);
// Settled h, b, n per power level and estimator: mean, sd, interval, n_eff, truth and error.
Table settled_table(const SourceAnalysis& analysis, double confidence);
// Settling time, jitter, force RMSE, NIS, flag counts and update cost.
Table dynamics_table(const SourceAnalysis& analysis);
// Paired differences between estimators with intervals.
Table pairwise_table(const SourceAnalysis& analysis, double confidence);
Table verdict_table(const SourceAnalysis& analysis);
// One row per estimator: totals over the run and its last status message.
Table estimator_table(const SourceAnalysis& analysis, const std::vector<store::StatusRow>& status);

// All of the above, in report order: table2, verdicts, settled, dynamics, pairwise, estimators.
std::vector<Table> all_tables(const SourceAnalysis& analysis,
                              const std::vector<store::StatusRow>& status, double confidence);

}  // namespace grindid::report
