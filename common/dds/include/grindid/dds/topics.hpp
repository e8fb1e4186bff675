// Topic names on the wire and the type support behind each message type.
// Names follow the ROS 2 convention ("rt/" prefix for topics, grindid::msg::dds_::X_ types), so
// ROS 2 tools and other vendors see the same names.
#pragma once

#include "grindid/dds/messages.hpp"

namespace grindid::dds {

inline constexpr const char* kContactSamplesTopic = "rt/grindid/contact_samples";
inline constexpr const char* kEstimatesTopic = "rt/grindid/estimates";
inline constexpr const char* kEstimatorStatusTopic = "rt/grindid/estimator_status";
inline constexpr const char* kSourceStatusTopic = "rt/grindid/source_status";
inline constexpr const char* kSimTruthTopic = "rt/grindid/sim_truth";

// Maps a message type to its generated type support and its default topic.
template <class Msg>
struct MessageTraits;

template <>
struct MessageTraits<ContactSampleMsg> {
  using PubSubType = msg::ContactSampleV3_PubSubType;
  static constexpr const char* topic = kContactSamplesTopic;
};
template <>
struct MessageTraits<EstimateMsg> {
  using PubSubType = msg::EstimateV2_PubSubType;
  static constexpr const char* topic = kEstimatesTopic;
};
template <>
struct MessageTraits<EstimatorStatusMsg> {
  using PubSubType = msg::EstimatorStatusV3_PubSubType;
  static constexpr const char* topic = kEstimatorStatusTopic;
};
template <>
struct MessageTraits<SourceStatusMsg> {
  using PubSubType = msg::SourceStatusV3_PubSubType;
  static constexpr const char* topic = kSourceStatusTopic;
};
template <>
struct MessageTraits<SimTruthMsg> {
  using PubSubType = msg::SimTruthV2_PubSubType;
  static constexpr const char* topic = kSimTruthTopic;
};

}  // namespace grindid::dds
