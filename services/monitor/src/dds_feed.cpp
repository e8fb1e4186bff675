#include "dds_feed.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <sstream>

#include "grindid/app/rate_limited_log.hpp"
#include "grindid/dds/batches.hpp"
#include "grindid/dds/error.hpp"
#include "grindid/dds/matching.hpp"
#include "grindid/dds/messages.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/topics.hpp"

namespace grindid::monitor {
namespace {

namespace fdds = eprosima::fastdds::dds;
using ReturnCode = eprosima::fastrtps::types::ReturnCode_t;

std::string writer_key(const fdds::InstanceHandle_t& handle) {
  std::ostringstream key;
  key << handle;
  return key.str();
}

EstimateUpdate to_update(const dds::EstimateMsg& m) {
  EstimateUpdate u;
  u.estimator_id = m.estimator_id().to_string();
  u.algorithm = m.algorithm().to_string();
  u.source_id = m.source_id().to_string();
  u.epoch = m.epoch();
  u.seq = m.seq();
  u.stiffness = m.stiffness();
  u.damping = m.damping();
  u.exponent = m.exponent();
  u.stiffness_sd = m.stiffness_sd();
  u.damping_sd = m.damping_sd();
  u.exponent_sd = m.exponent_sd();
  u.nis = m.nis();
  u.flags = m.flags();
  return u;
}

// A skipped run as the answer to its last sample, without values (MonitorModel::on_skipped_run).
EstimateUpdate to_update(const dds::EstimateBatchMsg& batch, const dds::SkippedRunMsg& run) {
  EstimateUpdate u;
  u.estimator_id = batch.estimator_id().to_string();
  u.algorithm = batch.algorithm().to_string();
  u.source_id = batch.source_id().to_string();
  u.epoch = batch.epoch();
  u.seq = run.first_seq() + run.count() - 1;
  u.flags = run.flags();
  return u;
}

EstimatorStatusUpdate to_update(const dds::EstimatorStatusMsg& m) {
  EstimatorStatusUpdate u;
  u.estimator_id = m.estimator_id().to_string();
  u.algorithm = m.algorithm().to_string();
  u.updates = m.updates();
  u.skipped = m.skipped();
  u.rejected = m.rejected();
  u.repaired = m.repaired();
  u.reopened = m.reopened();
  u.samples_received = m.samples_received();
  u.config_summary = m.config_summary().to_string();
  u.finished = m.finished();
  return u;
}

SourceStatusUpdate to_update(const dds::SourceStatusMsg& m) {
  SourceStatusUpdate u;
  u.source_id = m.source_id().to_string();
  u.epoch = m.epoch();
  u.source_kind = m.source_kind().to_string();
  u.finished = m.state() == dds::msg::SOURCE_FINISHED;
  u.samples_published = m.samples_published();
  u.rate_hz = m.rate_hz();
  u.in_contact = m.in_contact();
  u.power_setpoint_w = m.power_setpoint_w();
  return u;
}

AdvisoryUpdate to_update(const dds::AdvisoryMsg& m) {
  AdvisoryUpdate u;
  u.source_id = m.source_id().to_string();
  u.epoch = m.epoch();
  u.estimator_id = m.estimator_id().to_string();
  u.code = m.code().to_string();
  u.severity = m.severity().to_string();
  u.message = m.message().to_string();
  u.stamp_s = m.stamp_s();
  return u;
}

// When the writer published it, on the monitor's clock: the writer's wall-clock stamp, so that
// the history a late monitor receives shows its true age. A stamp ahead of this host's clock
// (clock skew) counts as now.
TimePoint published_at(const fdds::SampleInfo& info, TimePoint now) {
  const auto stamp = std::chrono::system_clock::time_point(
      std::chrono::duration_cast<std::chrono::system_clock::duration>(
          std::chrono::seconds(info.source_timestamp.seconds()) +
          std::chrono::nanoseconds(info.source_timestamp.nanosec())));
  const auto age = std::max(std::chrono::system_clock::duration::zero(),
                            std::chrono::system_clock::now() - stamp);
  return now - std::chrono::duration_cast<Clock::duration>(age);
}

// Feeds every valid sample of one topic to the model and tells it when a writer leaves.
template <class Msg>
class FeedListener : public fdds::DataReaderListener {
 public:
  FeedListener(MonitorModel& model, std::string topic) : model_(model), topic_(std::move(topic)) {}

  void on_data_available(fdds::DataReader* reader) override {
    Msg sample;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode::RETCODE_OK) {
      if (!info.valid_data) continue;
      deliver_all(sample, info);
    }
  }

