#include <gtest/gtest.h>

#include "grindid/dds/conversions.hpp"

namespace grindid::dds {
namespace {

ContactSampleMsg make_sample() {
  ContactSampleMsg sample;
  sample.source_id("sim-7");
  sample.epoch(1766250000123456);
  sample.seq(42);
  sample.stamp_s(1.25);
  sample.penetration_m(1.5e-3);
  sample.velocity_mps(-0.02);
  sample.force_n(31.0);
  sample.power_setpoint_w(1500.0);
  sample.in_contact(true);
  return sample;
}

TEST(Conversions, SampleToMeasurement) {
  const auto m = to_measurement(make_sample());
  EXPECT_EQ(m.time_s, 1.25);
  EXPECT_EQ(m.penetration_m, 1.5e-3);
  EXPECT_EQ(m.velocity_mps, -0.02);
  EXPECT_EQ(m.force_n, 31.0);
}

TEST(Conversions, EstimateRoundTripAnswersItsSample) {
  estimation::Estimate e;
  e.stiffness = 1.79e4;
  e.damping = 257.8;
  e.exponent = 1.02;
  e.stiffness_sd = 12.0;
  e.damping_sd = 3.0;
  e.exponent_sd = 0.01;
  e.predicted_force_n = 30.9;
  e.innovation_n = 0.1;
  e.nis = 0.5;
  e.flags = estimation::kUpdated | estimation::kCovarianceRepaired;
  const auto message = to_estimate_message(e, "ukf-1", "ukf", make_sample(), 1234);
  EXPECT_EQ(message.estimator_id(), "ukf-1");
  EXPECT_EQ(message.algorithm(), "ukf");
  EXPECT_EQ(message.source_id(), "sim-7");
  EXPECT_EQ(message.epoch(), 1766250000123456u);  // the stream of the sample it answers
  EXPECT_EQ(message.seq(), 42u);
  EXPECT_EQ(message.stamp_s(), 1.25);
  EXPECT_EQ(message.update_ns(), 1234u);
  const auto back = to_estimate(message);
  EXPECT_EQ(back.stiffness, e.stiffness);
  EXPECT_EQ(back.damping, e.damping);
  EXPECT_EQ(back.exponent, e.exponent);
  EXPECT_EQ(back.stiffness_sd, e.stiffness_sd);
  EXPECT_EQ(back.damping_sd, e.damping_sd);
  EXPECT_EQ(back.exponent_sd, e.exponent_sd);
  EXPECT_EQ(back.predicted_force_n, e.predicted_force_n);
  EXPECT_EQ(back.innovation_n, e.innovation_n);
  EXPECT_EQ(back.nis, e.nis);
  EXPECT_EQ(back.flags, e.flags);
}

TEST(Conversions, StatusCountsSkipsOutsideContactWithTheCore) {
  estimation::EstimatorConfig config;
  config.id = "rls-1";
  config.algorithm = "rls";
  estimation::EstimatorCounters counters{10, 5, 2, 1, 3};
  StreamCounts stream{"sim-1", 77, 20, 3, 4};
  const auto status = to_status_message(config, counters, stream, "rls lambda=0.9998", true);
  EXPECT_EQ(status.estimator_id(), "rls-1");
  EXPECT_EQ(status.algorithm(), "rls");
  EXPECT_EQ(status.source_id(), "sim-1");
  EXPECT_EQ(status.epoch(), 77u);
  EXPECT_EQ(status.updates(), 10u);
  EXPECT_EQ(status.skipped(), 9u);
  EXPECT_EQ(status.rejected(), 2u);
  EXPECT_EQ(status.repaired(), 1u);
  EXPECT_EQ(status.reopened(), 3u);
  EXPECT_EQ(status.samples_received(), 20u);
  EXPECT_EQ(status.samples_missed(), 3u);
  EXPECT_EQ(status.config_summary(), "rls lambda=0.9998");
  EXPECT_TRUE(status.finished());
  const auto back = to_counters(status);
  EXPECT_EQ(back.updates, 10u);
  EXPECT_EQ(back.skipped, 9u);
  EXPECT_EQ(back.repaired, 1u);
  EXPECT_EQ(back.reopened, 3u);
}

TEST(Conversions, SourceCountersRoundTripFieldByField) {
  SourceCounters c;
  c.received = 1;
  c.lost = 2;
  c.duplicated = 3;
  c.reordered = 4;
  c.malformed = 5;
  c.sensor_errors = 6;
  c.time_backwards = 7;
  c.stale = 8;
  c.silences = 9;
  c.disconnects = 10;
  c.queue_overflows = 11;
  SourceStatusMsg status;
  set_counters(status, c);
  EXPECT_EQ(status.reordered(), 4u);
  const auto back = counters_of(status);
  EXPECT_EQ(back.received, 1u);
  EXPECT_EQ(back.lost, 2u);
  EXPECT_EQ(back.duplicated, 3u);
  EXPECT_EQ(back.reordered, 4u);
  EXPECT_EQ(back.malformed, 5u);
  EXPECT_EQ(back.sensor_errors, 6u);
  EXPECT_EQ(back.time_backwards, 7u);
  EXPECT_EQ(back.stale, 8u);
  EXPECT_EQ(back.silences, 9u);
  EXPECT_EQ(back.disconnects, 10u);
  EXPECT_EQ(back.queue_overflows, 11u);
  EXPECT_EQ(back.bad_input(), 54u);  // everything but received and the queue's overflows
  SourceCounters sum = back;
  sum += back;
  EXPECT_EQ(sum.disconnects, 20u);
  EXPECT_EQ(sum.queue_overflows, 22u);
}

// Queue overflows are good samples the acquisition could not hand to its writer: counted and
// summed, but not bad input.
TEST(Conversions, QueueOverflowsAreSummedButAreNotBadInput) {
  SourceCounters c;
  c.queue_overflows = 7;
  EXPECT_EQ(c.bad_input(), 0u);
  SourceCounters sum = c;
  sum += c;
  EXPECT_EQ(sum.queue_overflows, 14u);
}

TEST(Conversions, SourceStateNames) {
  EXPECT_STREQ(to_string(msg::SOURCE_RUNNING), "running");
  EXPECT_STREQ(to_string(msg::SOURCE_FINISHED), "finished");
}

}  // namespace
}  // namespace grindid::dds
