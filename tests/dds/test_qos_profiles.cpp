// configs/qos.xml loads and gives every topic role the QoS of the design.
#include <gtest/gtest.h>

#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fstream>

#include "grindid/dds/error.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "support/scratch_dir.hpp"
#include "test_domains.hpp"

namespace grindid::dds {
namespace {

using fdds::DataReaderQos;
using fdds::DataWriterQos;

class QosProfiles : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { load_qos_profiles(default_qos_file()); }
  void SetUp() override {
    participant_ = std::make_unique<Participant>(ParticipantOptions{test::domains::kQosProfiles});
  }

  DataWriterQos writer(const char* profile) {
    DataWriterQos qos;
    EXPECT_EQ(participant_->publisher()->get_datawriter_qos_from_profile(profile, qos),
              ReturnCode::RETCODE_OK)
        << profile;
    return qos;
  }
  DataReaderQos reader(const char* profile) {
    DataReaderQos qos;
    EXPECT_EQ(participant_->subscriber()->get_datareader_qos_from_profile(profile, qos),
              ReturnCode::RETCODE_OK)
        << profile;
    return qos;
  }

  std::unique_ptr<Participant> participant_;
};

double heartbeat_s(const DataWriterQos& qos) {
  return qos.reliable_writer_qos().times.heartbeatPeriod.to_ns() * 1e-9;
}

// What every KEEP_ALL history must hold for several seconds of a 512 Hz stream.
constexpr int kMinKeepAllSamples = 5 * 512;

// The samples history outlives an outage of a reader: 60 s of a 512 Hz stream (the XML's value;
// grindid-acquisition sizes it from service.history_s and the stream's rate).
constexpr int kMinSamplesHistory = 60 * 512;
// Batches a samples or estimates reader may hold before the writer keeps the rest.
constexpr int kMaxReaderBacklog = 1024;

TEST_F(QosProfiles, NoProfileUsesDataSharing) {
  // Bounded types would get Fast DDS's data-sharing delivery by default (qos.xml says why not).
  for (const char* profile :
       {kSamplesWriterProfile, kEstimatesWriterProfile, kEstimatorStatusWriterProfile,
        kSourceStatusWriterProfile, kSimTruthWriterProfile}) {
    EXPECT_EQ(writer(profile).data_sharing().kind(), fdds::OFF) << profile;
  }
  for (const char* profile :
       {kSamplesReaderProfile, kEstimatesReaderProfile, kEstimatorStatusReaderProfile,
        kSourceStatusReaderProfile, kSimTruthReaderProfile}) {
    EXPECT_EQ(reader(profile).data_sharing().kind(), fdds::OFF) << profile;
  }
}

TEST_F(QosProfiles, SamplesAreReliableKeepLastTransientLocalWithFastHeartbeat) {
  const auto w = writer(kSamplesWriterProfile);
  EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  // KEEP_LAST: a reader that does not acknowledge cannot block the writer (configs/qos.xml).
  EXPECT_EQ(w.history().kind, fdds::KEEP_LAST_HISTORY_QOS);
  EXPECT_GE(w.history().depth, kMinSamplesHistory);
  EXPECT_EQ(w.resource_limits().max_samples, w.history().depth);
  // A restarted logger or a late estimator receives what it missed.
  EXPECT_EQ(w.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  // The 3 s default heartbeat throttles KEEP_ALL writers to ~3.4 k/s.
  EXPECT_NEAR(heartbeat_s(w), 0.010, 1e-9);
  EXPECT_GE(w.resource_limits().max_samples, kMinSamplesHistory);
  EXPECT_EQ(w.resource_limits().max_samples_per_instance, w.resource_limits().max_samples);

  const auto r = reader(kSamplesReaderProfile);
  EXPECT_EQ(r.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(r.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(r.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  // A short backlog per reader: Fast DDS searches the reader's history for every arrival, so
  // the writer keeps what a reader behind has not room for (configs/qos.xml).
  EXPECT_LE(r.resource_limits().max_samples, kMaxReaderBacklog);
  // Batches of up to 256 samples: allocated at the size each needs, not the largest.
  EXPECT_EQ(w.endpoint().history_memory_policy,
            eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE);
  EXPECT_EQ(r.endpoint().history_memory_policy,
            eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE);
}

TEST_F(QosProfiles, EstimatesAreReliableKeepAllTransientLocal) {
  const auto w = writer(kEstimatesWriterProfile);
  EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(w.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(w.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_NEAR(heartbeat_s(w), 0.010, 1e-9);
  EXPECT_GE(w.resource_limits().max_samples, kMinKeepAllSamples);

  const auto r = reader(kEstimatesReaderProfile);
  EXPECT_EQ(r.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(r.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(r.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_LE(r.resource_limits().max_samples, kMaxReaderBacklog);
  EXPECT_EQ(w.endpoint().history_memory_policy,
            eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE);
  EXPECT_EQ(r.endpoint().history_memory_policy,
            eprosima::fastrtps::rtps::DYNAMIC_REUSABLE_MEMORY_MODE);
}

TEST_F(QosProfiles, StatusTopicsKeepTheLatestTransientLocal) {
  for (const char* profile : {kEstimatorStatusWriterProfile, kSourceStatusWriterProfile}) {
    const auto w = writer(profile);
    EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS) << profile;
    EXPECT_EQ(w.history().kind, fdds::KEEP_LAST_HISTORY_QOS) << profile;
    EXPECT_EQ(w.history().depth, 1) << profile;
    EXPECT_EQ(w.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS) << profile;
  }
  for (const char* profile : {kEstimatorStatusReaderProfile, kSourceStatusReaderProfile}) {
    const auto r = reader(profile);
    EXPECT_EQ(r.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS) << profile;
    EXPECT_EQ(r.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS) << profile;
    // Several writers share the keyless instance: a depth of 1 would overwrite one with another.
    EXPECT_GT(r.history().depth, 1) << profile;
  }
}

// A rare message lost on its way is repaired after the writer's next heartbeat: with the 3 s
// default a lost FINISHED made the advisor call a finished source silent, and a lost advisory
// went with the advisor's writer at its stop before the logger had it. An estimator waits for its
// final status's acknowledgement as it exits.
TEST_F(QosProfiles, RareButAwaitedMessagesAreRepairedWithinATenthOfASecond) {
  for (const char* profile :
       {kSourceStatusWriterProfile, kAdvisoriesWriterProfile, kEstimatorStatusWriterProfile}) {
    EXPECT_NEAR(heartbeat_s(writer(profile)), 0.100, 1e-9) << profile;
  }
}

TEST_F(QosProfiles, TruthIsReliableKeepAllTransientLocal) {
  const auto w = writer(kSimTruthWriterProfile);
  EXPECT_EQ(w.reliability().kind, fdds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(w.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(w.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
  const auto r = reader(kSimTruthReaderProfile);
  EXPECT_EQ(r.history().kind, fdds::KEEP_ALL_HISTORY_QOS);
  EXPECT_EQ(r.durability().kind, fdds::TRANSIENT_LOCAL_DURABILITY_QOS);
}

TEST_F(QosProfiles, ParticipantProfileDropsADeadPeerWithinTwoSeconds) {
  fdds::DomainParticipantQos qos;
  ASSERT_EQ(fdds::DomainParticipantFactory::get_instance()->get_participant_qos_from_profile(
                kParticipantProfile, qos),
            ReturnCode::RETCODE_OK);
  const auto& discovery = qos.wire_protocol().builtin.discovery_config;
  const double lease_s = discovery.leaseDuration.to_ns() * 1e-9;
  const double announcement_s = discovery.leaseDuration_announcementperiod.to_ns() * 1e-9;
  EXPECT_LE(lease_s, 2.0);
  // Several announcements per lease, so a late or lost one does not drop a live peer.
  EXPECT_LE(announcement_s * 4, lease_s);
  EXPECT_GT(announcement_s, 0.0);
}

TEST_F(QosProfiles, LoadingTheSameFileTwiceIsHarmless) {
  EXPECT_NO_THROW(load_qos_profiles(default_qos_file()));
}

TEST(QosFile, MissingFileIsNamed) {
  try {
    load_qos_profiles("/nonexistent/qos.xml");
    FAIL() << "no error";
  } catch (const DdsError& error) {
    EXPECT_NE(std::string(error.what()).find("/nonexistent/qos.xml"), std::string::npos);
  }
}

TEST(QosFile, MalformedFileIsNamed) {
  const std::string path = grindid::test::process_scratch_dir().file("grindid_bad_qos.xml");
  std::ofstream(path) << "<dds><profiles><data_writer profile_name=\"x\"><qos>";
  try {
    load_qos_profiles(path);
    FAIL() << "no error";
  } catch (const DdsError& error) {
    EXPECT_NE(std::string(error.what()).find(path), std::string::npos) << error.what();
  }
}

TEST(QosFile, ResolutionOrderIsCliConfigEnvironmentDefault) {
  ::unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
  EXPECT_EQ(resolve_qos_file("cli.xml", "config.xml"), "cli.xml");
  EXPECT_EQ(resolve_qos_file("", "config.xml"), "config.xml");
  EXPECT_EQ(resolve_qos_file("", ""), default_qos_file());
  ::setenv("FASTRTPS_DEFAULT_PROFILES_FILE", "env.xml", 1);
  EXPECT_EQ(resolve_qos_file("", ""), "env.xml");
  EXPECT_EQ(resolve_qos_file("", "config.xml"), "config.xml");
  ::unsetenv("FASTRTPS_DEFAULT_PROFILES_FILE");
}

TEST(QosFile, BuildTreeFindsItsCopyLikeAnInstallDoes) {
  EXPECT_EQ(default_qos_file(), GRINDID_EXPECTED_QOS_FILE);
  const auto path = qos_search_path();
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(path[1], "/etc/grindid/qos.xml");
}

}  // namespace
}  // namespace grindid::dds
