#include "row_conversion.hpp"

namespace grindid::logger {

store::SampleRow to_row(const dds::ContactSampleMsg& sample) {
  store::SampleRow row;
  row.source_id = sample.source_id().to_string();
  row.epoch = sample.epoch();
  row.seq = sample.seq();
  row.stamp_s = sample.stamp_s();
  row.penetration_m = sample.penetration_m();
  row.velocity_mps = sample.velocity_mps();
  row.force_n = sample.force_n();
  row.power_setpoint_w = sample.power_setpoint_w();
  row.in_contact = sample.in_contact();
  row.utc_s = sample.utc_s();
  return row;
}

store::EstimateRow to_row(const dds::EstimateMsg& estimate) {
  store::EstimateRow row;
  row.estimator_id = estimate.estimator_id().to_string();
  row.algorithm = estimate.algorithm().to_string();
  row.source_id = estimate.source_id().to_string();
  row.epoch = estimate.epoch();
  row.seq = estimate.seq();
  row.stamp_s = estimate.stamp_s();
  row.stiffness = estimate.stiffness();
  row.damping = estimate.damping();
  row.exponent = estimate.exponent();
  row.stiffness_sd = estimate.stiffness_sd();
  row.damping_sd = estimate.damping_sd();
  row.exponent_sd = estimate.exponent_sd();
  row.predicted_force_n = estimate.predicted_force_n();
  row.innovation_n = estimate.innovation_n();
  row.nis = estimate.nis();
  row.flags = estimate.flags();
  row.update_ns = estimate.update_ns();
  return row;
}

store::StatusRow to_row(const dds::EstimatorStatusMsg& status) {
  store::StatusRow row;  // received_utc is left to the writer: the time it is recorded
  row.estimator_id = status.estimator_id().to_string();
  row.algorithm = status.algorithm().to_string();
  row.updates = status.updates();
  row.skipped = status.skipped();
  row.rejected = status.rejected();
  row.repaired = status.repaired();
  row.reopened = status.reopened();
  row.samples_received = status.samples_received();
  row.config_summary = status.config_summary().to_string();
  row.finished = status.finished();
  return row;
}

store::TruthRow to_row(const dds::SimTruthMsg& truth) {
  store::TruthRow row;
  row.source_id = truth.source_id().to_string();
  row.epoch = truth.epoch();
  row.seq_begin = truth.seq_begin();
  row.stamp_s = truth.stamp_s();
  row.power_setpoint_w = truth.power_setpoint_w();
  row.stiffness = truth.stiffness();
  row.damping = truth.damping();
  row.exponent = truth.exponent();
  return row;
}

store::AdvisoryRow to_row(const dds::AdvisoryMsg& advisory) {
  store::AdvisoryRow row;  // received_utc is left to the writer: the time it is recorded
  row.source_id = advisory.source_id().to_string();
  row.epoch = advisory.epoch();
  row.estimator_id = advisory.estimator_id().to_string();
  row.stamp_s = advisory.stamp_s();
  row.severity = advisory.severity().to_string();
  row.code = advisory.code().to_string();
  row.message = advisory.message().to_string();
  row.value = advisory.value();
  row.reference = advisory.reference();
  row.limit = advisory.limit();
  return row;
}

store::SkipRow to_row(const dds::EstimateBatchMsg& batch, const dds::SkippedRunMsg& run) {
  store::SkipRow row;
  row.estimator_id = batch.estimator_id().to_string();
  row.algorithm = batch.algorithm().to_string();
  row.source_id = batch.source_id().to_string();
  row.epoch = batch.epoch();
  row.first_seq = run.first_seq();
  row.count = run.count();
  row.flags = run.flags();
  return row;
}

}  // namespace grindid::logger
