// The transport benchmark's writer and reader of PlainBatch<N> (plain_batch_type.hpp): the sample
// topic's QoS profiles with the histories scaled to the same number of samples (the writer keeps
// 30 720 samples = 30720 / N batches), optionally with data-sharing on both sides and the writer
// filling loaned samples in place (zero-copy between processes of one host).
#pragma once

#include <cstdio>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <string>
#include <thread>

#include "grindid/dds/participant.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/typed_writer.hpp"
#include "plain_batch_type.hpp"
#include "transport_tally.hpp"

namespace grindid::bench {

namespace fdds = eprosima::fastdds::dds;

struct PlainRun {
  std::size_t count = 0;      // samples
  double rate_hz = 0;         // samples per second, 0: as fast as the readers acknowledge
  double timeout_s = 60;      // writer: for a reader to match; reader: for every sample
  bool data_sharing = false;  // data-sharing on both sides, the writer writes loaned samples
};

// The sample topic's history depths (configs/qos.xml) in batches of n, rounded up.
inline std::int32_t batches_for(std::int32_t samples, std::size_t n) {
  const auto per = static_cast<std::int32_t>(n);
  return (samples + per - 1) / per;
}
inline constexpr std::int32_t kWriterHistorySamples = 30720;
inline constexpr std::int32_t kReaderHistorySamples = 32768;

template <std::size_t N>
fdds::Topic* plain_topic(dds::Participant& participant) {
  return participant.topic("rt/grindid/bench/plain_batch_" + std::to_string(N),
                           fdds::TypeSupport(new PlainBatchType<N>()));
}

template <std::size_t N>
int run_plain_writer(dds::Participant& participant, const PlainRun& run) {
  using Sample = PlainBatch<N>;
  const std::int32_t depth = batches_for(kWriterHistorySamples, N);
  auto* writer =
      dds::create_datawriter_checked(participant.publisher(), plain_topic<N>(participant),
                                     dds::kSamplesWriterProfile, [&](fdds::DataWriterQos& qos) {
                                       qos.history().depth = depth;
                                       qos.resource_limits().max_samples = depth;
                                       qos.resource_limits().max_samples_per_instance = depth;
                                       qos.resource_limits().allocated_samples = depth;
                                       if (run.data_sharing) qos.data_sharing().automatic();
                                     });
  const auto done = [&](int status) {
    dds::delete_writer(participant.publisher(), writer);
    return status;
  };
  if (!dds::wait_for_matched_readers(
          writer, 1, std::chrono::milliseconds(static_cast<long long>(run.timeout_s * 1000)))) {
    std::printf("no reader matched\n");
    return done(1);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let discovery settle
  const auto wait_for_acks = [&] {
    return writer->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(10, 0)) ==
           dds::ReturnCode::RETCODE_OK;
  };
  AckWindow window(run.rate_hz > 0 ? 0 : static_cast<std::size_t>(depth / 2), wait_for_acks);
  Sample unloaned{};
  std::size_t writes = 0;
  const auto start = Clock::now();
  for (std::size_t first = 0; first < run.count; first += N) {
    const std::size_t n = std::min(N, run.count - first);
    if (run.rate_hz > 0) {  // a batch leaves once its last sample is due
      std::this_thread::sleep_until(
          start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(
                      static_cast<double>(first + n - 1) / run.rate_hz)));
    }
    void* memory = &unloaned;
    const auto give_up = Clock::now() + std::chrono::seconds(10);
    while (run.data_sharing && writer->loan_sample(memory) != dds::ReturnCode::RETCODE_OK) {
      if (Clock::now() > give_up) {
        std::printf("no sample to loan for 10 s at sample %zu\n", first);
        return done(1);
      }
      std::this_thread::yield();
    }
    auto& batch = *static_cast<Sample*>(memory);
    std::snprintf(batch.source_id, sizeof batch.source_id, "bench");
    batch.epoch = 1;
    batch.count = static_cast<std::uint32_t>(n);
    const double stamp = now_s();
    for (std::size_t i = 0; i < n; ++i) {
      auto& p = batch.points[i];
      p = PlainPoint{};
      p.seq = first + i;
      p.force_n = static_cast<double>(first + i);
      p.stamp_s = stamp;
    }
    while (writer->write(memory, fdds::HANDLE_NIL) != dds::ReturnCode::RETCODE_OK) {
      if (Clock::now() > give_up) {
        std::printf("writer blocked for 10 s at sample %zu\n", first);
        return done(1);
      }
    }
    ++writes;
    if (!window.after_write()) {
      std::printf("the readers did not acknowledge within 10 s at sample %zu\n", first);
      return done(1);
    }
  }
  const bool acknowledged = wait_for_acks();
  print_written(run.count, writes, std::chrono::duration<double>(Clock::now() - start).count(),
                acknowledged);
  return done(acknowledged ? 0 : 1);
}

template <std::size_t N>
class PlainBatchListener : public fdds::DataReaderListener {
 public:
  explicit PlainBatchListener(ArrivalTally& tally) : tally_(tally) {}
  void on_data_available(fdds::DataReader* reader) override {
    // Loaned: with data-sharing the samples are read in the writer's shared memory, no copy.
    fdds::LoanableSequence<PlainBatch<N>> batches;
    fdds::SampleInfoSeq infos;
    while (reader->take(batches, infos) == dds::ReturnCode::RETCODE_OK) {
      for (fdds::LoanableCollection::size_type i = 0; i < batches.length(); ++i) {
        if (!infos[i].valid_data) continue;
        const auto& batch = batches[i];
        for (std::uint32_t k = 0; k < batch.count && k < N; ++k) {
          tally_.add(batch.points[k].seq, batch.points[k].stamp_s);
        }
      }
      reader->return_loan(batches, infos);
    }
  }

 private:
  ArrivalTally& tally_;
};

template <std::size_t N>
int run_plain_reader(dds::Participant& participant, const PlainRun& run) {
  fdds::DataReaderQos qos;
  if (participant.subscriber()->get_datareader_qos_from_profile(dds::kSamplesReaderProfile, qos) !=
      dds::ReturnCode::RETCODE_OK) {
    std::fprintf(stderr, "error: no profile %s\n", dds::kSamplesReaderProfile);
    return 2;
  }
  const std::int32_t depth = batches_for(kReaderHistorySamples, N);
  qos.resource_limits().max_samples = depth;
  qos.resource_limits().max_samples_per_instance = depth;
  qos.resource_limits().allocated_samples = std::min(depth, 1024);
  if (run.data_sharing) qos.data_sharing().automatic();
  ArrivalTally tally(run.count);
  PlainBatchListener<N> listener(tally);
  auto* reader = participant.subscriber()->create_datareader(
      plain_topic<N>(participant), qos, &listener, fdds::StatusMask::data_available());
  if (reader == nullptr) {
    std::fprintf(stderr, "error: create_datareader failed for PlainBatch%zu\n", N);
    return 2;
  }
  const auto until = Clock::now() + std::chrono::duration<double>(run.timeout_s);
  while (!tally.complete() && Clock::now() < until)
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  participant.subscriber()->delete_datareader(reader);
  return tally.print();
}

}  // namespace grindid::bench
