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

namespace {

using Clock = std::chrono::steady_clock;

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[i];
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Measures sample -> contact model latency (arrival to arrival, one clock)."};
  int domain = 0;
  std::string qos;
  double seconds = 10.0;
  double skip_s = 1.0;
  cli.add_option("--domain", domain, "DDS domain id");
  cli.add_option("--qos", qos, "Fast DDS XML profiles (grindid's qos.xml)")->required();
  cli.add_option("--seconds", seconds, "how long to listen");
  cli.add_option("--skip-s", skip_s, "sample time to leave out at the start (warm-up)");
  CLI11_PARSE(cli, argc, argv);

  grindid::dds::load_qos_profiles(qos);
  std::mutex mutex;
  std::map<std::uint64_t, Clock::time_point> sample_arrival;
  std::vector<double> latencies_us;
  grindid::dds::Participant participant(
      grindid::dds::ParticipantOptions{domain, grindid::dds::kParticipantProfile, "feed-latency"});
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
        if (it == sample_arrival.end() || m.stamp_s() < skip_s) return;
        latencies_us.push_back(std::chrono::duration<double, std::micro>(now - it->second).count());
      });
  std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
  std::lock_guard lock(mutex);
  std::printf(
      "samples %zu, models %zu: sample -> model p50 %.0f us, p99 %.0f us, max %.0f us\n",
      sample_arrival.size(), latencies_us.size(), percentile(latencies_us, 0.5),
      percentile(latencies_us, 0.99),
      latencies_us.empty() ? 0.0 : *std::max_element(latencies_us.begin(), latencies_us.end()));
  return latencies_us.empty() ? 1 : 0;
}
