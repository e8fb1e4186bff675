#include "db_summary.hpp"

#include <algorithm>
#include <sstream>
#include <unordered_map>

#include "grindid/analysis/settled.hpp"
#include "grindid/store/queries.hpp"

namespace grindid::summary {
namespace {

analysis::SeriesPoint to_point(const store::EstimateWithSample& row) {
  analysis::SeriesPoint point;
  point.time_s = row.estimate.stamp_s;
  point.power_w = row.power_setpoint_w;
  point.in_contact = row.has_sample && row.in_contact;
  auto& e = point.estimate;
  e.stiffness = row.estimate.stiffness;
  e.damping = row.estimate.damping;
  e.exponent = row.estimate.exponent;
  e.stiffness_sd = row.estimate.stiffness_sd;
  e.damping_sd = row.estimate.damping_sd;
  e.exponent_sd = row.estimate.exponent_sd;
  e.predicted_force_n = row.estimate.predicted_force_n;
  e.innovation_n = row.estimate.innovation_n;
  e.nis = row.estimate.nis;
  e.flags = row.estimate.flags;
  return point;
}

// One point per recorded sample (so the segments and their settled windows are the samples'),
// carrying the estimator's answer where it gave one: an estimator that stopped early leaves its
// segment incomplete instead of shortening it. Without recorded samples, the estimates alone.
std::vector<analysis::SeriesPoint> series_over_samples(
    const std::vector<store::SampleRow>& samples,
    const std::vector<store::EstimateWithSample>& estimates) {
  std::vector<analysis::SeriesPoint> series;
  if (samples.empty()) {
    for (const auto& row : estimates) series.push_back(to_point(row));
    return series;
  }
  std::unordered_map<std::uint64_t, const store::EstimateWithSample*> by_seq;
  for (const auto& row : estimates) by_seq.emplace(row.estimate.seq, &row);
  for (const auto& sample : samples) {
    const auto it = by_seq.find(sample.seq);
    analysis::SeriesPoint point;
    if (it != by_seq.end()) point = to_point(*it->second);
    point.time_s = sample.stamp_s;
    point.power_w = sample.power_setpoint_w;
    point.in_contact = sample.in_contact;
    point.has_estimate = it != by_seq.end();
    series.push_back(point);
  }
  return series;
}

// The estimates of one estimator on one stream joined with their samples, and the samples it
// skipped as runs as the estimates they stand for (store::skipped_estimates: their time, power
// and contact come from the samples in series_over_samples).
std::vector<store::EstimateWithSample> answer_series(store::StoreReader& db,
                                                     const std::string& estimator_id,
                                                     store::RowFilter filter, std::uint64_t epoch) {
  auto series = db.read_estimate_series(estimator_id, *filter.source_id, filter.run_id, epoch);
  filter.estimator_id = estimator_id;
  const auto skips = db.read_skips(filter);
  if (skips.empty()) return series;
  std::vector<store::EstimateRow> estimates;
  estimates.reserve(series.size());
  for (const auto& point : series) estimates.push_back(point.estimate);
  for (auto& held : store::skipped_estimates(estimates, skips)) {
    store::EstimateWithSample point;
    point.estimate = std::move(held);
    series.push_back(std::move(point));
  }
  std::stable_sort(series.begin(), series.end(),
                   [](const auto& a, const auto& b) { return a.estimate.seq < b.estimate.seq; });
  return series;
}

// The truth of a segment is the last truth row published before the segment ended
// (the simulator publishes one when each contact segment starts).
std::vector<analysis::SegmentTruth> truth_for(const std::vector<analysis::SegmentSummary>& segments,
                                              const std::vector<store::TruthRow>& truth) {
  std::vector<analysis::SegmentTruth> result;
  if (truth.empty()) return result;
  for (const auto& segment : segments) {
    const store::TruthRow* match = nullptr;
    for (const auto& row : truth) {
      if (row.stamp_s <= segment.t_end) match = &row;
    }
    if (!match) return {};  // truth does not cover the data: show none rather than wrong
    result.push_back({match->stiffness, match->damping, match->exponent});
  }
  return result;
}

}  // namespace

std::vector<SourceSummary> summarize(store::StoreReader& db, const SummaryOptions& options) {
  store::RowFilter filter;
  filter.run_id = options.run_id;
  filter.source_id = options.source_id;
  std::vector<SourceSummary> summaries;
  const auto truncated = db.truncated_sources(filter);
  const auto streams = db.list_streams(filter);
  for (const auto& stream : streams) {
    const auto& source = stream.source_id;
    store::RowFilter source_filter = filter;
    source_filter.source_id = source;
    source_filter.epoch = stream.epoch;
    SourceSummary summary;
    summary.source_id = source;
    summary.epoch = stream.epoch;
    const bool several = std::count_if(streams.begin(), streams.end(), [&](const auto& other) {
                           return other.source_id == source;
                         }) > 1;
    summary.name = several ? source + " epoch " + std::to_string(stream.epoch) : source;
    summary.samples = db.count_samples(source_filter);
    summary.in_contact_samples = db.count_in_contact_samples(source_filter);
    for (const auto& last : truncated) {
      if (last.source_id == source && last.epoch == stream.epoch) {
        summary.cut_off = store::describe_truncation(last);
      }
    }
    summary.table.settled_fraction = options.settled_fraction;
    const auto samples = db.read_samples(source_filter);
    for (const auto& estimator : db.list_estimators(source_filter)) {
      summary.estimators.push_back({estimator.estimator_id + " (" + estimator.algorithm + ")",
                                    estimator.estimates, estimator.skipped_samples});
      const auto series = series_over_samples(
          samples, answer_series(db, estimator.estimator_id, source_filter, stream.epoch));
      summary.table.estimators.push_back(
          {estimator.estimator_id, analysis::settled_by_segment(series, options.settled_fraction)});
    }
    if (!summary.table.estimators.empty()) {
      summary.table.truth =
          truth_for(summary.table.estimators.front().segments, db.read_truth(source_filter));
    }
    summaries.push_back(std::move(summary));
  }
  return summaries;
}

std::vector<std::string> cut_off_streams(const std::vector<SourceSummary>& summaries) {
  std::vector<std::string> lines;
  for (const auto& summary : summaries) {
    if (summary.cut_off) lines.push_back("source " + summary.name + ": " + *summary.cut_off);
  }
  return lines;
}

std::string format_summary(const std::vector<SourceSummary>& summaries) {
  std::ostringstream text;
  if (summaries.empty()) text << "no samples recorded\n";
  for (const auto& summary : summaries) {
    text << "source " << summary.name << ": " << summary.samples << " samples, "
         << summary.in_contact_samples << " in contact\n";
    if (summary.cut_off) text << "  " << *summary.cut_off << "\n";
    for (const auto& estimator : summary.estimators) {
      text << "  " << estimator.name << ": " << estimator.estimates << " estimates";
      if (estimator.skipped_as_runs > 0) {
        text << ", " << estimator.skipped_as_runs << " samples skipped as runs";
      }
      text << "\n";
    }
    if (summary.estimators.empty()) {
      text << "  no estimates recorded\n";
    } else {
      text << analysis::format_settled_table(summary.table);
    }
    text << "\n";
  }
  return text.str();
}

std::vector<store::AdvisoryRow> read_advisories(store::StoreReader& db,
                                                const SummaryOptions& options) {
  store::RowFilter filter;
  filter.run_id = options.run_id;
  filter.source_id = options.source_id;
  return db.read_advisories(filter);
}

std::string format_advisories(const std::vector<store::AdvisoryRow>& advisories) {
  if (advisories.empty()) return "no advisories\n";
  // Per code: the total, and the severities it came with (counts are sorted by code).
  std::vector<std::pair<std::string, std::pair<std::int64_t, std::string>>> per_code;
  for (const auto& c : store::count_advisories(advisories)) {
    if (per_code.empty() || per_code.back().first != c.code) per_code.push_back({c.code, {0, ""}});
    auto& [total, severities] = per_code.back().second;
    total += c.count;
    severities += (severities.empty() ? "" : ", ") + std::to_string(c.count) + " " + c.severity;
  }
  std::ostringstream text;
  text << "advisories:\n";
  for (const auto& [code, counted] : per_code) {
    text << "  " << code << ": " << counted.first << " (" << counted.second << ")\n";
  }
  return text.str();
}

std::vector<std::string> segments_without_settled_value(
    const std::vector<SourceSummary>& summaries) {
  std::vector<std::string> out;
  for (const auto& summary : summaries) {
    for (auto& line : analysis::segments_without_settled_value(summary.table)) {
      out.push_back("source " + summary.name + ", " + line);
    }
  }
  return out;
}

}  // namespace grindid::summary
