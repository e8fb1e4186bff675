#include "live_source.hpp"

#include <poll.h>
#include <spdlog/spdlog.h>

#include <cerrno>

namespace grindid::acquisition {
namespace {

// Upper bound on how long a stop request or a silence goes unnoticed.
constexpr int kPollPeriodMs = 20;

}  // namespace

LiveSource::LiveSource(std::vector<std::unique_ptr<LiveInput>> inputs, std::size_t primary,
                       AlignerConfig aligner, std::string kind, std::string default_id,
                       std::function<bool()> stop_requested)
    : inputs_(std::move(inputs)),
      primary_(primary),
      aligner_(aligner, inputs_.size() - 1),
      kind_(std::move(kind)),
      default_id_(std::move(default_id)),
      stop_requested_(std::move(stop_requested)) {}

void LiveSource::start() {
  const auto now = LiveClock::now();
  for (auto& input : inputs_) input->start(now);
}

std::optional<SourceSample> LiveSource::next() {
  while (ready_.empty()) {
    if (stop_requested_()) return std::nullopt;
    for (const auto& input : inputs_) {
      if (!input->failure().empty()) {
        failure_ = input->failure();
        return std::nullopt;
      }
    }
    if (inputs_[primary_]->ended()) {
      collect();
      if (ready_.empty()) return std::nullopt;
      break;
    }
    poll_once();
    collect();
    if (ready_.empty() && on_idle_) on_idle_();
  }
  SourceSample sample = ready_.front();
  ready_.pop_front();
  return sample;
}

void LiveSource::poll_once() {
  std::vector<pollfd> fds;
  std::vector<std::size_t> owner;
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    if (inputs_[i]->ended()) continue;
    for (int fd : inputs_[i]->descriptors()) {
      fds.push_back(pollfd{fd, POLLIN, 0});
      owner.push_back(i);
    }
  }
  const int n = ::poll(fds.data(), fds.size(), kPollPeriodMs);
  const auto now = LiveClock::now();
  if (n > 0) {
    for (std::size_t k = 0; k < fds.size(); ++k) {
      // POLLHUP/POLLERR too: the read then sees the end or the error.
      if (fds[k].revents != 0) inputs_[owner[k]]->on_readable(fds[k].fd, now);
    }
  }
  for (auto& input : inputs_) {
    if (!input->ended()) input->on_tick(now);
  }
}

void LiveSource::collect() {
  // Secondaries first, so a primary record sees the motion that arrived with it.
  std::size_t secondary = 0;
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    if (i == primary_) continue;
    while (auto record = inputs_[i]->pop()) aligner_.secondary(secondary, *record);
    ++secondary;
  }
  while (auto record = inputs_[primary_]->pop()) {
    if (auto sample = aligner_.primary(*record)) ready_.push_back(*sample);
  }
}

dds::SourceCounters LiveSource::counters() const {
  dds::SourceCounters total = aligner_.counters();
  for (const auto& input : inputs_) total += input->counters();
  return total;
}

void LiveSource::report_end() const {
  for (const auto& input : inputs_) {
    const auto& c = input->counters();
    spdlog::info(
        "{}: {} received; lost {}, duplicated {}, reordered {}, malformed {}, sensor errors {}, "
        "time backwards {}, silences {}, disconnects {}",
        input->name(), c.received, c.lost, c.duplicated, c.reordered, c.malformed, c.sensor_errors,
        c.time_backwards, c.silences, c.disconnects);
  }
  const auto& a = aligner_.counters();
  if (inputs_.size() > 1 || a.bad_input() > 0) {
    spdlog::info("aligned output: {} stale, {} refused (non-finite), {} time not increasing",
                 a.stale, a.malformed, a.time_backwards);
  }
}

}  // namespace grindid::acquisition
