#include "acquisition_app.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "batch_plan.hpp"
#include "grindid/config/duration.hpp"
#include "grindid/dds/qos_profiles.hpp"
#include "grindid/dds/wire_ids.hpp"
#include "live_source.hpp"
#include "netft_input.hpp"
#include "pacer.hpp"
#include "queued_publisher.hpp"
#include "replay_source.hpp"
#include "sim_source.hpp"
#include "stream_epoch.hpp"
#ifdef GRINDID_HAS_LINE_DECODER
#include "stream_input.hpp"
#endif
#include "stream_publisher.hpp"

namespace grindid::acquisition {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_between(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double>(to - from).count();
}

// Samples per second over one status period.
class RateMeter {
 public:
  explicit RateMeter(Clock::time_point now) : since_(now) {}
  double sample(std::uint64_t count, Clock::time_point now) {
    const double elapsed = seconds_between(since_, now);
    if (elapsed > 0.0) rate_ = static_cast<double>(count - count_) / elapsed;
    since_ = now;
    count_ = count;
    return rate_;
  }
  double last() const { return rate_; }

 private:
  Clock::time_point since_;
  std::uint64_t count_ = 0;
  double rate_ = 0.0;
};

}  // namespace

std::unique_ptr<SampleSource> make_live_source(const AcquisitionOptions& options,
                                               std::function<bool()> stop_requested) {
  const auto& live = options.live;
  const auto start = LiveClock::now();
  std::vector<std::unique_ptr<LiveInput>> inputs;
  std::optional<std::size_t> netft_index;
  std::string default_id;
  for (const auto& spec : live.inputs) {
    if (spec.kind == LiveInputSpec::Kind::kNetft) {
      if (!netft_index) netft_index = inputs.size();
      inputs.push_back(std::make_unique<NetftInput>(spec.netft, live.policy, start));
      if (default_id.empty())
        default_id = "netft-" + parse_host_port(spec.netft.address, 49152).host;
    } else {
#ifndef GRINDID_HAS_LINE_DECODER
      throw std::invalid_argument("stream inputs need io::ContactLineDecoder (not in this build)");
#else
      inputs.push_back(std::make_unique<StreamInput>(StreamConfig{spec.stream.endpoint},
                                                     *options.input, live.policy, start));
      if (default_id.empty()) default_id = spec.stream.endpoint == "-" ? "stream-stdin" : "stream";
#endif
    }
  }
  const bool several = inputs.size() > 1;
  const std::string kind = several                                                   ? "live"
                           : live.inputs.front().kind == LiveInputSpec::Kind::kNetft ? "netft"
                                                                                     : "stream";
  const std::size_t primary = netft_index.value_or(0);
  if (several) {
    spdlog::info(
        "{} inputs aligned on {}'s clock; the others' latest values, stale after {} s ({})",
        inputs.size(), inputs[primary]->name(), live.aligner.max_staleness_s,
        live.aligner.on_stale == AlignerConfig::OnStale::kHoldBack ? "held back"
                                                                   : "published force-only");
  }
  return std::make_unique<LiveSource>(std::move(inputs), primary, live.aligner, kind, default_id,
                                      std::move(stop_requested));
}

std::unique_ptr<SampleSource> make_source(const AcquisitionOptions& options,
                                          std::function<bool()> stop_requested) {
  if (options.source == "sim") return std::make_unique<SimSource>(options.simulation);
  if (options.source == "replay") {
    if (options.input_file.empty()) throw std::invalid_argument("--source replay needs --input");
    return std::make_unique<ReplaySource>(options.input_file, *options.input);
  }
  if (is_live_source(options.source)) return make_live_source(options, std::move(stop_requested));
  throw std::invalid_argument("unknown source '" + options.source +
                              "' (expected sim, replay, netft, stream or live)");
}

AcquisitionApp::AcquisitionApp(AcquisitionOptions options, const app::StopSignal& signal)
    : options_(std::move(options)), signal_(signal) {}

