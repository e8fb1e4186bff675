// Topic names on the wire and the type support behind each message type.
// Names follow the ROS 2 convention ("rt/" prefix for topics, grindid::msg::dds_::X_ types), so
// ROS 2 tools and other vendors see the same names.
#pragma once

#include "grindid/dds/id_checked_type.hpp"
#include "grindid/dds/messages.hpp"

namespace grindid::dds {

inline constexpr const char* kContactSamplesTopic = "rt/grindid/contact_samples";
inline constexpr const char* kEstimatesTopic = "rt/grindid/estimates";
inline constexpr const char* kEstimatorStatusTopic = "rt/grindid/estimator_status";
inline constexpr const char* kSourceStatusTopic = "rt/grindid/source_status";
inline constexpr const char* kSimTruthTopic = "rt/grindid/sim_truth";
inline constexpr const char* kContactModelTopic = "rt/grindid/contact_model";
inline constexpr const char* kAdvisoriesTopic = "rt/grindid/advisories";

// Maps a message type to its generated type support (single samples and estimates travel only in
// batches: ContactSampleMsg and EstimateMsg have no topic of their own), with the number of ids
// that lead its layout checked on the wire (id_checked_type.hpp), and its default topic.
template <class Msg>
struct MessageTraits;

template <>
struct MessageTraits<ContactBatchMsg> {
  using PubSubType = IdCheckedPubSubType<msg::ContactBatch_PubSubType, 1>;
  static constexpr const char* topic = kContactSamplesTopic;
};
template <>
struct MessageTraits<EstimateBatchMsg> {
  using PubSubType = IdCheckedPubSubType<msg::EstimateBatch_PubSubType, 3>;
  static constexpr const char* topic = kEstimatesTopic;
};
template <>
struct MessageTraits<EstimatorStatusMsg> {
  using PubSubType = IdCheckedPubSubType<msg::EstimatorStatusV3_PubSubType, 3>;
  static constexpr const char* topic = kEstimatorStatusTopic;
};
template <>
struct MessageTraits<SourceStatusMsg> {
  using PubSubType = IdCheckedPubSubType<msg::SourceStatusV3_PubSubType, 2>;
  static constexpr const char* topic = kSourceStatusTopic;
};
template <>
struct MessageTraits<SimTruthMsg> {
  using PubSubType = IdCheckedPubSubType<msg::SimTruthV2_PubSubType, 1>;
  static constexpr const char* topic = kSimTruthTopic;
};
template <>
struct MessageTraits<ContactModelMsg> {
  using PubSubType = IdCheckedPubSubType<msg::ContactModel_PubSubType, 2>;
  static constexpr const char* topic = kContactModelTopic;
};
template <>
struct MessageTraits<AdvisoryMsg> {
  using PubSubType = IdCheckedPubSubType<msg::Advisory_PubSubType, 3>;
  static constexpr const char* topic = kAdvisoriesTopic;
};

}  // namespace grindid::dds
