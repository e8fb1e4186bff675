#include "wire_conversions.hpp"

#include <limits>

#include "grindid/dds/conversions.hpp"

namespace grindid::advisor_service {
namespace {

// Fits s into a bounded string of the wire, cut with an ellipsis when longer.
std::string bounded(const std::string& s, std::size_t bound) {
  if (s.size() <= bound) return s;
  return s.substr(0, bound - 3) + "...";
}

}  // namespace

advisor::SampleInput to_sample_input(const dds::ContactSampleMsg& s) {
  return advisor::SampleInput{{s.source_id().to_string(), s.epoch()},
                              s.seq(),
                              s.stamp_s(),
                              s.force_n(),
                              s.power_setpoint_w(),
                              s.in_contact()};
}

advisor::EstimateInput to_estimate_input(const dds::EstimateMsg& e) {
  return advisor::EstimateInput{e.estimator_id().to_string(),
                                {e.source_id().to_string(), e.epoch()},
                                e.seq(),
                                e.stamp_s(),
                                dds::to_estimate(e)};
}

advisor::SourceStatusInput to_source_status_input(const dds::SourceStatusMsg& s) {
  return advisor::SourceStatusInput{
      {s.source_id().to_string(), s.epoch()}, s.state() == dds::msg::SOURCE_FINISHED, s.silences()};
}

advisor::EstimateInput to_estimate_input(const dds::EstimateBatchMsg& batch,
                                         const dds::SkippedRunMsg& run) {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  estimation::Estimate estimate;
  estimate.stiffness = estimate.damping = estimate.exponent = kNone;
  estimate.stiffness_sd = estimate.damping_sd = estimate.exponent_sd = kNone;
  estimate.predicted_force_n = estimate.innovation_n = estimate.nis = kNone;
  estimate.flags = run.flags();
  return advisor::EstimateInput{batch.estimator_id().to_string(),
                                {batch.source_id().to_string(), batch.epoch()},
                                run.first_seq() + run.count() - 1,
                                kNone,
                                estimate};
}

dds::ContactModelMsg to_message(const advisor::ContactModel& m) {
  dds::ContactModelMsg msg;
  msg.source_id(bounded(m.stream.first, dds::kMaxIdLength));
  msg.estimator_id(bounded(m.estimator_id, dds::kMaxIdLength));
  msg.epoch(m.stream.second);
  msg.seq(m.seq);
  msg.stamp_s(m.stamp_s);
  msg.stiffness(m.stiffness);
  msg.damping(m.damping);
  msg.exponent(m.exponent);
  msg.stiffness_sd(m.stiffness_sd);
  msg.damping_sd(m.damping_sd);
  msg.exponent_sd(m.exponent_sd);
  msg.valid(m.valid);
  msg.reason(bounded(m.reason, dds::kMaxIdLength));
  return msg;
}

dds::AdvisoryMsg to_message(const advisor::Advisory& a) {
  dds::AdvisoryMsg msg;
  msg.source_id(bounded(a.source_id, dds::kMaxIdLength));
  msg.estimator_id(bounded(a.estimator_id, dds::kMaxIdLength));
  msg.code(bounded(a.code, dds::kMaxIdLength));
  msg.epoch(a.epoch);
  msg.stamp_s(a.stamp_s);
  msg.severity(advisor::severity_name(a.severity));
  msg.message(bounded(a.message, dds::kMaxConfigSummaryLength));
  msg.value(a.value);
  msg.reference(a.reference);
  msg.limit(a.limit);
  return msg;
}

}  // namespace grindid::advisor_service
