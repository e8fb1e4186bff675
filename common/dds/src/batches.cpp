#include "grindid/dds/batches.hpp"

#include "grindid/estimation/estimator.hpp"

namespace grindid::dds {

namespace {

// Whether count seqs from first stay within kMaxSeq.
bool seqs_fit(std::uint64_t first, std::uint64_t count) {
  return count > 0 && first <= kMaxSeq && count - 1 <= kMaxSeq - first;
}

}  // namespace

std::optional<std::string> batch_problem(const ContactBatchMsg& batch) {
  if (batch.points().empty()) return "a batch without samples";
  if (batch.epoch() > kMaxSeq) return "epoch " + std::to_string(batch.epoch()) + " is 2^63 or more";
  if (!seqs_fit(batch.first_seq(), batch.points().size())) {
    return "seqs from " + std::to_string(batch.first_seq()) + " pass 2^63";
  }
  return std::nullopt;
}

void sample_at(const ContactBatchMsg& batch, std::size_t i, ContactSampleMsg& out) {
  out.source_id(batch.source_id());
  out.epoch(batch.epoch());
  set_point(batch, i, out);
}

void set_point(const ContactBatchMsg& batch, std::size_t i, ContactSampleMsg& out) {
  const auto& point = batch.points()[i];
  out.seq(batch.first_seq() + i);
  out.stamp_s(point.stamp_s());
  out.penetration_m(point.penetration_m());
  out.velocity_mps(point.velocity_mps());
  out.force_n(point.force_n());
  out.power_setpoint_w(point.power_setpoint_w());
  out.in_contact(point.in_contact());
  out.utc_s(point.utc_s());
}

ContactPointMsg to_point(const ContactSampleMsg& sample) {
  ContactPointMsg point;
  point.stamp_s(sample.stamp_s());
  point.penetration_m(sample.penetration_m());
  point.velocity_mps(sample.velocity_mps());
  point.force_n(sample.force_n());
  point.power_setpoint_w(sample.power_setpoint_w());
  point.in_contact(sample.in_contact());
  point.utc_s(sample.utc_s());
  return point;
}

ContactBatchMsg batch_of(const ContactSampleMsg& sample) {
  ContactBatchMsg batch;
  batch.source_id(sample.source_id());
  batch.epoch(sample.epoch());
  batch.first_seq(sample.seq());
  batch.points().push_back(to_point(sample));
  return batch;
}

EstimateBatchMsg batch_of(const EstimateMsg& estimate) {
  EstimateBatcher batcher(1, EstimateBatcher::Skips::kAsEstimates);
  batcher.add(estimate);
  return batcher.batch();
}

bool is_skip(const EstimateMsg& estimate) {
  return (estimate.flags() & estimation::kSkippedNoContact) != 0 &&
         (estimate.flags() & estimation::kUpdated) == 0;
}

std::optional<std::string> batch_problem(const EstimateBatchMsg& batch) {
  const auto& estimates = batch.estimates();
  const auto& runs = batch.skipped();
  if (estimates.empty() && runs.empty()) return "a batch without answers";
  if (batch.epoch() > kMaxSeq) return "epoch " + std::to_string(batch.epoch()) + " is 2^63 or more";
  // Both lists in seq order, and merged they never answer a seq twice.
  std::size_t e = 0;
  std::size_t r = 0;
  bool first = true;
  std::uint64_t next = 0;  // the smallest seq the next answer may have
  while (e < estimates.size() || r < runs.size()) {
    std::uint64_t begin = 0;
    std::uint64_t count = 1;
    if (r == runs.size() || (e < estimates.size() && estimates[e].seq() < runs[r].first_seq())) {
      begin = estimates[e++].seq();
    } else {
      begin = runs[r].first_seq();
      count = runs[r++].count();
    }
    if (!seqs_fit(begin, count)) {
      return count == 0 ? "a skipped run of no samples at seq " + std::to_string(begin)
                        : "seqs from " + std::to_string(begin) + " pass 2^63";
    }
    if (!first && begin < next) {
      return "seq " + std::to_string(begin) + " answered twice or out of order";
    }
    first = false;
    next = begin + count;
  }
  return std::nullopt;
}

void estimate_at(const EstimateBatchMsg& batch, std::size_t i, EstimateMsg& out) {
  const auto& point = batch.estimates()[i];
  out.estimator_id(batch.estimator_id());
  out.algorithm(batch.algorithm());
  out.source_id(batch.source_id());
  out.epoch(batch.epoch());
  out.seq(point.seq());
  out.stamp_s(point.stamp_s());
  out.stiffness(point.stiffness());
  out.damping(point.damping());
  out.exponent(point.exponent());
  out.stiffness_sd(point.stiffness_sd());
  out.damping_sd(point.damping_sd());
  out.exponent_sd(point.exponent_sd());
  out.predicted_force_n(point.predicted_force_n());
  out.innovation_n(point.innovation_n());
  out.nis(point.nis());
  out.flags(point.flags());
  out.update_ns(point.update_ns());
}

EstimateBatcher::EstimateBatcher(std::size_t capacity, Skips skips)
    : capacity_(capacity == 0 || capacity > kMaxBatchPoints ? kMaxBatchPoints : capacity),
      skips_(skips) {
  batch_.estimates().reserve(capacity_);
}

void EstimateBatcher::clear() {
  batch_.estimates().clear();
  batch_.skipped().clear();
  answered_ = 0;
}

bool EstimateBatcher::extends_last_run(const EstimateMsg& estimate) const {
  if (batch_.skipped().empty()) return false;
  const auto& run = batch_.skipped().back();
  // Seqs only grow (add refuses a smaller one), so a run ending just before this seq is the last
  // answer of the batch.
  return run.flags() == estimate.flags() && run.first_seq() + run.count() == estimate.seq();
}

bool EstimateBatcher::add(const EstimateMsg& estimate) {
  if (empty()) {
    batch_.estimator_id(estimate.estimator_id());
    batch_.algorithm(estimate.algorithm());
    batch_.source_id(estimate.source_id());
    batch_.epoch(estimate.epoch());
  } else if (estimate.epoch() != batch_.epoch() || estimate.seq() < next_seq_ ||
             estimate.source_id() != batch_.source_id() ||
             estimate.estimator_id() != batch_.estimator_id() ||
             estimate.algorithm() != batch_.algorithm()) {
    return false;
  }
  const bool as_run = skips_ == Skips::kAsRuns && is_skip(estimate);
  if (as_run && extends_last_run(estimate)) {
    auto& run = batch_.skipped().back();
    run.count(run.count() + 1);
  } else if (as_run) {
    if (batch_.skipped().size() == capacity_) return false;
    SkippedRunMsg run;
    run.first_seq(estimate.seq());
    run.count(1);
    run.flags(estimate.flags());
    batch_.skipped().push_back(run);
  } else {
    if (batch_.estimates().size() == capacity_) return false;
    EstimatePointMsg point;
    point.seq(estimate.seq());
    point.stamp_s(estimate.stamp_s());
    point.stiffness(estimate.stiffness());
    point.damping(estimate.damping());
    point.exponent(estimate.exponent());
    point.stiffness_sd(estimate.stiffness_sd());
    point.damping_sd(estimate.damping_sd());
    point.exponent_sd(estimate.exponent_sd());
    point.predicted_force_n(estimate.predicted_force_n());
    point.innovation_n(estimate.innovation_n());
    point.nis(estimate.nis());
    point.flags(estimate.flags());
    point.update_ns(estimate.update_ns());
    batch_.estimates().push_back(point);
  }
  ++answered_;
  next_seq_ = estimate.seq() + 1;
  return true;
}

}  // namespace grindid::dds
