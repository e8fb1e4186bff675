// A small stand-in for running estimators and a source, for the grindid-monitor tests: publishes
// EstimateBatch_ and EstimatorStatusV3_ for a few estimators and SourceStatusV3_ for one source.
// One estimator can be made to leave the domain shortly after a reader has seen it.
#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

#include "grindid/dds/batches.hpp"
#include "grindid/dds/messages.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/typed_writer.hpp"

namespace {

namespace gd = grindid::dds;  // plain "dds" would clash with Fast DDS's global ::dds
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

struct FakeEstimator {
  std::string id;
  std::string algorithm;
  std::unique_ptr<gd::TypedWriter<gd::EstimateBatchMsg>> estimates;
  std::unique_ptr<gd::TypedWriter<gd::EstimatorStatusMsg>> status;
  std::uint64_t published = 0;
};

// The monitor names the stream sim-t@abcdef (the epoch's last 6 hex digits).
constexpr std::uint64_t kEpoch = 0x1234abcdef;

void publish_estimate(FakeEstimator& e, const std::string& source, std::uint64_t seq) {
  gd::EstimateMsg m;
  m.estimator_id(e.id);
  m.algorithm(e.algorithm);
  m.source_id(source);
  m.epoch(kEpoch);
  m.seq(seq);
  m.stamp_s(static_cast<double>(seq) / 512.0);
  m.stiffness(1.64e4 + static_cast<double>(seq % 10));
  m.damping(222.2);
  m.exponent(1.0);
  m.stiffness_sd(12.0);
  m.damping_sd(1.5);
  m.flags(1);
  e.estimates->try_write(gd::batch_of(m));
  ++e.published;
}

void publish_status(FakeEstimator& e) {
  gd::EstimatorStatusMsg m;
  m.estimator_id(e.id);
  m.algorithm(e.algorithm);
  m.updates(e.published);
  m.samples_received(e.published);
  m.rejected(3);
  m.repaired(1);
  m.reopened(2);
  m.config_summary(e.algorithm + " (test publisher)");
  e.status->try_write(m);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"publishes fake estimator and source traffic for the grindid-monitor tests"};
  int domain = 80;
  double duration_s = 10.0;
  double rate_hz = 200.0;
  std::vector<std::string> ids = {"ukf-t:ukf", "rls-t:rls"};
  std::string vanishing;
  double vanish_after_s = 0.5;
  cli.add_option("--domain", domain)->required();
  cli.add_option("--duration", duration_s, "seconds to publish");
  cli.add_option("--rate", rate_hz, "estimates per second per estimator");
  cli.add_option("--estimator", ids, "ID:ALGORITHM (repeatable)");
  cli.add_option("--vanish", vanishing, "ID:ALGORITHM of an estimator that leaves the domain");
  cli.add_option("--vanish-after", vanish_after_s,
                 "seconds after a monitor matched it that the vanishing estimator leaves");
  CLI11_PARSE(cli, argc, argv);

  try {
    gd::load_qos_profiles(gd::default_qos_file());
    gd::ParticipantOptions options;
    options.domain_id = domain;
    options.name = "monitor-test-publisher";
    gd::Participant participant(options);
    auto make = [&](const std::string& spec) {
      FakeEstimator e;
      const auto colon = spec.find(':');
      e.id = spec.substr(0, colon);
      e.algorithm = colon == std::string::npos ? "ukf" : spec.substr(colon + 1);
      e.estimates = std::make_unique<gd::TypedWriter<gd::EstimateBatchMsg>>(
          participant, gd::kEstimatesWriterProfile);
      e.status = std::make_unique<gd::TypedWriter<gd::EstimatorStatusMsg>>(
          participant, gd::kEstimatorStatusWriterProfile);
      return e;
    };
    std::vector<FakeEstimator> estimators;
    for (const auto& spec : ids) estimators.push_back(make(spec));
    std::optional<FakeEstimator> leaver;
    if (!vanishing.empty()) leaver = make(vanishing);
    gd::TypedWriter<gd::SourceStatusMsg> source(participant, gd::kSourceStatusWriterProfile);
    // Advisories before any reader is there: the monitor gets them from the writer's history.
    gd::TypedWriter<gd::AdvisoryMsg> advisories(participant, gd::kAdvisoriesWriterProfile);
    const auto advise = [&](const char* code, const char* severity, const char* estimator) {
      gd::AdvisoryMsg a;
      a.source_id("sim-t");
      a.epoch(kEpoch);
      a.estimator_id(estimator);
      a.code(code);
      a.severity(severity);
      a.message(std::string(code) + " from the test publisher");
      a.stamp_s(1.5);
      advisories.try_write(a);
    };
    advise("power_above_limit", "warning", "");
    advise("estimator_silent", "alarm", "rls-t");
    advise("not_a_rule", "urgent", "");  // invalid: the monitor counts and skips it

    const auto start = Clock::now();
    std::optional<Clock::time_point> leaver_seen;
    const auto period = std::chrono::duration<double>(1.0 / rate_hz);
    std::uint64_t seq = 0;
    auto next = start;
    while (Clock::now() - start < std::chrono::duration<double>(duration_s)) {
      for (auto& e : estimators) publish_estimate(e, "sim-t", seq);
      if (leaver && leaver->estimates) {
        publish_estimate(*leaver, "sim-t", seq);
        if (!leaver_seen && leaver->estimates->matched_readers() > 0) leaver_seen = Clock::now();
        if (leaver_seen &&
            Clock::now() - *leaver_seen > std::chrono::duration<double>(vanish_after_s)) {
          leaver->estimates.reset();  // its writers leave: readers see them unmatched
          leaver->status.reset();
          std::cerr << "test publisher: " << leaver->id << " left the domain\n";
        }
      }
      if (seq % static_cast<std::uint64_t>(rate_hz / 5.0 + 1) == 0) {
        for (auto& e : estimators) publish_status(e);
        if (leaver && leaver->status) publish_status(*leaver);
        gd::SourceStatusMsg s;
        s.source_id("sim-t");
        s.epoch(kEpoch);
        s.source_kind("sim");
        s.state(gd::msg::SOURCE_RUNNING);
        s.samples_published(seq);
        s.rate_hz(512.0);
        s.in_contact(true);
        s.power_setpoint_w(1500.0);
        source.try_write(s);
      }
      ++seq;
      next += std::chrono::duration_cast<Clock::duration>(period);
      std::this_thread::sleep_until(next);
    }
    for (auto& e : estimators) {
      e.estimates.reset();
      e.status.reset();
    }
    leaver.reset();
  } catch (const std::exception& e) {
    std::cerr << "test publisher: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
