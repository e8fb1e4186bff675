// Conversions between the wire types and the estimation core's types.
#pragma once

#include <cstdint>
#include <string>

#include "grindid/dds/messages.hpp"
#include "grindid/estimation/estimator.hpp"

namespace grindid::dds {

estimation::ContactMeasurement to_measurement(const ContactSampleMsg& sample);

// The EstimateV2_ answering sample, from the estimator named estimator_id.
EstimateMsg to_estimate_message(const estimation::Estimate& estimate,
                                const std::string& estimator_id, const std::string& algorithm,
                                const ContactSampleMsg& sample, std::uint32_t update_ns);
estimation::Estimate to_estimate(const EstimateMsg& message);

// What an estimator reports about itself besides its core counters.
struct StreamCounts {
  std::string source_id;
  std::uint64_t epoch = 0;  // of the followed stream (0 before its first sample)
  std::uint64_t samples_received = 0;
  std::uint64_t samples_missed = 0;           // seq gaps
  std::uint64_t skipped_outside_contact = 0;  // not fed to the core (--skip-no-contact)
};

EstimatorStatusMsg to_status_message(const estimation::EstimatorConfig& config,
                                     const estimation::EstimatorCounters& counters,
                                     const StreamCounts& stream, const std::string& summary,
                                     bool finished);
estimation::EstimatorCounters to_counters(const EstimatorStatusMsg& message);

// Bad input an acquisition source counted (SourceStatusV3_ documents each field).
struct SourceCounters {
  std::uint64_t received = 0;
  std::uint64_t lost = 0;
  std::uint64_t duplicated = 0;
  std::uint64_t reordered = 0;
  std::uint64_t malformed = 0;
  std::uint64_t sensor_errors = 0;
  std::uint64_t time_backwards = 0;
  std::uint64_t stale = 0;
  std::uint64_t silences = 0;
  std::uint64_t disconnects = 0;
  // Samples the source produced that the DDS writer could not take in time (dropped): not bad
  // input, so not part of bad_input().
  std::uint64_t queue_overflows = 0;

  SourceCounters& operator+=(const SourceCounters& other);
  // Every bad input counted, none of which was published as data (received is not bad input).
  std::uint64_t bad_input() const;
};

void set_counters(SourceStatusMsg& status, const SourceCounters& counters);
SourceCounters counters_of(const SourceStatusMsg& status);

// "running" / "finished", for logs.
const char* to_string(msg::SourceState_ state);

}  // namespace grindid::dds
