// Ids longer than the IDL's string<64> are refused on the wire (id_checked_type.hpp): the
// generated code would cut them short, and 65 to 67 characters still fit the type's payload.
#include <gtest/gtest.h>

#include "grindid/dds/id_checked_type.hpp"
#include "grindid/dds/topics.hpp"

namespace grindid::dds {
namespace {

using eprosima::fastrtps::rtps::SerializedPayload_t;

template <class Msg>
SerializedPayload_t serialized(Msg message) {
  typename MessageTraits<Msg>::PubSubType type;
  SerializedPayload_t payload(type.m_typeSize);
  EXPECT_TRUE(type.serialize(&message, &payload));
  return payload;
}

// The CDR of a string of `chars` characters where the first id of a sample is: what a writer of
// an IDL without the bound would send (the generated code here cannot write one).
void lengthen_first_id(SerializedPayload_t& payload, std::uint32_t chars) {
  const std::uint32_t with_nul = chars + 1;
  for (int i = 0; i < 4; ++i) payload.data[4 + i] = static_cast<unsigned char>(with_nul >> (8 * i));
}

TEST(IdCheckedType, AnIdOfSixtyFourFitsAndOneCharacterMoreIsRefused) {
  ContactBatchMsg batch;
  batch.source_id(std::string(64, 's'));
  auto payload = serialized(batch);
  ASSERT_EQ(payload.data[1], 1);  // little-endian CDR, as the test below patches it
  EXPECT_TRUE(leading_ids_fit(payload, 1, kMaxIdLength));
  lengthen_first_id(payload, 65);
  EXPECT_FALSE(leading_ids_fit(payload, 1, kMaxIdLength));

  // Through the type support the readers use: the sample is not delivered, and counted.
  typename MessageTraits<ContactBatchMsg>::PubSubType type;
  ContactBatchMsg out;
  const auto refused_before = refused_for_long_ids();
  EXPECT_FALSE(type.deserialize(&payload, &out));
  EXPECT_EQ(refused_for_long_ids(), refused_before + 1);
}

TEST(IdCheckedType, EveryLeadingIdIsChecked) {
  EstimateBatchMsg estimate;
  estimate.estimator_id("ukf-1");
  estimate.algorithm("ukf");
  estimate.source_id(std::string(64, 'x'));
  estimate.epoch(7);
  auto payload = serialized(estimate);
  EXPECT_TRUE(leading_ids_fit(payload, 3, kMaxIdLength));
  EXPECT_FALSE(leading_ids_fit(payload, 3, 63));  // the third id is 64 long
  EXPECT_TRUE(leading_ids_fit(payload, 2, 63));
  typename MessageTraits<EstimateBatchMsg>::PubSubType type;
  EstimateBatchMsg out;
  ASSERT_TRUE(type.deserialize(&payload, &out));
  EXPECT_EQ(out.source_id().size(), 64u);
  EXPECT_EQ(out.epoch(), 7u);
}

TEST(IdCheckedType, APayloadTooShortForItsIdsIsRefused) {
  SourceStatusMsg status;
  status.source_id("sim-7");
  status.source_kind("sim");
  auto payload = serialized(status);
  payload.length = 4 + 4 + 3;  // cut inside the first id
  EXPECT_FALSE(leading_ids_fit(payload, 2, kMaxIdLength));
  payload.length = 2;
  EXPECT_FALSE(leading_ids_fit(payload, 1, kMaxIdLength));
}

}  // namespace
}  // namespace grindid::dds
