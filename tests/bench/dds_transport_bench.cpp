// grindid-dds-transport-bench: what the transport and DDS-Security cost on the sample topic,
// with the real QoS profiles and deployment settings (--security, GRINDID_SHARED_MEMORY, ...).
//   --role reader   subscribes as the logger role, prints one-way latency percentiles and the
//                   receive rate once --count samples arrived (or --timeout passed)
//   --role writer   publishes --count ContactSampleV3_ as the acquisition role, --rate per second
//                   (0: as fast as the reliable reader acknowledges), the send time in stamp_s
// Both run on one host: stamp_s is CLOCK_MONOTONIC (std::steady_clock), common to every process.
// Run by tests/bench/security_cost.sh; a benchmark, not a test.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>
#include <thread>
#include <vector>

#include "grindid/app/cli.hpp"
#include "grindid/dds/messages.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/settings.hpp"
#include "grindid/dds/typed_reader.hpp"
#include "grindid/dds/typed_writer.hpp"

namespace {

namespace gdds = grindid::dds;
using Clock = std::chrono::steady_clock;

double now_s() {
  return std::chrono::duration<double>(Clock::now().time_since_epoch()).count();
}

int run_reader(int domain, std::size_t count, double timeout_s) {
  gdds::Participant participant(gdds::ParticipantOptions{domain});
  std::mutex mutex;
  std::vector<double> latencies;
  latencies.reserve(count);
  std::atomic<std::size_t> received{0};
  double first = 0.0, last = 0.0;
  gdds::TypedReader<gdds::ContactBatchMsg> reader(participant, gdds::kSamplesReaderProfile,
                                                  [&](const auto& batch, const auto&) {
                                                    const double t = now_s();
                                                    const std::lock_guard<std::mutex> lock(mutex);
                                                    if (latencies.empty()) first = t;
                                                    last = t;
                                                    for (const auto& point : batch.points())
                                                      latencies.push_back(t - point.stamp_s());
                                                    received += batch.points().size();
                                                  });
  const auto until = Clock::now() + std::chrono::duration<double>(timeout_s);
  while (received < count && Clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const std::lock_guard<std::mutex> lock(mutex);
  const std::size_t n = latencies.size();
  if (n == 0) {
    std::printf("received 0 samples\n");
    return 1;
  }
  std::sort(latencies.begin(), latencies.end());
  const auto pct = [&](double p) {
    return latencies[std::min(n - 1, static_cast<std::size_t>(p * static_cast<double>(n)))] * 1e6;
  };
  std::printf(
      "received %zu samples, %.0f samples/s, latency us: p50 %.0f p90 %.0f p99 %.0f max %.0f\n", n,
      n > 1 ? static_cast<double>(n - 1) / (last - first) : 0.0, pct(0.5), pct(0.9), pct(0.99),
      latencies.back() * 1e6);
  return n == count ? 0 : 1;
}

int run_writer(int domain, std::size_t count, double rate_hz, double wait_s) {
  gdds::Participant participant(gdds::ParticipantOptions{domain});
  gdds::TypedWriter<gdds::ContactBatchMsg> writer(participant, gdds::kSamplesWriterProfile);
  if (!writer.wait_for_readers(1, std::chrono::milliseconds(static_cast<long long>(wait_s * 1000)),
                               [] { return true; })) {
    std::printf("no reader matched\n");
    return 1;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let discovery settle
  // One sample per write, as the acquisition sends them in real time.
  gdds::ContactBatchMsg sample;
  sample.source_id("bench");
  sample.points().resize(1);
  const auto start = Clock::now();
  for (std::size_t i = 0; i < count; ++i) {
    if (rate_hz > 0) {
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(i / rate_hz)));
    }
    sample.first_seq(i);
    sample.points()[0].force_n(static_cast<double>(i));
    sample.points()[0].stamp_s(now_s());
    const auto give_up = Clock::now() + std::chrono::seconds(10);
    while (!writer.try_write(sample)) {
      if (Clock::now() > give_up) {
        std::printf("writer blocked for 10 s at sample %zu\n", i);
        return 1;
      }
    }
  }
  writer.wait_for_acknowledgments(std::chrono::seconds(10));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli("grindid DDS transport benchmark (latency and throughput of the sample topic)");
  std::string role, qos, security;
  int domain = 0;
  std::size_t count = 5000;
  double rate_hz = 512, timeout_s = 60;
  cli.add_option("--role", role, "writer or reader")
      ->required()
      ->check(CLI::IsMember({"writer", "reader"}));
  cli.add_option("--domain", domain, "DDS domain id")->required();
  cli.add_option("--qos", qos, "Fast DDS XML profiles")->required();
  cli.add_option("--security", security, "DDS-Security folder (deploy/security/setup.sh)");
  cli.add_option("--count", count, "samples");
  cli.add_option("--rate", rate_hz, "writer: samples per second, 0 as fast as possible");
  cli.add_option("--timeout", timeout_s, "reader: give up after this many seconds");
  CLI11_PARSE(cli, argc, argv);
  spdlog::set_level(spdlog::level::warn);
  try {
    grindid::app::DeploymentOptions options;
    if (!security.empty()) options.security_dir = security;
    gdds::DdsSettings settings = gdds::default_dds_settings();
    settings.domain = domain;
    gdds::use_deployment_of(role == "writer" ? "acquisition" : "logger", options, settings);
    gdds::load_qos_profiles(qos);
    return role == "writer" ? run_writer(domain, count, rate_hz, timeout_s)
                            : run_reader(domain, count, timeout_s);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 2;
  }
}
