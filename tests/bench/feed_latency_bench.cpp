// Sample -> contact model latency as a controller on the same host sees it: subscribes to the
// samples and to rt/grindid/contact_model (the controller's best-effort profile), stamps each on
// arrival with one clock, and prints percentiles of model arrival - sample arrival per seq, over
// the models that arrived (after --skip-s of warm-up). Run by tests/bench/feed_latency.sh.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <thread>
#include <vector>

#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/typed_reader.hpp"
#include "latency_percentile.hpp"
#include "listener_options.hpp"

namespace {

using Clock = std::chrono::steady_clock;

using grindid::bench::percentile;

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Measures sample -> contact model latency (arrival to arrival, one clock)."};
  grindid::bench::ListenerOptions options;
  grindid::bench::add_listener_options(cli, options);
  CLI11_PARSE(cli, argc, argv);

  grindid::dds::load_qos_profiles(options.qos);
  std::mutex mutex;
  std::map<std::uint64_t, Clock::time_point> sample_arrival;
  std::vector<double> latencies_us;
  grindid::dds::Participant participant(grindid::dds::ParticipantOptions{
      options.domain, grindid::dds::kParticipantProfile, "feed-latency"});
  grindid::dds::TypedReader<grindid::dds::ContactBatchMsg> samples(
      participant, grindid::dds::kSamplesReaderProfile,
      [&](const grindid::dds::ContactBatchMsg& batch, const auto&) {
        const auto now = Clock::now();
        std::lock_guard lock(mutex);
        for (std::size_t i = 0; i < batch.points().size(); ++i) {
          sample_arrival.emplace(batch.first_seq() + i, now);
        }
      });
  grindid::dds::TypedReader<grindid::dds::ContactModelMsg> models(
      participant, grindid::dds::kContactModelReaderProfile,
      [&](const grindid::dds::ContactModelMsg& m, const auto&) {
        const auto now = Clock::now();
        std::lock_guard lock(mutex);
        const auto it = sample_arrival.find(m.seq());
        if (it == sample_arrival.end() || m.stamp_s() < options.skip_s) return;
        latencies_us.push_back(std::chrono::duration<double, std::micro>(now - it->second).count());
      });
  std::this_thread::sleep_for(std::chrono::duration<double>(options.seconds));
  std::lock_guard lock(mutex);
  std::printf(
      "samples %zu, models %zu: sample -> model p50 %.0f us, p99 %.0f us, max %.0f us\n",
      sample_arrival.size(), latencies_us.size(), percentile(latencies_us, 0.5),
      percentile(latencies_us, 0.99),
      latencies_us.empty() ? 0.0 : *std::max_element(latencies_us.begin(), latencies_us.end()));
  return latencies_us.empty() ? 1 : 0;
}
