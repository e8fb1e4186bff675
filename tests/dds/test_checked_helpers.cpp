// create_* failures become DdsErrors that name what failed, instead of nullptr.
#include <gtest/gtest.h>

#include "grindid/dds/error.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/typed_reader.hpp"
#include "grindid/dds/typed_writer.hpp"
#include "test_domains.hpp"

namespace grindid::dds {
namespace {

// Runs body, expecting a DdsError whose message contains every one of parts.
template <class Body>
void expect_error_naming(Body body, std::initializer_list<std::string> parts) {
  try {
    body();
    FAIL() << "no DdsError";
  } catch (const DdsError& error) {
    for (const auto& part : parts) {
      EXPECT_NE(std::string(error.what()).find(part), std::string::npos)
          << "'" << error.what() << "' does not name '" << part << "'";
    }
  }
}

class CheckedHelpers : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { load_qos_profiles(default_qos_file()); }
};

TEST_F(CheckedHelpers, UnknownParticipantProfile) {
  expect_error_naming(
      [] {
        Participant participant(
            ParticipantOptions{test::domains::kCheckedHelpers, "no_such_participant"});
      },
      {"no_such_participant"});
}

TEST_F(CheckedHelpers, DomainOutOfRange) {
  // Fast DDS derives UDP ports from the id; 233 and above do not fit (and Fast DDS 2.9 would
  // exit(1) instead of failing).
  expect_error_naming([] { Participant participant(ParticipantOptions{250}); },
                      {"domain id 250", "0..232"});
  expect_error_naming([] { Participant participant(ParticipantOptions{-1}); }, {"domain id -1"});
}

TEST_F(CheckedHelpers, UnknownWriterAndReaderProfiles) {
  Participant participant(ParticipantOptions{test::domains::kCheckedHelpers});
  expect_error_naming([&] { TypedWriter<ContactBatchMsg> writer(participant, "no_such_writer"); },
                      {"no_such_writer", "rt/grindid/contact_samples"});
  expect_error_naming([&] { TypedReader<EstimateBatchMsg> reader(participant, "no_such_reader"); },
                      {"no_such_reader", "rt/grindid/estimates"});
}

TEST_F(CheckedHelpers, TopicClashNamesTheTopic) {
  Participant participant(ParticipantOptions{test::domains::kCheckedHelpers});
  // A topic's type cannot change: creating one under another type's name must fail clearly.
  participant.topic<ContactBatchMsg>("rt/grindid/test_topic");
  expect_error_naming(
      [&] {
        create_topic_checked(participant.get(), "rt/grindid/test_topic",
                             "grindid::msg::dds_::EstimateV2_");
      },
      {"create_topic", "rt/grindid/test_topic"});
}

}  // namespace
}  // namespace grindid::dds
