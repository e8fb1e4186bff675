// Sample -> estimate latency as a reader on the same host sees it: subscribes to the samples and
// to rt/grindid/estimates, stamps each on arrival with one clock (std::steady_clock), and prints
// per estimator the percentiles of estimate arrival - sample arrival of the same (source_id, epoch,
// seq), leaving out the first --skip-s of sample time (start-up), after --seconds or at SIGTERM.
// Keyed by source too: several cells may share the domain (tests/bench/scale.sh). Run by
// tests/bench/pipeline.sh and scale.sh at --speed 1; a benchmark, not a test.
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <tuple>
#include <vector>

#include "grindid/app/stop_signal.hpp"
#include "grindid/dds/messages.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/typed_reader.hpp"
#include "latency_percentile.hpp"
#include "listener_options.hpp"

namespace {

namespace gdds = grindid::dds;
using Clock = std::chrono::steady_clock;
using SampleKey = std::tuple<std::string, std::uint64_t, std::uint64_t>;  // source, epoch, seq

struct EstimatorLatencies {
  std::vector<double> latencies_us;
  std::size_t without_sample = 0;  // the listener never saw the sample it answers
  // Samples answered out of contact by skipped runs: no estimate, no sample time, so not in the
  // latencies (which are those of the estimates, the answers a controller waits for).
  std::uint64_t skipped_in_runs = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Measures sample -> estimate latency (arrival to arrival, one clock)."};
  grindid::bench::ListenerOptions options;
  grindid::bench::add_listener_options(cli, options);
  CLI11_PARSE(cli, argc, argv);

  gdds::load_qos_profiles(options.qos);
  std::mutex mutex;
  std::map<SampleKey, Clock::time_point> sample_arrival;
  std::map<std::string, EstimatorLatencies> by_estimator;
  gdds::Participant participant(
      gdds::ParticipantOptions{options.domain, gdds::kParticipantProfile, "estimate-latency"});
  gdds::TypedReader<gdds::ContactBatchMsg> samples(
      participant, gdds::kSamplesReaderProfile, [&](const gdds::ContactBatchMsg& b, const auto&) {
        const auto now = Clock::now();
        const auto source = b.source_id().to_string();
        std::lock_guard lock(mutex);
        for (std::size_t i = 0; i < b.points().size(); ++i) {
          sample_arrival.emplace(SampleKey{source, b.epoch(), b.first_seq() + i}, now);
        }
      });
  gdds::TypedReader<gdds::EstimateBatchMsg> estimates(
      participant, gdds::kEstimatesReaderProfile,
      [&](const gdds::EstimateBatchMsg& batch, const auto&) {
        const auto now = Clock::now();
        const auto source = batch.source_id().to_string();
        std::lock_guard lock(mutex);
        auto& mine = by_estimator[batch.estimator_id().to_string()];
        for (const auto& run : batch.skipped()) mine.skipped_in_runs += run.count();
        for (const auto& e : batch.estimates()) {
          if (e.stamp_s() < options.skip_s) continue;
          const auto it = sample_arrival.find(SampleKey{source, batch.epoch(), e.seq()});
          if (it == sample_arrival.end()) {
            ++mine.without_sample;
            continue;
          }
          mine.latencies_us.push_back(
              std::chrono::duration<double, std::micro>(now - it->second).count());
        }
      });
  const grindid::app::StopSignal stop;
  stop.wait_for(std::chrono::milliseconds(static_cast<long long>(options.seconds * 1000)));
  std::lock_guard lock(mutex);
  std::printf("samples %zu\n", sample_arrival.size());
  for (auto& [id, mine] : by_estimator) {
    std::sort(mine.latencies_us.begin(), mine.latencies_us.end());
    const auto& v = mine.latencies_us;
    std::printf(
        "estimator %s: estimates %zu, without their sample %zu, skipped in runs %llu, sample -> "
        "estimate us: p50 %.0f p99 %.0f max %.0f\n",
        id.c_str(), v.size(), mine.without_sample,
        static_cast<unsigned long long>(mine.skipped_in_runs),
        grindid::bench::sorted_percentile(v, 0.5), grindid::bench::sorted_percentile(v, 0.99),
        v.empty() ? 0.0 : v.back());
  }
  return by_estimator.empty() ? 1 : 0;
}
