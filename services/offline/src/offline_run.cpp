#include "offline_run.hpp"

#include <spdlog/spdlog.h>

#include <memory>
#include <optional>

#include "grindid/io/contact_csv_reader.hpp"
#include "grindid/io/estimate_csv_writer.hpp"
#include "progress_reporter.hpp"

namespace grindid::offline {
namespace {

struct Lane {
  std::unique_ptr<estimation::Estimator> estimator;
  analysis::SettledTracker settled;
};

estimation::Estimate answer(estimation::Estimator& estimator, const io::ContactRecord& record,
                            bool skip_no_contact) {
  if (skip_no_contact && !record.in_contact) {
    estimation::Estimate e = estimator.current();
    e.flags = estimation::kSkippedNoContact;
    e.innovation_n = 0.0;
    e.nis = 0.0;
    return e;
  }
  return estimator.update(
      {record.time_s, record.penetration_m, record.velocity_mps, record.force_n});
}

void log_counters(const estimation::Estimator& estimator) {
  const auto& c = estimator.counters();
  spdlog::info("{}: {} updates, {} skipped (no contact), {} rejected, {} covariance repairs",
               estimator.config().id, c.updates, c.skipped, c.rejected, c.repaired);
}

}  // namespace

RunResult run_offline(const OfflineConfig& config, const RunRequest& request,
                      const std::function<bool()>& stop_requested) {
  io::ContactCsvReader reader(request.input_path, config.input, [](const std::string& reason) {
    spdlog::warn("skipped malformed row: {}", reason);
  });
  if (reader.velocity_differentiated()) {
    spdlog::info("no velocity column: differentiating penetration (low-pass {} Hz)",
                 config.input.velocity_filter_cutoff_hz);
  }

  std::vector<Lane> lanes;
  for (const auto& estimator_config : config.estimators) {
    const std::string id = estimator_config.id;
    auto estimator = estimation::make_estimator(
        estimator_config, [id](std::string_view message) { spdlog::warn("{}: {}", id, message); });
    spdlog::info("estimator {}", estimator->summary());
    lanes.push_back({std::move(estimator), analysis::SettledTracker(config.settled_fraction)});
  }
  // The truth is constant over a segment: its mean over the whole segment (no end margin).
  std::optional<analysis::SettledTracker> truth;
  if (reader.has_truth()) truth.emplace(1.0, 0.0);

  std::optional<io::EstimateCsvWriter> writer;
  if (!request.output_path.empty()) writer.emplace(request.output_path);

  RunResult result;
  ProgressReporter progress(config.progress_interval_s);
  while (const auto record = reader.next()) {
    const bool write = writer && record->seq % config.decimation == 0;
    for (Lane& lane : lanes) {
      const estimation::Estimate e = answer(*lane.estimator, *record, config.skip_no_contact);
      lane.settled.add({record->time_s, record->power_w, record->in_contact, e});
      if (write) {
        writer->write({lane.estimator->config().id, record->seq, record->time_s, record->power_w,
                       record->in_contact, e});
      }
    }
    if (truth) {
      estimation::Estimate t;
      t.stiffness = record->true_stiffness;
      t.damping = record->true_damping;
      t.exponent = record->true_exponent;
      t.flags = estimation::kUpdated;  // known at every point, so the segment has a value
      truth->add({record->time_s, record->power_w, record->in_contact, t});
    }
    if ((record->seq & 1023u) == 0) {
      progress.update(reader.rows_read(), reader.bytes_consumed(), reader.file_size());
      if (stop_requested && stop_requested()) {
        result.interrupted = true;
        break;
      }
    }
  }
  progress.finish(reader.rows_read());

  result.rows_read = reader.rows_read();
  result.rows_skipped = reader.rows_skipped();
  if (result.rows_skipped > 0) {
    spdlog::warn("{} malformed rows skipped (each listed above)", result.rows_skipped);
  }
  if (writer) {
    writer->close();
    result.rows_written = writer->rows_written();
    spdlog::info("wrote {} estimate rows to {}", result.rows_written, request.output_path);
  }
  result.table.settled_fraction = config.settled_fraction;
  for (Lane& lane : lanes) {
    log_counters(*lane.estimator);
    lane.settled.finish();
    result.table.estimators.push_back({lane.estimator->config().id, lane.settled.segments()});
  }
  if (truth) {
    truth->finish();
    result.table.truth = analysis::truth_from_segments(truth->segments());
  }
  return result;
}

}  // namespace grindid::offline
