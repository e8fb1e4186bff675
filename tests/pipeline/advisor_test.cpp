// grindid-advisor as a program between real processes: the five-level simulation at 4x real
// time (16 s) through ukf and rls. At its defaults it advises exactly the two levels above
// 2000 W, and the contact model it publishes is valid within 1 s of every contact onset, never
// out of contact. The sample-time rules decide on the data alone; the silence rule runs on the
// wall clock, so the run is paced: at --speed 0 the processes run at whatever relative speeds the
// two cores give them, and an estimator a second behind its source is silent by that rule.
#include <gtest/gtest.h>

#include <csignal>
#include <mutex>
#include <thread>
#include <vector>

#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/simulation_entry.hpp"
#include "grindid/config/yaml_document.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/typed_reader.hpp"
#include "grindid/sim/grinding_simulator.hpp"
#include "pipeline_fixture.hpp"

namespace grindid::pipeline_test {
namespace {

constexpr int kDomain = 195;

// What the test hears of the advisor, from the middleware's threads.
class AdvisorListener {
 public:
  explicit AdvisorListener(int domain)
      : participant_(dds::ParticipantOptions{domain, dds::kParticipantProfile, "advisor-test"}),
        models_(participant_, dds::kContactModelReaderProfile,
                [this](const dds::ContactModelMsg& m, const auto&) {
                  std::lock_guard lock(mutex_);
                  model_list_.push_back(m);
                }),
        advisories_(participant_, dds::kAdvisoriesReaderProfile,
                    [this](const dds::AdvisoryMsg& a, const auto&) {
                      std::lock_guard lock(mutex_);
                      advisory_list_.push_back(a);
                    }) {}

  std::vector<dds::ContactModelMsg> models() const {
    std::lock_guard lock(mutex_);
    return model_list_;
  }
  std::vector<dds::AdvisoryMsg> advisories() const {
    std::lock_guard lock(mutex_);
    return advisory_list_;
  }
  bool wait_for_advisor(std::chrono::milliseconds timeout) {
    return models_.wait_for_writers(1, timeout) && advisories_.wait_for_writers(1, timeout);
  }

 private:
  mutable std::mutex mutex_;
  std::vector<dds::ContactModelMsg> model_list_;
  std::vector<dds::AdvisoryMsg> advisory_list_;
  dds::Participant participant_;
  dds::TypedReader<dds::ContactModelMsg> models_;
  dds::TypedReader<dds::AdvisoryMsg> advisories_;
};

// Sample times at which the simulated tool enters contact.
std::vector<double> contact_onsets(const std::string& config_path) {
  const auto document = config::YamlDocument::load(config_path);
  const config::MappingReader root(document, document.root(), "");
  sim::GrindingSimulator simulator(config::parse_simulation(root.child("simulation")));
  std::vector<double> onsets;
  bool in_contact = false;
  while (auto s = simulator.next()) {
    if (s->in_contact && !in_contact) onsets.push_back(s->time_s);
    in_contact = s->in_contact;
  }
  return onsets;
}

TEST_F(PipelineTest, TheAdvisorAdvisesThePowersAbove2000WAndFeedsAValidModelAfterEachOnset) {
  const std::string sim_config = std::string(GRINDID_CONFIG_DIR) + "/sim.yaml";
  dds::load_qos_profiles(std::string(GRINDID_BIN_DIR) + "/../etc/grindid/qos.xml");
  AdvisorListener listener(kDomain);
  auto& advisor = start("advisor", "grindid-advisor", {}, kDomain);
  ASSERT_TRUE(listener.wait_for_advisor(20s)) << advisor.log();
  auto& ukf = start_estimator(kDomain, "estimator_ukf.yaml",
                              {"--exit-when-finished", "--wait-readers", "1"});
  auto& rls = start_estimator(kDomain, "estimator_rls.yaml",
                              {"--exit-when-finished", "--wait-readers", "1"});
  auto& acquisition = start_sim(kDomain, 3, "4", sim_config);
  ASSERT_EQ(acquisition.wait_or_kill(60s), 0);
  ASSERT_EQ(ukf.wait_or_kill(60s), 0);
  ASSERT_EQ(rls.wait_or_kill(60s), 0);
  std::this_thread::sleep_for(500ms);  // the last models and advisories on their way
  advisor.send(SIGTERM);
  ASSERT_EQ(advisor.wait_or_kill(10s), 0);

  std::vector<double> advised_powers;
  std::string all;
  for (const auto& a : listener.advisories()) {
    all += a.code().to_string() + ": " + a.message().to_string() + "\n";
    if (a.code().to_string() == "power_above_limit") advised_powers.push_back(a.value());
  }
  EXPECT_EQ(advised_powers, (std::vector<double>{2500.0, 3000.0})) << all;
  EXPECT_EQ(listener.advisories().size(), 2u) << all;
  EXPECT_NE(advisor.log().find("advisory power_above_limit"), std::string::npos);

  // A controller's reader (best effort, KEEP_LAST 1) may miss models (it only wants the latest),
  // but of those it gets, one within 1 s of each onset is valid, and none out of contact is.
  const auto models = listener.models();
  ASSERT_GT(models.size(), 1000u);
  for (const double onset : contact_onsets(sim_config)) {
    bool valid_within_1s = false;
    for (const auto& m : models) {
      if (m.stamp_s() >= onset && m.stamp_s() <= onset + 1.0 && m.valid()) valid_within_1s = true;
    }
    EXPECT_TRUE(valid_within_1s) << "onset at " << onset << " s";
  }
  std::size_t out_of_contact = 0;
  for (const auto& m : models) {
    if (m.reason().to_string() == "out_of_contact") {
      ++out_of_contact;
      EXPECT_FALSE(m.valid());
    }
  }
  EXPECT_GT(out_of_contact, 0u);
}

}  // namespace
}  // namespace grindid::pipeline_test
