#include "grindid/dds/conversions.hpp"

namespace grindid::dds {

estimation::ContactMeasurement to_measurement(const msg::ContactSampleV2_& sample) {
  estimation::ContactMeasurement measurement;
  measurement.time_s = sample.stamp_s();
  measurement.penetration_m = sample.penetration_m();
  measurement.velocity_mps = sample.velocity_mps();
  measurement.force_n = sample.force_n();
  return measurement;
}

msg::Estimate_ to_estimate_message(const estimation::Estimate& estimate,
                                   const std::string& estimator_id, const std::string& algorithm,
                                   const msg::ContactSampleV2_& sample, std::uint32_t update_ns) {
  msg::Estimate_ message;
  message.estimator_id(estimator_id);
  message.algorithm(algorithm);
  message.source_id(sample.source_id());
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

estimation::Estimate to_estimate(const msg::Estimate_& message) {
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

msg::EstimatorStatusV2_ to_status_message(const estimation::EstimatorConfig& config,
                                          const estimation::EstimatorCounters& counters,
                                          const StreamCounts& stream, const std::string& summary,
                                          bool finished) {
  msg::EstimatorStatusV2_ message;
  message.estimator_id(config.id);
  message.algorithm(config.algorithm);
  message.source_id(stream.source_id);
  message.updates(counters.updates);
  message.skipped(counters.skipped + stream.skipped_outside_contact);
  message.rejected(counters.rejected);
  message.repaired(counters.repaired);
  message.reopened(counters.reopened);
  message.samples_received(stream.samples_received);
  message.samples_missed(stream.samples_missed);
  message.config_summary(summary);
  message.finished(finished);
  return message;
}

estimation::EstimatorCounters to_counters(const msg::EstimatorStatusV2_& message) {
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

void set_counters(msg::SourceStatusV2_& status, const SourceCounters& c) {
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
}

SourceCounters counters_of(const msg::SourceStatusV2_& status) {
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