  void on_subscription_matched(fdds::DataReader*,
                               const fdds::SubscriptionMatchedStatus& status) override {
    if (status.current_count_change < 0) {
      spdlog::debug("{}: a writer left ({} matched)", topic_, status.current_count);
      model_.on_writer_lost(writer_key(status.last_publication_handle), Clock::now());
    }
  }

  void on_liveliness_changed(fdds::DataReader*,
                             const fdds::LivelinessChangedStatus& status) override {
    if (status.not_alive_count_change > 0) {
      model_.on_writer_lost(writer_key(status.last_publication_handle), Clock::now());
    }
  }

  void on_requested_incompatible_qos(fdds::DataReader*,
                                     const fdds::RequestedIncompatibleQosStatus& status) override {
    spdlog::warn("{}: a writer has incompatible QoS (policy id {})", topic_, status.last_policy_id);
  }

 private:
  template <class Single>
  void deliver_all(const Single& sample, const fdds::SampleInfo& info) {
    deliver(to_update(sample), info);
  }
  // A batch of estimates: each estimate and skipped run (a batch that cannot be right shows
  // nothing of it).
  void deliver_all(const dds::EstimateBatchMsg& batch, const fdds::SampleInfo& info) {
    if (const auto problem = dds::batch_problem(batch)) {
      invalid_log_.warn("refused batch",
                        fmt::format("{}: refused a batch from {}: {} ({} so far)", topic_,
                                    batch.estimator_id().to_string(), *problem, ++refused_));
      return;
    }
    dds::for_each_answer(
        batch, [&](const dds::EstimateMsg& e) { deliver(to_update(e), info); },
        [&](const dds::SkippedRunMsg& run) {
          model_.on_skipped_run(to_update(batch, run), writer_key(info.publication_handle),
                                Clock::now());
        });
  }
  void deliver(const EstimateUpdate& u, const fdds::SampleInfo& info) {
    model_.on_estimate(u, writer_key(info.publication_handle), Clock::now());
  }
  void deliver(const EstimatorStatusUpdate& u, const fdds::SampleInfo& info) {
    model_.on_estimator_status(u, writer_key(info.publication_handle), Clock::now());
  }
  void deliver(const SourceStatusUpdate& u, const fdds::SampleInfo& info) {
    model_.on_source_status(u, writer_key(info.publication_handle), Clock::now());
  }
  // Its age from the writer's stamp; an invalid one is counted by the model and logged at a
  // bounded rate.
  void deliver(const AdvisoryUpdate& u, const fdds::SampleInfo& info) {
    const auto now = Clock::now();
    const std::string skipped = model_.on_advisory(u, published_at(info, now), now);
    if (!skipped.empty()) {
      invalid_log_.warn("invalid", fmt::format("{}: skipped an advisory of source '{}': {}", topic_,
                                               u.source_id, skipped));
    }
  }

  MonitorModel& model_;
  std::string topic_;
  std::uint64_t refused_ = 0;  // estimate batches
  app::RateLimitedLog invalid_log_;
};

// Only tells the model that a source's sample arrived, so it sees a source fall silent.
class SampleListener : public fdds::DataReaderListener {
 public:
  explicit SampleListener(MonitorModel& model) : model_(model) {}

  void on_data_available(fdds::DataReader* reader) override {
    dds::ContactBatchMsg batch;
    fdds::SampleInfo info;
    while (reader->take_next_sample(&batch, &info) == ReturnCode::RETCODE_OK) {
      if (info.valid_data) model_.on_source_sample(batch.source_id().to_string(), Clock::now());
    }
  }

 private:
  MonitorModel& model_;
};

fdds::DataReaderQos reader_qos(fdds::Subscriber* subscriber, const std::string& profile) {
  fdds::DataReaderQos qos;
  if (subscriber->get_datareader_qos_from_profile(profile, qos) != ReturnCode::RETCODE_OK) {
    throw dds::DdsError("no data_reader profile '" + profile + "' in the loaded QoS profiles");
  }
  return qos;
}

fdds::DataReader* create_reader(fdds::Subscriber* subscriber, fdds::Topic* topic,
                                const fdds::DataReaderQos& qos,
                                fdds::DataReaderListener* listener) {
  const auto mask = fdds::StatusMask::data_available()
                    << fdds::StatusMask::subscription_matched()
                    << fdds::StatusMask::liveliness_changed()
                    << fdds::StatusMask::requested_incompatible_qos();
  fdds::DataReader* reader = subscriber->create_datareader(topic, qos, listener, mask);
  if (!reader) throw dds::DdsError("create_datareader failed on " + topic->get_name());
  return reader;
}

}  // namespace

