#include "grindid/report/report_tables.hpp"

#include <cmath>
#include <cstdio>

namespace grindid::report {
namespace {

std::string level_text(double confidence) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g %%", confidence * 100.0);
  return buffer;
}

Cell integer(std::size_t value) {
  return static_cast<std::int64_t>(value);
}
Cell text(const std::string& value) {
  return value;
}
Cell percent(double fraction) {
  return number(fraction * 100.0);
}

std::vector<std::string> estimator_ids(const SourceAnalysis& a) {
  std::vector<std::string> ids;
  for (const auto& series : a.source->estimators) ids.push_back(series.estimator_id);
  return ids;
}

const SegmentMetrics* find_metrics(const SourceAnalysis& a, int segment, const std::string& id) {
  for (const auto& m : a.metrics) {
    if (m.segment == segment && m.estimator_id == id) return &m;
  }
  return nullptr;
}

struct Parameter {
  std::string key;   // column prefix
  std::string name;  // heading prefix
  ParameterMetrics SegmentMetrics::*member;
  double store::TruthRow::*truth;
  int digits;
};
const std::vector<Parameter>& parameters() {
  static const std::vector<Parameter> list = {
      {"stiffness", "h", &SegmentMetrics::stiffness, &store::TruthRow::stiffness, 5},
      {"damping", "b", &SegmentMetrics::damping, &store::TruthRow::damping, 5},
      {"exponent", "n", &SegmentMetrics::exponent, &store::TruthRow::exponent, 4},
  };
  return list;
}

// h and b always; n only when some estimator estimates it (a fixed n is not a result).
std::vector<const Parameter*> shown_parameters(const SourceAnalysis& a) {
  std::vector<const Parameter*> shown = {&parameters()[0], &parameters()[1]};
  if (a.any_estimates_exponent()) shown.push_back(&parameters()[2]);
  return shown;
}

double truth_of(const ContactSegment& segment, const Parameter& p) {
  return segment.truth ? (*segment.truth).*(p.truth) : kNaN;
}

double batch_value(const analysis::BatchFit& fit, const Parameter& p) {
  return p.key == "stiffness" ? fit.stiffness : p.key == "damping" ? fit.damping : fit.exponent;
}

double batch_sd(const analysis::BatchFit& fit, const Parameter& p) {
  return p.key == "stiffness" ? fit.stiffness_sd
         : p.key == "damping" ? fit.damping_sd
                              : fit.exponent_sd;
}

const ContactSegment& segment_of(const SourceAnalysis& a, int index) {
  return a.segments.at(static_cast<std::size_t>(index));
}

std::vector<Column> segment_columns() {
  return {{"source_id", "source"}, {"segment", "seg"}, {"power_w", "P (W)", 5, 0}};
}

std::vector<Cell> segment_cells(const SourceAnalysis& a, int segment) {
  return {text(a.source->name), static_cast<std::int64_t>(segment),
          number(segment_of(a, segment).power_w)};
}

void add_interval_columns(Table& t, const std::string& key, const std::string& name, int digits) {
  t.columns.push_back({key, name, digits});
  t.columns.push_back({key + "_ci_low", name + " lo", digits});
  t.columns.push_back({key + "_ci_high", name + " hi", digits});
}

void add_interval_cells(std::vector<Cell>& row, const MeanInterval& m, double scale = 1.0) {
  row.push_back(number(m.mean * scale));
  row.push_back(number(m.lower() * scale));
  row.push_back(number(m.upper() * scale));
}

}  // namespace