int AcquisitionApp::run() {
  const auto started_utc = std::chrono::system_clock::now();
  auto source = make_source(options_, [this] { return stop_requested(); });
  StreamIdentity identity{
      options_.source_id.empty() ? source->default_source_id() : options_.source_id, source->kind(),
      stream_epoch(options_, started_utc)};
  // A default id (replay-<file stem>) can be too long as well: the key that sets it is named.
  dds::check_wire_id("service.source_id / --source-id", identity.source_id);

  dds::load_qos_profiles(options_.qos_file);
  const auto history = history_samples(options_);
  // Real-time streams never wait for a reader; --speed 0 is paced by the readers' acks.
  const bool real_time = source->live() || options_.speed > 0.0;
  const BatchPlan batches = plan_batches(history, real_time);
  AckWindow ack_window;
  ack_window.window = batches.ack_window;
  ack_window.stall_timeout = config::milliseconds_from_seconds(options_.ack_stall_timeout_s);
  StreamPublisher publisher(options_.domain_id, options_.participant_profile, identity,
                            source->has_truth(), batches.history_batches, ack_window);
  const auto keep_waiting = [this] { return !stop_requested(); };
  spdlog::info("source {} ({}) epoch {}, domain {}, speed {}, QoS {}", identity.source_id,
               identity.source_kind, identity.epoch, options_.domain_id,
               options_.speed > 0.0 ? fmt::format("x{:g}", options_.speed)
                                    : std::string("0 (as fast as readers allow)"),
               options_.qos_file);
  spdlog::info(
      "samples history: the last {} batches of up to {} samples (at least {} samples, {:g} s) "
      "for late and restarted readers",
      batches.history_batches, batches.max_batch, history, options_.history_s);
  QueuedPublisher queued(
      [&publisher](const std::vector<SourceSample>& samples, const dds::KeepWaiting& keep_waiting) {
        return publisher.publish(samples, keep_waiting);
      },
      queue_samples(options_), real_time ? WhenQueueFull::kDrop : WhenQueueFull::kWait,
      batches.max_batch);
  spdlog::info(
      "queue to the writer: {} samples ({:g} s); when full: {}", queued.capacity(),
      options_.queue_s,
      real_time ? "drop and count (the sensor loop never waits)"
                : fmt::format("wait (readers acknowledge every {} batch(es) of up to {} "
                              "samples, stall timeout {:g} s)",
                              ack_window.window, batches.max_batch, options_.ack_stall_timeout_s));
  const auto counters = [&] {
    auto c = source->counters();
    c.queue_overflows = queued.overflows();
    return c;
  };

  if (options_.wait_readers > 0) {
    spdlog::info("waiting up to {} s for {} sample reader(s)", options_.wait_timeout_s,
                 options_.wait_readers);
    if (!publisher.wait_for_readers(options_.wait_readers,
                                    config::milliseconds_from_seconds(options_.wait_timeout_s),
                                    keep_waiting)) {
      if (stop_requested()) return 0;
      throw std::runtime_error("only " + std::to_string(publisher.matched_readers()) + " of " +
                               std::to_string(options_.wait_readers) +
                               " sample reader(s) matched within " +
                               std::to_string(options_.wait_timeout_s) + " s");
    }
  }

  const auto total = source->total_samples();
  // A live source arrives in real time: nothing to pace.
  Pacer pacer(source->live() ? 0.0 : options_.speed, [this] { return stop_requested(); });
  const auto started = Clock::now();
  auto next_status = started;
  auto next_progress = started + config::milliseconds_from_seconds(options_.progress_period_s);
  RateMeter rate(started);
  SourceSample last;
  publisher.publish_status(false, 0.0, last, counters());
  const auto status_if_due = [&] {
    const auto now = Clock::now();
    if (now < next_status) return now;
    publisher.publish_status(false, rate.sample(publisher.published(), now), last, counters());
    next_status = now + config::milliseconds_from_seconds(options_.status_period_s);
    return now;
  };
  source->set_idle_callback([&] { status_if_due(); });
  // At --speed 0 a full queue waits for the writer, which waits for the slowest reader's
  // acknowledgements: the status goes on meanwhile, so the readers hear the source is alive.
  const auto keep_waiting_with_status = [&] {
    status_if_due();
    return !stop_requested();
  };
  source->start();

  std::uint64_t from_source = 0;  // handed to the queue (published, dropped or left)
  while (auto sample = source->next()) {
    if (!pacer.wait_until_due(sample->time_s)) break;
    // A sample without its own absolute time gets the time it is published.
    if (std::isnan(sample->utc_s)) sample->utc_s = utc_now_s();
    if (!queued.offer(*sample, keep_waiting_with_status)) break;
    ++from_source;
    last = *sample;
    const auto now = status_if_due();
    if (now >= next_progress) {
      spdlog::info("{} samples{} at {:.0f}/s, {} W, {}, queue overflows {}", publisher.published(),
                   total ? fmt::format(" of {}", *total) : std::string(), rate.last(), last.power_w,
                   last.in_contact ? "in contact" : "no contact", queued.overflows());
      next_progress = now + config::milliseconds_from_seconds(options_.progress_period_s);
    }
  }
  source->set_idle_callback({});
  source->report_end();
  const std::string failure = source->failure();
  if (!failure.empty()) {
    spdlog::error("the source stopped: {}; publishing FINISHED", failure);
  } else if (stop_requested()) {
    spdlog::warn("stopped after {} samples from the source; publishing FINISHED", from_source);
  }

  // One deadline for the queue's drain and the acknowledgements: after SIGTERM both together
  // end within stop_ack_timeout_s.
  dds::AckDeadline deadline(config::milliseconds_from_seconds(options_.ack_timeout_s),
                            config::milliseconds_from_seconds(options_.stop_ack_timeout_s),
                            [this] { return stop_requested(); });
  // Until FINISHED (after the acknowledgements) the source is running: its status says so.
  const auto status_while_waiting = [&] { status_if_due(); };
  queued.drain(deadline, status_while_waiting);
  if (queued.unpublished() > 0) {
    spdlog::warn("{} queued samples were not published: the writer was behind at the deadline",
                 queued.unpublished());
  }
  const double elapsed = seconds_between(started, Clock::now());
  const double mean_rate = elapsed > 0.0 ? publisher.published() / elapsed : 0.0;
  const bool acknowledged =
      publisher.finish(mean_rate, last, deadline, counters(), status_while_waiting);
  // The second figure includes waiting for every reader's acknowledgement: end to end.
  const double until_acknowledged = seconds_between(started, Clock::now());
  spdlog::info(
      "finished: {} samples in {} batches in {:.2f} s ({:.0f} samples/s), {} in {:.2f} s "
      "({:.0f}/s); from the source {}, queue overflows {}, unpublished at the end {}, longest "
      "write {} ms",
      publisher.published(), publisher.batches_published(), elapsed, mean_rate,
      acknowledged ? "all acknowledged" : "NOT all acknowledged", until_acknowledged,
      until_acknowledged > 0.0 ? publisher.published() / until_acknowledged : 0.0, from_source,
      queued.overflows(), queued.unpublished(), queued.longest_publish().count());
  return failure.empty() ? 0 : 1;
}

}  // namespace grindid::acquisition