class DdsFeed::Readers {
 public:
  Readers(dds::Participant& participant, MonitorModel& model, const FeedOptions& options)
      : participant_(participant),
        estimates_listener_(model, dds::kEstimatesTopic),
        status_listener_(model, dds::kEstimatorStatusTopic),
        source_listener_(model, dds::kSourceStatusTopic),
        advisories_listener_(model, dds::kAdvisoriesTopic),
        samples_listener_(model) {
    fdds::Subscriber* subscriber = participant.subscriber();
    fdds::DataReaderQos estimates = reader_qos(subscriber, dds::kEstimatesReaderProfile);
    // A live view needs what comes next, not the writers' stored history: volatile, shallow.
    estimates.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    estimates.history().depth = options.estimate_depth;
    estimates.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    // Status topics keep the profile (TRANSIENT_LOCAL, KEEP_LAST 1): the latest shows at once.
    try {
      estimates_ = create_reader(subscriber, participant.topic<dds::EstimateBatchMsg>(), estimates,
                                 &estimates_listener_);
      status_ = create_reader(subscriber, participant.topic<dds::EstimatorStatusMsg>(),
                              reader_qos(subscriber, dds::kEstimatorStatusReaderProfile),
                              &status_listener_);
      source_ =
          create_reader(subscriber, participant.topic<dds::SourceStatusMsg>(),
                        reader_qos(subscriber, dds::kSourceStatusReaderProfile), &source_listener_);
    } catch (...) {
      remove_readers();
      throw;
    }
    create_samples_reader(subscriber);
    create_advisories_reader(subscriber);
  }
  ~Readers() { remove_readers(); }

  std::size_t matched_estimate_writers() const { return dds::matched_writers(estimates_); }

 private:
  // Best effort and KEEP_LAST 1: the source's reliable writer never waits for the monitor, and
  // a monitor that cannot keep up only misses samples it would not show anyway. Without it (e.g.
  // security permissions of an older setup) sources are judged from their status only.
  void create_samples_reader(fdds::Subscriber* subscriber) {
    fdds::DataReaderQos samples = reader_qos(subscriber, dds::kSamplesReaderProfile);
    samples.reliability().kind = fdds::BEST_EFFORT_RELIABILITY_QOS;
    samples.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
    samples.history().depth = 1;
    samples.durability().kind = fdds::VOLATILE_DURABILITY_QOS;
    samples_ =
        subscriber->create_datareader(participant_.topic<dds::ContactBatchMsg>(), samples,
                                      &samples_listener_, fdds::StatusMask::data_available());
    if (!samples_) {
      spdlog::warn(
          "no reader on {} (not permitted?): a source that falls silent shows only "
          "once its status stops",
          dds::kContactSamplesTopic);
    }
  }

  // The profile's TRANSIENT_LOCAL history: a monitor started late still shows what is active.
  // Optional like the samples reader: an older security setup has no advisories permission.
  void create_advisories_reader(fdds::Subscriber* subscriber) {
    advisories_ = subscriber->create_datareader(
        participant_.topic<dds::AdvisoryMsg>(),
        reader_qos(subscriber, dds::kAdvisoriesReaderProfile), &advisories_listener_,
        fdds::StatusMask::data_available() << fdds::StatusMask::requested_incompatible_qos());
    if (!advisories_) {
      spdlog::warn("no reader on {} (not permitted?): no advisories are shown",
                   dds::kAdvisoriesTopic);
    }
  }

  void remove_readers() {
    for (fdds::DataReader* r : {samples_, estimates_, status_, source_, advisories_}) {
      if (r) {
        r->set_listener(nullptr);
        participant_.subscriber()->delete_datareader(r);
      }
    }
    samples_ = estimates_ = status_ = source_ = advisories_ = nullptr;
  }

  dds::Participant& participant_;
  FeedListener<dds::EstimateBatchMsg> estimates_listener_;
  FeedListener<dds::EstimatorStatusMsg> status_listener_;
  FeedListener<dds::SourceStatusMsg> source_listener_;
  FeedListener<dds::AdvisoryMsg> advisories_listener_;
  SampleListener samples_listener_;
  fdds::DataReader* samples_ = nullptr;
  fdds::DataReader* advisories_ = nullptr;
  fdds::DataReader* estimates_ = nullptr;
  fdds::DataReader* status_ = nullptr;
  fdds::DataReader* source_ = nullptr;
};

DdsFeed::DdsFeed(dds::Participant& participant, MonitorModel& model, const FeedOptions& options)
    : readers_(std::make_unique<Readers>(participant, model, options)) {}

DdsFeed::~DdsFeed() = default;

std::size_t DdsFeed::matched_estimate_writers() const {
  return readers_->matched_estimate_writers();
}

}  // namespace grindid::monitor
