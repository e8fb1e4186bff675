// grindid-dds-transport-bench: what the bare transport moves on the sample topic, with the real
// QoS profiles and deployment settings (--security, GRINDID_SHARED_MEMORY, ...): the reference
// grindid's pipeline is measured against (tests/bench/pipeline.sh) and the cost of DDS-Security
// (tests/bench/security_cost.sh).
//   --role reader   subscribes as the logger role; once --count samples arrived (or --timeout
//                   passed) prints how many arrived, lost and duplicated, the receive rate and
//                   one-way latency percentiles
//   --role writer   publishes --count samples as the acquisition role, --rate per second (0: as
//                   fast as the reliable readers acknowledge, in acknowledgement windows as the
//                   acquisition at --speed 0), the send time in stamp_s; prints the rate from the
//                   first write until every sample was acknowledged
//   --mode sample   one ContactSampleV3_ per write (the real type, the samples profile)
//          async    the same with the asynchronous publish mode (Fast DDS's default flow
//                   controller: a sender thread, no bandwidth limit)
//          batch    --batch N samples per write in a plain bench-only type (plain_batch_type.hpp)
//          shared   the same with data-sharing on both sides and loaned samples (zero-copy)
// Both run on one host: stamp_s is CLOCK_MONOTONIC (std::steady_clock), common to every process.
// A benchmark, not a test.
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <thread>

#include "grindid/app/cli.hpp"
#include "grindid/dds/messages.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/settings.hpp"
#include "grindid/dds/typed_reader.hpp"
#include "grindid/dds/typed_writer.hpp"
#include "plain_batch_transport.hpp"
#include "transport_tally.hpp"

namespace {

namespace gdds = grindid::dds;
namespace fdds = eprosima::fastdds::dds;
namespace bench = grindid::bench;
using bench::Clock;

int run_sample_reader(gdds::Participant& participant, const bench::PlainRun& run) {
  bench::ArrivalTally tally(run.count);
  gdds::TypedReader<gdds::ContactBatchMsg> reader(
      participant, gdds::kSamplesReaderProfile, [&](const auto& batch, const auto&) {
        for (std::size_t i = 0; i < batch.points().size(); ++i) {
          tally.add(batch.first_seq() + i, batch.points()[i].stamp_s());
        }
      });
  const auto until = Clock::now() + std::chrono::duration<double>(run.timeout_s);
  while (!tally.complete() && Clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  return tally.print();
}

int run_sample_writer(gdds::Participant& participant, const bench::PlainRun& run,
                      bool asynchronous) {
  gdds::TypedWriter<gdds::ContactBatchMsg> writer(
      participant, gdds::kSamplesWriterProfile, gdds::MessageTraits<gdds::ContactBatchMsg>::topic,
      [&](fdds::DataWriterQos& qos) {
        if (asynchronous) qos.publish_mode().kind = fdds::ASYNCHRONOUS_PUBLISH_MODE;
      });
  if (!writer.wait_for_readers(
          1, std::chrono::milliseconds(static_cast<long long>(run.timeout_s * 1000)),
          [] { return true; })) {
    std::printf("no reader matched\n");
    return 1;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let discovery settle
  const auto wait_for_acks = [&] {
    return writer.wait_for_acknowledgments(std::chrono::seconds(10));
  };
  fdds::DataWriterQos qos;
  writer.get()->get_qos(qos);
  bench::AckWindow window(run.rate_hz > 0 ? 0 : static_cast<std::size_t>(qos.history().depth / 2),
                          wait_for_acks);
  // One sample per write: a ContactBatch_ of one point, as the acquisition sends in real time.
  gdds::ContactBatchMsg sample;
  sample.source_id("bench");
  sample.points().resize(1);
  const auto start = Clock::now();
  for (std::size_t i = 0; i < run.count; ++i) {
    if (run.rate_hz > 0) {
      std::this_thread::sleep_until(start + std::chrono::duration_cast<Clock::duration>(
                                                std::chrono::duration<double>(i / run.rate_hz)));
    }
    sample.first_seq(i);
    sample.points()[0].force_n(static_cast<double>(i));
    sample.points()[0].stamp_s(bench::now_s());
    const auto give_up = Clock::now() + std::chrono::seconds(10);
    while (!writer.try_write(sample)) {
      if (Clock::now() > give_up) {
        std::printf("writer blocked for 10 s at sample %zu\n", i);
        return 1;
      }
    }
    if (!window.after_write()) {
      std::printf("the readers did not acknowledge within 10 s at sample %zu\n", i);
      return 1;
    }
  }
  const bool acknowledged = wait_for_acks();
  bench::print_written(run.count, run.count,
                       std::chrono::duration<double>(Clock::now() - start).count(), acknowledged);
  return acknowledged ? 0 : 1;
}

template <std::size_t N>
int run_plain(gdds::Participant& participant, bool writer, const bench::PlainRun& run) {
  return writer ? bench::run_plain_writer<N>(participant, run)
                : bench::run_plain_reader<N>(participant, run);
}

int run_role(int domain, const std::string& role, const std::string& mode, std::size_t batch,
             const bench::PlainRun& run) {
  gdds::Participant participant(gdds::ParticipantOptions{domain});
  const bool writer = role == "writer";
  if (mode == "sample" || mode == "async") {
    return writer ? run_sample_writer(participant, run, mode == "async")
                  : run_sample_reader(participant, run);
  }
  switch (batch) {
    case 1:
      return run_plain<1>(participant, writer, run);
    case 16:
      return run_plain<16>(participant, writer, run);
    case 64:
      return run_plain<64>(participant, writer, run);
    case 256:
      return run_plain<256>(participant, writer, run);
    default:
      std::fprintf(stderr, "error: --batch %zu: 1, 16, 64 or 256\n", batch);
      return 2;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli("grindid DDS transport benchmark (latency and throughput of the sample topic)");
  std::string role, qos, security, mode = "sample";
  int domain = 0;
  std::size_t batch = 1;
  bench::PlainRun run;
  run.count = 5000;
  run.rate_hz = 512;
  cli.add_option("--role", role, "writer or reader")
      ->required()
      ->check(CLI::IsMember({"writer", "reader"}));
  cli.add_option("--domain", domain, "DDS domain id")->required();
  cli.add_option("--qos", qos, "Fast DDS XML profiles")->required();
  cli.add_option("--security", security, "DDS-Security folder (deploy/security/setup.sh)");
  cli.add_option("--mode", mode, "sample, async, batch or shared (default sample)")
      ->check(CLI::IsMember({"sample", "async", "batch", "shared"}));
  cli.add_option("--batch", batch, "batch and shared: samples per write, 1, 16, 64 or 256");
  cli.add_option("--count", run.count, "samples");
  cli.add_option("--rate", run.rate_hz, "writer: samples per second, 0 as fast as possible");
  cli.add_option("--timeout", run.timeout_s,
                 "reader: give up after this many seconds; writer: wait this long for a reader");
  CLI11_PARSE(cli, argc, argv);
  spdlog::set_level(spdlog::level::warn);
  run.data_sharing = mode == "shared";
  try {
    grindid::app::DeploymentOptions options;
    if (!security.empty()) options.security_dir = security;
    gdds::DdsSettings settings = gdds::default_dds_settings();
    settings.domain = domain;
    gdds::use_deployment_of(role == "writer" ? "acquisition" : "logger", options, settings);
    gdds::load_qos_profiles(qos);
    return run_role(domain, role, mode, batch, run);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "error: %s\n", error.what());
    return 2;
  }
}
