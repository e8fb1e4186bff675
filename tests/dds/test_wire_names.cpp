// The names other processes and vendors match on: topic names and registered type names must be
// exactly those of the design (ROS 2 convention).
#include <gtest/gtest.h>

#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/topics.hpp"
#include "test_domains.hpp"

namespace grindid::dds {
namespace {

template <class Msg>
std::string registered_type_name() {
  typename MessageTraits<Msg>::PubSubType type;
  return type.getName();
}

TEST(WireNames, TopicNamesFollowTheRos2Convention) {
  EXPECT_STREQ(kContactSamplesTopic, "rt/grindid/contact_samples");
  EXPECT_STREQ(kEstimatesTopic, "rt/grindid/estimates");
  EXPECT_STREQ(kEstimatorStatusTopic, "rt/grindid/estimator_status");
  EXPECT_STREQ(kSourceStatusTopic, "rt/grindid/source_status");
  EXPECT_STREQ(kSimTruthTopic, "rt/grindid/sim_truth");
}

TEST(WireNames, GeneratedTypesRegisterRos2TypeNames) {
  EXPECT_EQ(registered_type_name<ContactBatchMsg>(), "grindid::msg::dds_::ContactBatch_");
  EXPECT_EQ(registered_type_name<EstimateBatchMsg>(), "grindid::msg::dds_::EstimateBatch_");
  EXPECT_EQ(registered_type_name<EstimatorStatusMsg>(), "grindid::msg::dds_::EstimatorStatusV3_");
  EXPECT_EQ(registered_type_name<SourceStatusMsg>(), "grindid::msg::dds_::SourceStatusV3_");
  EXPECT_EQ(registered_type_name<SimTruthMsg>(), "grindid::msg::dds_::SimTruthV2_");
}

TEST(WireNames, KeylessTypes) {
  // No @key: one instance per topic, so KEEP_ALL limits apply to the whole stream.
  EXPECT_FALSE(MessageTraits<ContactBatchMsg>::PubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(MessageTraits<EstimateBatchMsg>::PubSubType().m_isGetKeyDefined);
}

TEST(WireNames, ParticipantTopicsCarryTheirTypes) {
  load_qos_profiles(default_qos_file());
  Participant participant(ParticipantOptions{test::domains::kWireNames});
  const auto check = [](fdds::Topic* topic, const char* name, const char* type) {
    EXPECT_EQ(topic->get_name(), name);
    EXPECT_EQ(topic->get_type_name(), type);
  };
  check(participant.topic<ContactBatchMsg>(), "rt/grindid/contact_samples",
        "grindid::msg::dds_::ContactBatch_");
  check(participant.topic<EstimateBatchMsg>(), "rt/grindid/estimates",
        "grindid::msg::dds_::EstimateBatch_");
  check(participant.topic<EstimatorStatusMsg>(), "rt/grindid/estimator_status",
        "grindid::msg::dds_::EstimatorStatusV3_");
  check(participant.topic<SourceStatusMsg>(), "rt/grindid/source_status",
        "grindid::msg::dds_::SourceStatusV3_");
  check(participant.topic<SimTruthMsg>(), "rt/grindid/sim_truth",
        "grindid::msg::dds_::SimTruthV2_");
  // Asking again returns the same topic instead of failing on a duplicate.
  EXPECT_EQ(participant.topic<EstimateBatchMsg>(), participant.topic<EstimateBatchMsg>());
}

}  // namespace
}  // namespace grindid::dds
