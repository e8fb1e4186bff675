#include "grindid/dds/conversions.hpp"

namespace grindid::dds {

estimation::ContactMeasurement to_measurement(const ContactSampleMsg& sample) {
  estimation::ContactMeasurement measurement;
  measurement.time_s = sample.stamp_s();
  measurement.penetration_m = sample.penetration_m();
  measurement.velocity_mps = sample.velocity_mps();
  measurement.force_n = sample.force_n();
  return measurement;
}

EstimateMsg to_estimate_message(const estimation::Estimate& estimate,
                                const std::string& estimator_id, const std::string& algorithm,
                                const ContactSampleMsg& sample, std::uint32_t update_ns) {
  EstimateMsg message;
  message.estimator_id(estimator_id);
  message.algorithm(algorithm);
  message.source_id(sample.source_id());
  message.epoch(sample.epoch());
  message.seq(sample.seq());
  message.stamp_s(sample.stamp_s());
  message.stiffness(estimate.stiffness);
  message.damping(estimate.damping);
  message.exponent(estimate.exponent);
  message.stiffness_sd(estimate.stiffness_sd);
  message.damping_sd(estimate.damping_sd);
  message.exponent_sd(estimate.exponent_sd);
  message.predicted_force_n(estimate.predicted_force_n);
  message.innovation_n(estimate.innovation_n);
  message.nis(estimate.nis);
  message.flags(estimate.flags);
  message.update_ns(update_ns);
  return message;
}

estimation::Estimate to_estimate(const EstimateMsg& message) {
  estimation::Estimate estimate;
  estimate.stiffness = message.stiffness();
  estimate.damping = message.damping();
  estimate.exponent = message.exponent();
  estimate.stiffness_sd = message.stiffness_sd();
  estimate.damping_sd = message.damping_sd();
  estimate.exponent_sd = message.exponent_sd();
  estimate.predicted_force_n = message.predicted_force_n();
  estimate.innovation_n = message.innovation_n();
  estimate.nis = message.nis();
  estimate.flags = message.flags();
  return estimate;
}

EstimatorStatusMsg to_status_message(const estimation::EstimatorConfig& config,
                                     const estimation::EstimatorCounters& counters,
                                     const StreamCounts& stream, const std::string& summary,
                                     bool finished) {
  EstimatorStatusMsg message;
  message.estimator_id(config.id);
  message.algorithm(config.algorithm);
  message.source_id(stream.source_id);
  message.epoch(stream.epoch);
  message.updates(counters.updates);
  message.skipped(counters.skipped + stream.skipped_outside_contact);
  message.rejected(counters.rejected);
  message.repaired(counters.repaired);
  message.reopened(counters.reopened);
  message.samples_received(stream.samples_received);
  message.samples_missed(stream.samples_missed);
  // The wire bounds the summary: a longer one is cut visibly ("...") rather than silently.
  message.config_summary(summary.size() <= kMaxConfigSummaryLength
                             ? summary
                             : summary.substr(0, kMaxConfigSummaryLength - 3) + "...");
  message.finished(finished);
  return message;
}

estimation::EstimatorCounters to_counters(const EstimatorStatusMsg& message) {
  estimation::EstimatorCounters counters;
  counters.updates = message.updates();
  counters.skipped = message.skipped();
  counters.rejected = message.rejected();
  counters.repaired = message.repaired();
  counters.reopened = message.reopened();
  return counters;
}

SourceCounters& SourceCounters::operator+=(const SourceCounters& other) {
  received += other.received;
  lost += other.lost;
  duplicated += other.duplicated;
  reordered += other.reordered;
  malformed += other.malformed;
  sensor_errors += other.sensor_errors;
  time_backwards += other.time_backwards;
  stale += other.stale;
  silences += other.silences;
  disconnects += other.disconnects;
  queue_overflows += other.queue_overflows;
  return *this;
}

std::uint64_t SourceCounters::bad_input() const {
  return lost + duplicated + reordered + malformed + sensor_errors + time_backwards + stale +
         silences + disconnects;
}

void set_counters(SourceStatusMsg& status, const SourceCounters& c) {
  status.received(c.received);
  status.lost(c.lost);
  status.duplicated(c.duplicated);
  status.reordered(c.reordered);
  status.malformed(c.malformed);
  status.sensor_errors(c.sensor_errors);
  status.time_backwards(c.time_backwards);
  status.stale(c.stale);
  status.silences(c.silences);
  status.disconnects(c.disconnects);
  status.queue_overflows(c.queue_overflows);
}

SourceCounters counters_of(const SourceStatusMsg& status) {
  SourceCounters c;
  c.received = status.received();
  c.lost = status.lost();
  c.duplicated = status.duplicated();
  c.reordered = status.reordered();
  c.malformed = status.malformed();
  c.sensor_errors = status.sensor_errors();
  c.time_backwards = status.time_backwards();
  c.stale = status.stale();
  c.silences = status.silences();
  c.disconnects = status.disconnects();
  c.queue_overflows = status.queue_overflows();
  return c;
}

const char* to_string(msg::SourceState_ state) {
  switch (state) {
    case msg::SOURCE_RUNNING:
      return "running";
    case msg::SOURCE_FINISHED:
      return "finished";
  }
  return "unknown";
}

}  // namespace grindid::dds
