#include "source_loss_watch.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>

namespace grindid::estimator {

SourceLossWatch::SourceLossWatch(std::string estimator_id, std::chrono::milliseconds grace,
                                 dds::SourceWatchdogSettings settings)
    : estimator_id_(std::move(estimator_id)),
      grace_(std::max(grace, settings.lost_after)),
      watchdog_(settings) {}

void SourceLossWatch::on_sample(const std::string& source_id, Clock::time_point now) {
  watchdog_.on_sample(source_id, now);
}

void SourceLossWatch::on_status(const std::string& source_id, bool finished,
                                std::uint64_t samples_published, Clock::time_point now) {
  watchdog_.on_status(source_id, finished, samples_published, now);
}

void SourceLossWatch::check(const std::string& followed, Clock::time_point now) {
  for (const auto& change : watchdog_.check(now)) {
    if (followed.empty() || change.source_id != followed) continue;
    if (dds::is_alarm(change)) {
      spdlog::warn("{}: {}", estimator_id_, dds::describe(change));
    } else {
      spdlog::info("{}: {}", estimator_id_, dds::describe(change));
    }
  }
}

bool SourceLossWatch::gave_up(const std::string& followed, bool writer_matched,
                              Clock::time_point now) const {
  if (writer_matched) return false;
  if (followed.empty() || watchdog_.state(followed) != dds::SourceLiveness::kLost) return false;
  const auto quiet = watchdog_.quiet_for(followed, now);
  return quiet && *quiet >= grace_;
}

}  // namespace grindid::estimator