Table table2_table(const SourceAnalysis& a) {
  Table t;
  t.name = "table2";
  t.title = "Settled contact parameters per power level, source " + a.source->name;
  t.note =
      "Mean of each estimate over the settled window. batch: the batch least-squares fit of all of "
      "the segment's in-contact samples, with its sd. b in N s/m^(n+1), h in N/m^n. "
      "\"incomplete\": the estimator did not answer every sample of the settled window; "
      "\"no updates\": it never updated in the segment. Neither has a settled value.";
  t.columns = segment_columns();
  const auto ids = estimator_ids(a);
  const bool truth = a.has_truth();
  // Damping first, then stiffness, as in the paper's Table 2.
  std::vector<const Parameter*> shown = {&parameters()[1], &parameters()[0]};
  if (a.any_estimates_exponent()) shown.push_back(&parameters()[2]);
  for (const auto* p : shown) {
    for (const auto& id : ids)
      t.columns.push_back({p->key + "_" + id, p->name + " " + id, p->digits});
    t.columns.push_back({p->key + "_batch", p->name + " batch", p->digits});
    t.columns.push_back({p->key + "_batch_sd", p->name + " batch sd", 3});
    if (truth) t.columns.push_back({p->key + "_truth", p->name + " truth", p->digits});
  }
  for (const auto& segment : a.segments) {
    std::vector<Cell> row = segment_cells(a, segment.index);
    const auto& batch = a.batch.at(static_cast<std::size_t>(segment.index));
    for (const auto* p : shown) {
      for (const auto& id : ids) {
        const auto* m = find_metrics(a, segment.index, id);
        if (m && !m->has_settled_value()) {
          row.push_back(text(analysis::to_string(m->settled_status)));  // why there is no value
        } else {
          row.push_back(m ? number((m->*(p->member)).settled.mean) : Cell{});
        }
      }
      if (batch) {
        row.push_back(number(batch_value(*batch, *p)));
        row.push_back(number(batch_sd(*batch, *p)));
      } else {
        row.insert(row.end(), 2, Cell{});
      }
      if (truth) row.push_back(number(truth_of(segment, *p)));
    }
    t.add_row(std::move(row));
  }
  return t;
}

Table settled_table(const SourceAnalysis& a, double confidence) {
  Table t;
  t.name = "settled";
  t.title =
      "Settled estimates with " + level_text(confidence) + " intervals, source " + a.source->name;
  t.note =
      "Settled window = last part of each contact segment. sd = spread of the estimate in the "
      "window; the interval is mean +- t * sd / sqrt(n_eff), n_eff = n / tau with tau the "
      "integrated autocorrelation time (Geyer initial monotone sequence). model sd = the "
      "estimator's own sd, mean over the window.";
  const bool truth = a.has_truth();
  t.columns = segment_columns();
  t.columns.push_back({"estimator_id", "estimator"});
  t.columns.push_back({"algorithm", "algorithm"});
  t.columns.push_back({"window_estimates", "n win"});
  t.columns.push_back({"settled_status", "settled"});
  const auto shown = shown_parameters(a);
  for (const auto* pp : shown) {
    const Parameter& p = *pp;
    add_interval_columns(t, p.key, p.name, p.digits);
    t.columns.push_back({p.key + "_sd", p.name + " sd", 3});
    t.columns.push_back({p.key + "_n_eff", p.name + " n_eff", 3});
    t.columns.push_back({p.key + "_model_sd", p.name + " model sd", 3});
    if (truth) {
      t.columns.push_back({p.key + "_truth", p.name + " truth", p.digits});
      t.columns.push_back({p.key + "_error_pct", p.name + " err %", 3});
      t.columns.push_back({p.key + "_truth_in_ci", p.name + " truth in CI"});
    }
  }
  for (const auto& m : a.metrics) {
    std::vector<Cell> row = segment_cells(a, m.segment);
    row.push_back(text(m.estimator_id));
    row.push_back(text(m.algorithm));
    row.push_back(integer(m.settled_estimates));
    row.push_back(text(analysis::to_string(m.settled_status)));
    for (const auto* pp : shown) {
      const ParameterMetrics& pm = m.*(pp->member);
      add_interval_cells(row, pm.settled);
      row.push_back(number(pm.settled.sd));
      row.push_back(number(pm.settled.effective_count));
      row.push_back(number(pm.reported_sd));
      if (truth) {
        row.push_back(number(pm.truth));
        row.push_back(pm.truth_known() ? percent(pm.relative_error()) : Cell{});
        row.push_back(pm.truth_known() ? Cell{pm.settled.contains(pm.truth)} : Cell{});
      }
    }
    t.add_row(std::move(row));
  }
  return t;
}

