// The real grindid-logger recording rt/grindid/advisories from a writer in this test: advisories
// published before it started (TRANSIENT_LOCAL) and after, each stored once; invalid ones refused,
// counted and logged; a restarted logger hearing the same history again stores nothing twice.
#include <gtest/gtest.h>

#include <csignal>
#include <limits>
#include <thread>

#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/typed_writer.hpp"
#include "grindid/store/store_reader.hpp"
#include "pipeline_fixture.hpp"

namespace grindid::pipeline_test {
namespace {

constexpr int kDomain = 197;

dds::AdvisoryMsg advisory(const std::string& code, double stamp_s, double value,
                          const std::string& estimator = "") {
  dds::AdvisoryMsg a;
  a.source_id("sim-3");
  a.epoch(1766250000123456ULL);
  a.estimator_id(estimator);
  a.code(code);
  a.stamp_s(stamp_s);
  a.severity("warning");
  a.message("in contact at " + std::to_string(value) + " W, above the 2000 W limit");
  a.value(value);
  a.reference(0.0);
  a.limit(2000.0);
  return a;
}

// The rows the file holds now (the logger may be writing it).
std::vector<store::AdvisoryRow> stored_advisories(const std::string& db) {
  try {
    return store::open_store_reader(db)->read_advisories({});
  } catch (const store::StoreError&) {
    return {};  // not created yet
  }
}

bool wait_for_stored(const std::string& db, std::size_t count, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (stored_advisories(db).size() < count) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(50ms);
  }
  return true;
}

TEST_F(PipelineTest, TheLoggerStoresValidAdvisoriesOnceAndRefusesAndCountsTheRest) {
  dds::load_qos_profiles(std::string(GRINDID_BIN_DIR) + "/../etc/grindid/qos.xml");
  dds::Participant participant(dds::ParticipantOptions{kDomain, dds::kParticipantProfile, "adv"});
  dds::TypedWriter<dds::AdvisoryMsg> writer(participant, dds::kAdvisoriesWriterProfile);
  // Before the logger runs: it gets these from the writer's history.
  writer.write(advisory("power_above_limit", 8.25, 2500.0));
  writer.write(advisory("power_above_limit", 8.25, 2500.0));  // the same again: a duplicate
  auto hostile = advisory("power_above_limit", std::numeric_limits<double>::quiet_NaN(), 1.0);
  writer.write(hostile);
  hostile = advisory("", 1.0, 1.0);
  writer.write(hostile);
  hostile = advisory("power_above_limit", 2.0, 1.0);
  hostile.severity("panic");
  writer.write(hostile);

  const std::string db = scratch("advisories.db");
  auto& logger = start_logger(kDomain, db);
  ASSERT_TRUE(writer.wait_for_readers(1, 20s)) << logger.log();
  writer.write(advisory("power_above_limit", 10.5, 3000.0));
  writer.write(advisory("stiffness_drift", 10.75, 1.9e4, "ukf-1"));
  ASSERT_TRUE(wait_for_stored(db, 3, 20s)) << logger.log();
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(10s), 0) << logger.log();

  const auto rows = stored_advisories(db);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0].stamp_s, 8.25);
  EXPECT_EQ(rows[0].value, 2500.0);
  EXPECT_EQ(rows[0].estimator_id, "");
  EXPECT_EQ(rows[0].limit, 2000.0);
  EXPECT_EQ(rows[1].value, 3000.0);
  EXPECT_EQ(rows[2].code, "stiffness_drift");
  EXPECT_EQ(rows[2].estimator_id, "ukf-1");
  EXPECT_EQ(rows[2].severity, "warning");
  const std::string log = logger.log();
  for (const char* reason :
       {"(non-finite stamp_s)", "(empty code)", "(unknown severity 'panic')"}) {
    EXPECT_NE(log.find(reason), std::string::npos) << reason << "\n" << log;
  }
  EXPECT_NE(log.find("3 advisories) in"), std::string::npos) << log;  // the final line
  EXPECT_NE(log.find("3 advisories refused"), std::string::npos) << log;
  {
    const auto runs = store::open_store_reader(db)->list_runs();
    ASSERT_EQ(runs.size(), 1u);
    EXPECT_EQ(runs[0].advisories_stored, 3);
    EXPECT_EQ(runs[0].duplicates_ignored, 1);
  }

  // A restarted logger hears the whole history again: every advisory is a duplicate.
  // (Under another name: the fixture appends a reused name's log to the first run's.)
  auto& restarted = start("logger-restarted", "grindid-logger",
                          {"--config", test_config("logger_fast.yaml"), "--db", db}, kDomain);
  ASSERT_TRUE(restarted.wait_for_log("duplicate ignored in advisories", 20s)) << restarted.log();
  ASSERT_TRUE(restarted.wait_for_log("(4 so far)", 10s)) << restarted.log();
  restarted.send(SIGTERM);
  ASSERT_EQ(restarted.wait_or_kill(10s), 0) << restarted.log();
  EXPECT_EQ(stored_advisories(db).size(), 3u);
  const auto runs = store::open_store_reader(db)->list_runs();
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[1].advisories_stored, 0);
  EXPECT_EQ(runs[1].duplicates_ignored, 4);
}

}  // namespace
}  // namespace grindid::pipeline_test
