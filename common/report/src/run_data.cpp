#include "grindid/report/run_data.hpp"

#include <algorithm>
#include <iterator>
#include <map>
#include <stdexcept>
#include <tuple>

#include "grindid/store/store_reader.hpp"

namespace grindid::report {

RunData load_run(store::StoreReader& db, std::int64_t run_id) {
  RunData data;
  const auto run = db.find_run(run_id);
  if (!run)
    throw std::runtime_error(db.location() + ": no run with run_id " + std::to_string(run_id));
  data.run = *run;

  store::RowFilter filter;
  filter.run_id = run_id;
  // Per stream: a source restarted within the run is two streams, analysed apart.
  std::map<std::pair<std::string, std::uint64_t>, SourceData> by_source;
  auto source = [&](const std::string& id, std::uint64_t epoch) -> SourceData& {
    SourceData& s = by_source[{id, epoch}];
    s.source_id = id;
    s.epoch = epoch;
    return s;
  };
  for (auto& row : db.read_samples(filter))
    source(row.source_id, row.epoch).samples.push_back(std::move(row));
  for (auto& row : db.read_truth(filter))
    source(row.source_id, row.epoch).truth.push_back(std::move(row));
  // Estimates arrive ordered by (estimator_id, source_id, epoch, seq): consecutive rows of one
  // estimator form a series.
  for (auto& row : db.read_estimates(filter)) {
    auto& series_list = source(row.source_id, row.epoch).estimators;
    if (series_list.empty() || series_list.back().estimator_id != row.estimator_id) {
      series_list.push_back(EstimatorSeries{row.estimator_id, row.algorithm, {}, 0});
    }
    series_list.back().rows.push_back(std::move(row));
  }
  // Skip rows, ordered as the estimates, per (estimator, stream); an estimator with skip rows
  // only (never in contact) gets a series of them alone.
  std::map<std::tuple<std::string, std::string, std::uint64_t>, std::vector<store::SkipRow>> skips;
  for (auto& skip : db.read_skips(filter)) {
    auto& series_list = source(skip.source_id, skip.epoch).estimators;
    if (std::none_of(series_list.begin(), series_list.end(),
                     [&](const auto& s) { return s.estimator_id == skip.estimator_id; })) {
      series_list.push_back(EstimatorSeries{skip.estimator_id, skip.algorithm, {}, 0});
    }
    skips[{skip.estimator_id, skip.source_id, skip.epoch}].push_back(std::move(skip));
  }
  for (const auto& last : db.truncated_sources(filter)) {
    if (const auto it = by_source.find({last.source_id, last.epoch}); it != by_source.end()) {
      it->second.cut_off = store::describe_truncation(last);
    }
  }
  std::map<std::string, int> streams_of;
  for (const auto& [key, s] : by_source) ++streams_of[key.first];
  for (auto& [key, s] : by_source) {
    s.name =
        streams_of[key.first] > 1 ? s.source_id + " epoch " + std::to_string(s.epoch) : s.source_id;
    auto by_seq = [](const auto& a, const auto& b) { return a.seq < b.seq; };
    std::stable_sort(s.samples.begin(), s.samples.end(), by_seq);
    for (auto& series : s.estimators) {
      std::stable_sort(series.rows.begin(), series.rows.end(), by_seq);
      // The samples skipped as runs join the series as the estimates they stand for, at their
      // sample's time, so the analyses see every answered sample as before runs existed.
      const auto runs = skips.find({series.estimator_id, s.source_id, s.epoch});
      if (runs == skips.end()) continue;
      auto held = store::skipped_estimates(series.rows, runs->second);
      for (auto& row : held) {
        const auto sample = std::lower_bound(
            s.samples.begin(), s.samples.end(), row.seq,
            [](const store::SampleRow& a, std::uint64_t seq) { return a.seq < seq; });
        if (sample != s.samples.end() && sample->seq == row.seq) row.stamp_s = sample->stamp_s;
      }
      series.skipped_as_runs = held.size();
      series.rows.insert(series.rows.end(), std::make_move_iterator(held.begin()),
                         std::make_move_iterator(held.end()));
      std::stable_sort(series.rows.begin(), series.rows.end(), by_seq);
    }
    std::stable_sort(s.truth.begin(), s.truth.end(),
                     [](const auto& a, const auto& b) { return a.seq_begin < b.seq_begin; });
    std::sort(s.estimators.begin(), s.estimators.end(),
              [](const auto& a, const auto& b) { return a.estimator_id < b.estimator_id; });
    data.sources.push_back(std::move(s));
  }
  data.status = db.read_status(filter);
  data.advisories = db.read_advisories(filter);
  return data;
}

std::vector<std::int64_t> run_ids(store::StoreReader& db) {
  std::vector<std::int64_t> ids;
  for (const auto& run : db.list_runs()) ids.push_back(run.run_id);
  std::sort(ids.begin(), ids.end());
  return ids;
}

}  // namespace grindid::report