Table dynamics_table(const SourceAnalysis& a) {
  Table t;
  t.name = "dynamics";
  t.title = "Settling, jitter, force prediction and cost, source " + a.source->name;
  t.note =
      "settle = time from engagement until the estimate stays within the band around its settled "
      "value (empty: never); settle range recomputes it with the settled value at both interval "
      "ends. jitter = RMS of the high-passed estimate (minus its centred moving mean) in the "
      "settled window, % of the settled value. RMSE of predicted vs measured force over the "
      "segment. NIS mean over updated samples. Counts from the estimate flags.";
  const bool with_n = a.any_estimates_exponent();
  t.columns = segment_columns();
  t.columns.push_back({"estimator_id", "estimator"});
  t.columns.push_back({"settling_stiffness_s", "settle h (s)", 3, 2});
  t.columns.push_back({"settling_damping_s", "settle b (s)", 3, 2});
  if (with_n) t.columns.push_back({"settling_exponent_s", "settle n (s)", 3, 2});
  t.columns.push_back({"settling_min_s", "settle min (s)", 3, 2});
  t.columns.push_back({"settling_max_s", "settle max (s)", 3, 2});
  t.columns.push_back({"jitter_stiffness_pct", "jitter h %", 3});
  t.columns.push_back({"jitter_damping_pct", "jitter b %", 3});
  if (with_n) t.columns.push_back({"jitter_exponent_pct", "jitter n %", 3});
  t.columns.push_back({"force_rmse_n", "RMSE F (N)", 4});
  t.columns.push_back({"settled_force_rmse_n", "RMSE F win (N)", 4});
  t.columns.push_back({"mean_nis", "mean NIS", 3});
  t.columns.push_back({"estimates", "estimates"});
  t.columns.push_back({"updates", "updates"});
  t.columns.push_back({"skipped", "skipped"});
  t.columns.push_back({"rejected", "rejected"});
  t.columns.push_back({"repaired", "repaired"});
  t.columns.push_back({"update_mean_us", "update mean (us)", 3});
  t.columns.push_back({"update_p99_us", "update p99 (us)", 3});
  for (const auto& m : a.metrics) {
    std::vector<Cell> row = segment_cells(a, m.segment);
    row.push_back(text(m.estimator_id));
    row.push_back(number(m.stiffness.settling_time_s));
    row.push_back(number(m.damping.settling_time_s));
    if (with_n) row.push_back(m.estimates_exponent ? number(m.exponent.settling_time_s) : Cell{});
    row.push_back(number(m.settling_time_min_s()));
    row.push_back(number(m.settling_time_max_s()));
    row.push_back(percent(m.stiffness.jitter));
    row.push_back(percent(m.damping.jitter));
    if (with_n) row.push_back(m.estimates_exponent ? percent(m.exponent.jitter) : Cell{});
    row.push_back(number(m.force_rmse_n));
    row.push_back(number(m.settled_force_rmse_n));
    row.push_back(number(m.mean_nis));
    row.push_back(integer(m.estimates));
    row.push_back(integer(m.updates));
    row.push_back(integer(m.skipped));
    row.push_back(integer(m.rejected));
    row.push_back(integer(m.repaired));
    row.push_back(number(m.update_mean_us));
    row.push_back(number(m.update_p99_us));
    t.add_row(std::move(row));
  }
  return t;
}

