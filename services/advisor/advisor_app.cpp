#include "advisor_app.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>

#include "grindid/advisor/advisor.hpp"
#include "grindid/advisor/contact_model_feed.hpp"
#include "grindid/config/duration.hpp"
#include "grindid/dds/batch_readers.hpp"
#include "grindid/dds/data_waiter.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/typed_reader.hpp"
#include "grindid/dds/typed_writer.hpp"
#include "wire_conversions.hpp"

namespace grindid::advisor_service {
namespace {

using Clock = std::chrono::steady_clock;

// Bounds one round of taking so advisories and stop requests are handled under a continuous stream.
constexpr std::size_t kMaxBatch = 512;
// How often the stop's wait for the advisories' acknowledgements says how long it has waited.
constexpr std::chrono::milliseconds kStopAckProgress{1000};

void log_advisory(const advisor::Advisory& a) {
  const auto level = a.severity == advisor::Severity::kAlarm     ? spdlog::level::err
                     : a.severity == advisor::Severity::kWarning ? spdlog::level::warn
                                                                 : spdlog::level::info;
  spdlog::log(level, "advisory {} [{} epoch {} at {:.3f} s{}{}]: {}", a.code, a.source_id, a.epoch,
              a.stamp_s, a.estimator_id.empty() ? "" : ", ", a.estimator_id, a.message);
}

}  // namespace

void AdvisorApp::wait_for_advisories_acknowledged(dds::TypedWriter<dds::AdvisoryMsg>& advisories) {
  // The recorder is stopped after the advisor (grindid-launch's service role) and the advisories
  // go with this writer: give the readers their last ones, bounded (stop_ack_timeout_s).
  const auto started = Clock::now();
  const auto give_up_at = started + config::milliseconds_from_seconds(options_.stop_ack_timeout_s);
  const auto waited_ms = [&] {
    return std::chrono::duration_cast<std::chrono::milliseconds>(Clock::now() - started).count();
  };
  for (;;) {
    const auto left =
        std::chrono::duration_cast<std::chrono::milliseconds>(give_up_at - Clock::now());
    if (advisories.wait_for_acknowledgments(
            std::max(std::chrono::milliseconds(0), std::min(left, kStopAckProgress)))) {
      if (waited_ms() >= kStopAckProgress.count()) {
        spdlog::info("advisor stopping: the advisories were acknowledged after {} ms", waited_ms());
      }
      return;
    }
    if (Clock::now() >= give_up_at) break;
    spdlog::info(
        "advisor stopping: {} ms waiting for {} reader(s) to acknowledge the advisories "
        "(at most {:g} s)",
        waited_ms(), advisories.matched_readers(), options_.stop_ack_timeout_s);
  }
  spdlog::warn(
      "advisor stopping: not every reader acknowledged the advisories within {} ms ({} "
      "matched): a reader that was behind misses the last ones",
      waited_ms(), advisories.matched_readers());
}

AdvisorApp::AdvisorApp(AdvisorOptions options, const app::StopSignal& signal)
    : options_(std::move(options)), signal_(signal) {}

int AdvisorApp::run() {
  advisor::Advisor advisor(options_.rules);
  advisor::ContactModelFeed feed(options_.rules.feed, options_.rules.validity);

  dds::load_qos_profiles(options_.qos_file);
  dds::Participant participant(
      dds::ParticipantOptions{options_.domain_id, options_.participant_profile, "grindid-advisor"});
  dds::TypedWriter<dds::ContactModelMsg> models(participant, dds::kContactModelWriterProfile);
  dds::TypedWriter<dds::AdvisoryMsg> advisories(participant, dds::kAdvisoriesWriterProfile);
  dds::ContactSampleReader samples(participant, dds::kSamplesReaderProfile);
  dds::EstimateReader estimates(participant, dds::kEstimatesReaderProfile);
  dds::TypedReader<dds::SourceStatusMsg> sources(participant, dds::kSourceStatusReaderProfile);
  dds::DataWaiter waiter;
  waiter.watch(samples.get());
  waiter.watch(estimates.get());
  waiter.watch(sources.get());
  spdlog::info("advisor on domain {}, QoS {}: feed from {}, power limit {} W", options_.domain_id,
               options_.qos_file,
               options_.rules.feed.estimator_id.empty() ? std::string("the best-fitting estimator")
                                                        : options_.rules.feed.estimator_id,
               options_.rules.power.limit_w);

  Clock::time_point taken_at = Clock::now();
  std::uint64_t published_models = 0;
  std::uint64_t published_advisories = 0;
  const auto on_sample = [&](const dds::ContactSampleMsg& s, const auto&) {
    advisor.on_sample(to_sample_input(s), taken_at);
  };
  const auto on_answer = [&](const advisor::EstimateInput& input) {
    advisor.on_estimate(input, taken_at);
    if (const auto model = feed.on_estimate(input)) {
      // KEEP_LAST 1: never blocks; a slow controller only misses models it would not use.
      models.write(to_message(*model));
      ++published_models;
    }
  };
  const auto on_estimate = [&](const dds::EstimateMsg& e, const auto&) {
    on_answer(to_estimate_input(e));
  };
  // Out of contact an estimator answers with skipped runs: for the feed (an invalid model, out of
  // contact) and the rules (it is not silent) each run is the answer to its last sample.
  const auto on_skipped = [&](const dds::EstimateBatchMsg& batch, const dds::SkippedRunMsg& run,
                              const auto&) { on_answer(to_estimate_input(batch, run)); };
  const auto on_source_status = [&](const dds::SourceStatusMsg& s, const auto&) {
    advisor.on_source_status(to_source_status_input(s), taken_at);
  };
  const auto keep_waiting = [this] { return !stop_requested(); };
  const auto started = Clock::now();
  const auto deadline = started + config::milliseconds_from_seconds(options_.exit_after_s);
  while (!stop_requested() && (options_.exit_after_s <= 0.0 || Clock::now() < deadline)) {
    waiter.wait(std::chrono::milliseconds(100));
    taken_at = Clock::now();
    sources.take(on_source_status);
    // Samples first (an estimate takes the power of its sample), then the estimates, then the
    // samples that came meanwhile: the silence rule compares arrival times with the clock, and
    // a long batch of estimates must not make the source look silent. One clock read per batch.
    const auto drain = [&](const auto& take_some) {
      do {
        taken_at = Clock::now();
      } while (take_some() >= kMaxBatch && !stop_requested());
    };
    const auto take_samples = [&] { return samples.take(on_sample, kMaxBatch); };
    drain(take_samples);
    drain([&] { return estimates.take(on_estimate, on_skipped, kMaxBatch); });
    drain(take_samples);
    advisor.check(Clock::now());
    for (const auto& a : advisor.take()) {
      log_advisory(a);
      if (!advisories.write(to_message(a), keep_waiting)) break;
      ++published_advisories;
    }
  }
  wait_for_advisories_acknowledged(advisories);
  spdlog::info("advisor stopping: {} contact models and {} advisories published", published_models,
               published_advisories);
  return 0;
}

}  // namespace grindid::advisor_service
