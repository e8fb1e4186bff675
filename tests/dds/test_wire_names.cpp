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
  EXPECT_EQ(registered_type_name<msg::ContactSampleV2_>(), "grindid::msg::dds_::ContactSampleV2_");
  EXPECT_EQ(registered_type_name<msg::Estimate_>(), "grindid::msg::dds_::Estimate_");
  EXPECT_EQ(registered_type_name<msg::EstimatorStatusV2_>(),
            "grindid::msg::dds_::EstimatorStatusV2_");
  EXPECT_EQ(registered_type_name<msg::SourceStatusV2_>(), "grindid::msg::dds_::SourceStatusV2_");
  EXPECT_EQ(registered_type_name<msg::SimTruth_>(), "grindid::msg::dds_::SimTruth_");
}

TEST(WireNames, KeylessTypes) {
  // No @key: one instance per topic, so KEEP_ALL limits apply to the whole stream.
  EXPECT_FALSE(MessageTraits<msg::ContactSampleV2_>::PubSubType().m_isGetKeyDefined);
  EXPECT_FALSE(MessageTraits<msg::Estimate_>::PubSubType().m_isGetKeyDefined);
}

TEST(WireNames, ParticipantTopicsCarryTheirTypes) {
  load_qos_profiles(default_qos_file());
  Participant participant(ParticipantOptions{test::domains::kWireNames});
  const auto check = [](fdds::Topic* topic, const char* name, const char* type) {
    EXPECT_EQ(topic->get_name(), name);
    EXPECT_EQ(topic->get_type_name(), type);
  };
  check(participant.topic<msg::ContactSampleV2_>(), "rt/grindid/contact_samples",
        "grindid::msg::dds_::ContactSampleV2_");
  check(participant.topic<msg::Estimate_>(), "rt/grindid/estimates",
        "grindid::msg::dds_::Estimate_");
  check(participant.topic<msg::EstimatorStatusV2_>(), "rt/grindid/estimator_status",
        "grindid::msg::dds_::EstimatorStatusV2_");
  check(participant.topic<msg::SourceStatusV2_>(), "rt/grindid/source_status",
        "grindid::msg::dds_::SourceStatusV2_");
  check(participant.topic<msg::SimTruth_>(), "rt/grindid/sim_truth",
        "grindid::msg::dds_::SimTruth_");
  // Asking again returns the same topic instead of failing on a duplicate.
  EXPECT_EQ(participant.topic<msg::Estimate_>(), participant.topic<msg::Estimate_>());
}

}  // namespace
}  // namespace grindid::dds
