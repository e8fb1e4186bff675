// A DataReader of one message type, created from an XML profile. Two ways to consume samples:
//  - poll: call take() (e.g. after a DataWaiter woke up) on your own thread;
//  - listener: pass on_sample, called on a middleware thread for every valid sample. Keep it short
//    and never block there (e.g. a full KEEP_ALL write): that thread also delivers the ACKNACKs the
//    blocked write waits for.
// Lost, rejected and QoS-incompatible events are logged and counted, never silent.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <functional>
#include <limits>
#include <memory>
#include <mutex>
#include <set>
#include <string>

#include "grindid/dds/matching.hpp"
#include "grindid/dds/participant.hpp"
#include "grindid/dds/stream_origin.hpp"

namespace grindid::dds {

// The GUID of the writer that published a sample.
WriterId writer_of(const fdds::SampleInfo& info);

// Logs and counts the reader events that mean data did not arrive as expected.
class ReaderEventLog : public fdds::DataReaderListener {
 public:
  explicit ReaderEventLog(std::string topic) : topic_(std::move(topic)) {}

  void on_subscription_matched(fdds::DataReader* reader,
                               const fdds::SubscriptionMatchedStatus& status) override;
  void on_sample_lost(fdds::DataReader* reader, const fdds::SampleLostStatus& status) override;
  void on_sample_rejected(fdds::DataReader* reader,
                          const fdds::SampleRejectedStatus& status) override;
  void on_requested_incompatible_qos(fdds::DataReader* reader,
                                     const fdds::RequestedIncompatibleQosStatus& status) override;

  std::uint64_t lost() const { return lost_.load(); }
  std::uint64_t rejected() const { return rejected_.load(); }
  // Whether writer is matched now, as the subscription-matched events said (Fast DDS 2.9 does
  // not implement DataReader::get_matched_publications). Any thread.
  bool writer_matched(const WriterId& writer) const;

 private:
  std::string topic_;
  mutable std::mutex matched_mutex_;
  std::set<WriterId> matched_writers_;
  std::atomic<std::uint64_t> lost_{0};
  std::atomic<std::uint64_t> rejected_{0};
};

template <class Msg>
class TypedReader {
 public:
  using Handler = std::function<void(const Msg& sample, const fdds::SampleInfo& info)>;

  TypedReader(Participant& participant, const std::string& profile, Handler on_sample = {},
              const std::string& topic = MessageTraits<Msg>::topic)
      : participant_(participant), listener_(topic, this, std::move(on_sample)) {
    reader_ = create_datareader_checked(participant.subscriber(), participant.topic<Msg>(topic),
                                        profile, &listener_, listener_.mask());
  }
  ~TypedReader() { participant_.subscriber()->delete_datareader(reader_); }
  TypedReader(const TypedReader&) = delete;
  TypedReader& operator=(const TypedReader&) = delete;

  // Takes up to max valid samples, calling handler for each; returns how many were taken.
  // In batches, not one take_next_sample per sample: Fast DDS 2.9.1 walks the reader's history
  // from its start on every take, past every sample of a writer still waiting for a missing
  // predecessor (ReadTakeCommand does not stop at them), so with two writers on a topic one
  // writer's gap made each single take walk thousands of samples (the advisor spent 72 % of its
  // time there at --speed 0); a batch walks them once per 32 samples.
  std::size_t take(const Handler& handler,
                   std::size_t max = std::numeric_limits<std::size_t>::max()) {
    constexpr std::size_t kBatch = 32;  // Fast DDS's default max_samples_per_read
    std::size_t taken = 0;
    while (taken < max) {
      fdds::LoanableSequence<Msg> samples;
      fdds::SampleInfoSeq infos;
      const auto want = static_cast<std::int32_t>(std::min(max - taken, kBatch));
      if (reader_->take(samples, infos, want) != ReturnCode::RETCODE_OK) break;
      const auto got = static_cast<std::size_t>(infos.length());
      for (std::size_t i = 0; i < got; ++i) {
        if (!infos[i].valid_data) continue;  // instance state changes carry no data
        ++taken;
        handler(samples[i], infos[i]);
      }
      reader_->return_loan(samples, infos);
      // A take returns at most the reader's max_samples_per_read, whatever `want` says: only an
      // empty one says the reader has nothing more.
      if (got == 0) break;
    }
    return taken;
  }

  std::size_t matched_writers() const { return dds::matched_writers(reader_); }
  bool wait_for_writers(std::size_t count, std::chrono::milliseconds timeout,
                        const KeepWaiting& keep_waiting = {}) const {
    return wait_for_matched_writers(reader_, count, timeout, keep_waiting);
  }
  std::uint64_t lost() const { return listener_.lost(); }
  std::uint64_t rejected() const { return listener_.rejected(); }
  bool writer_matched(const WriterId& writer) const { return listener_.writer_matched(writer); }

  fdds::DataReader* get() const { return reader_; }

 private:
  class Listener : public ReaderEventLog {
   public:
    Listener(std::string topic, TypedReader* owner, Handler on_sample)
        : ReaderEventLog(std::move(topic)), owner_(owner), on_sample_(std::move(on_sample)) {}
    void on_data_available(fdds::DataReader*) override { owner_->take(on_sample_); }
    // Without a handler, data_available stays with the reader's StatusCondition (DataWaiter).
    fdds::StatusMask mask() const {
      auto mask = fdds::StatusMask::subscription_matched()
                  << fdds::StatusMask::sample_lost() << fdds::StatusMask::sample_rejected()
                  << fdds::StatusMask::requested_incompatible_qos();
      if (on_sample_) mask << fdds::StatusMask::data_available();
      return mask;
    }

   private:
    TypedReader* owner_;
    Handler on_sample_;
  };

  Participant& participant_;
  Listener listener_;
  fdds::DataReader* reader_ = nullptr;
};

}  // namespace grindid::dds