Table pairwise_table(const SourceAnalysis& a, double confidence) {
  Table t;
  t.name = "pairwise";
  t.title = "Paired differences (first - second) with " + level_text(confidence) +
            " intervals, source " + a.source->name;
  t.note =
      "Differences are taken sample by sample (same seq) so shared noise cancels; intervals use "
      "the effective sample size of the difference series. jitter^2 = mean of (hp_h/h)^2 + "
      "(hp_b/b)^2 in the settled window, in %^2. F err^2 = difference of squared force errors "
      "over the segment (Diebold-Mariano style). sig = interval excludes zero; for settling, the "
      "two settling-time ranges do not overlap.";
  const bool with_n = a.any_estimates_exponent();
  t.columns = segment_columns();
  t.columns.push_back({"first", "first"});
  t.columns.push_back({"second", "second"});
  add_interval_columns(t, "stiffness_diff", "dh", 4);
  t.columns.push_back({"stiffness_diff_significant", "dh sig"});
  add_interval_columns(t, "damping_diff", "db", 4);
  t.columns.push_back({"damping_diff_significant", "db sig"});
  if (with_n) {
    add_interval_columns(t, "exponent_diff", "dn", 3);
    t.columns.push_back({"exponent_diff_significant", "dn sig"});
  }
  add_interval_columns(t, "jitter_sq_diff_pct2", "d jitter^2 (%^2)", 3);
  t.columns.push_back({"jitter_sq_diff_significant", "jitter sig"});
  add_interval_columns(t, "force_sq_error_diff_n2", "d F err^2 (N^2)", 3);
  t.columns.push_back({"force_sq_error_diff_significant", "F sig"});
  t.columns.push_back({"settling_diff_s", "d settle (s)", 3, 2});
  t.columns.push_back({"settling_diff_significant", "settle sig"});
  for (const auto& c : a.comparisons) {
    std::vector<Cell> row = segment_cells(a, c.segment);
    row.push_back(text(c.first));
    row.push_back(text(c.second));
    std::vector<const MeanInterval*> differences = {&c.stiffness, &c.damping};
    if (with_n) differences.push_back(&c.exponent);
    for (const MeanInterval* m : differences) {
      add_interval_cells(row, *m);
      row.push_back(Cell{m->excludes_zero()});
    }
    add_interval_cells(row, c.steadiness, 1e4);  // fraction^2 -> %^2
    row.push_back(Cell{c.steadiness.excludes_zero()});
    add_interval_cells(row, c.squared_force_error);
    row.push_back(Cell{c.squared_force_error.excludes_zero()});
    row.push_back(number(c.settling_time_s));
    row.push_back(Cell{c.settling_significant});
    t.add_row(std::move(row));
  }
  return t;
}

Table verdict_table(const SourceAnalysis& a) {
  Table t;
  t.name = "verdicts";
  t.title = "Verdict per power level, source " + a.source->name;
  t.columns = segment_columns();
  t.columns.push_back({"verdict", "verdict"});
  for (std::size_t i = 0; i < a.segments.size(); ++i) {
    std::vector<Cell> row = segment_cells(a, a.segments[i].index);
    row.push_back(text(a.verdicts.at(i)));
    t.add_row(std::move(row));
  }
  return t;
}

Table estimator_table(const SourceAnalysis& a, const std::vector<store::StatusRow>& status) {
  Table t;
  t.name = "estimators";
  t.title = "Estimators, source " + a.source->name;
  t.note =
      "Totals over the whole run; skipped as runs: samples answered out of contact by a skipped "
      "run "
      "instead of an estimate; updates..finished from the estimator's last status message.";
  t.columns = {{"source_id", "source"},
               {"estimator_id", "estimator"},
               {"algorithm", "algorithm"},
               {"estimates", "estimates"},
               {"skipped_as_runs", "skipped as runs"},
               {"status_updates", "updates"},
               {"status_skipped", "skipped"},
               {"status_rejected", "rejected"},
               {"status_repaired", "repaired"},
               {"status_reopened", "reopened"},
               {"status_samples_received", "received"},
               {"finished", "finished"},
               {"config_summary", "config"}};
  for (const auto& series : a.source->estimators) {
    const store::StatusRow* last = nullptr;
    for (const auto& s : status) {
      if (s.estimator_id == series.estimator_id) last = &s;
    }
    std::vector<Cell> row = {
        text(a.source->name), text(series.estimator_id), text(series.algorithm),
        integer(series.rows.size() - series.skipped_as_runs), integer(series.skipped_as_runs)};
    if (last) {
      for (std::uint64_t v : {last->updates, last->skipped, last->rejected, last->repaired}) {
        row.push_back(static_cast<std::int64_t>(v));
      }
      // Empty for a status recorded before it carried the count.
      row.push_back(last->reopened ? Cell{static_cast<std::int64_t>(*last->reopened)} : Cell{});
      row.push_back(static_cast<std::int64_t>(last->samples_received));
      row.push_back(Cell{last->finished});
      row.push_back(text(last->config_summary));
    } else {
      row.resize(t.columns.size());
    }
    t.add_row(std::move(row));
  }
  return t;
}

std::vector<Table> all_tables(const SourceAnalysis& a, const std::vector<store::StatusRow>& status,
                              double confidence) {
  return {table2_table(a),
          verdict_table(a),
          settled_table(a, confidence),
          dynamics_table(a),
          pairwise_table(a, confidence),
          estimator_table(a, status)};
}

}  // namespace grindid::report
