#include "grindid/advisor/silence_check.hpp"

#include <cmath>
#include <cstdio>

namespace grindid::advisor {

void SilenceCheck::on_sample(const SampleInput& sample, Clock::time_point arrived) {
  auto& source = sources_[sample.stream];
  source.at = arrived;
  source.stamp_s = sample.stamp_s;
  source.warned = false;
  source.sampled = true;
  source.silences_sampling = source.silences;
}

void SilenceCheck::on_estimate(const EstimateInput& input, Clock::time_point arrived) {
  auto& heard = estimators_[std::pair(input.estimator_id, input.stream)];
  heard.at = arrived;
  // A skipped run has no sample time: the last estimate's names the silence.
  if (std::isfinite(input.stamp_s)) heard.stamp_s = input.stamp_s;
  heard.warned = false;
}

void SilenceCheck::on_status(const SourceStatusInput& status, Clock::time_point arrived) {
  auto& source = sources_[status.stream];
  if (status.finished) {
    source.finished = true;
    return;
  }
  // The first status heard (an advisor started mid-stream) is the baseline: what it counts
  // happened before.
  if (!source.status_heard) source.silences_sampling = status.silences;
  source.status_heard = true;
  source.status_at = arrived;
  source.silences = status.silences;
}

bool SilenceCheck::quiet(const Heard& heard, Clock::time_point now) const {
  return now - heard.at > std::chrono::duration<double>(rule_.silence_s);
}

bool SilenceCheck::vouched_for_by_status(const Source& source, Clock::time_point now) const {
  return source.status_heard && source.silences <= source.silences_sampling &&
         now - source.status_at <= std::chrono::duration<double>(rule_.status_timeout_s);
}

void SilenceCheck::check(Clock::time_point now, std::vector<Advisory>& out) {
  if (!rule_.enabled) return;
  const auto advise = [&](const StreamKey& stream, const std::string& estimator, double stamp_s,
                          const char* code, const std::string& message) {
    Advisory a = advisory_about(stream.first, stream.second, stamp_s, Severity::kAlarm, code,
                                message, estimator);
    a.limit = rule_.silence_s;
    a.value = rule_.silence_s;
    out.push_back(std::move(a));
  };
  char message[256];
  for (auto& [stream, source] : sources_) {
    if (!source.sampled || source.finished || source.warned || !quiet(source, now) ||
        vouched_for_by_status(source, now)) {
      continue;
    }
    source.warned = true;
    if (source.silences > source.silences_sampling) {
      std::snprintf(message, sizeof message,
                    "source %s silent for more than %.1f s: its acquisition counts %llu input "
                    "silence(s) more since its last sample (at %.3f s)",
                    stream.first.c_str(), rule_.silence_s,
                    static_cast<unsigned long long>(source.silences - source.silences_sampling),
                    source.stamp_s);
    } else {
      std::snprintf(message, sizeof message,
                    "source %s silent for more than %.1f s without finishing (last sample at "
                    "%.3f s)%s",
                    stream.first.c_str(), rule_.silence_s, source.stamp_s,
                    source.status_heard ? ", no status either" : "");
    }
    advise(stream, "", source.stamp_s, "source_silent", message);
  }
  for (auto& [key, heard] : estimators_) {
    const auto& [estimator, stream] = key;
    const auto source = sources_.find(stream);
    // Only while its source still publishes, and has published silence_s of sample time past
    // the last estimate: an estimator has nothing to say otherwise (its source finished or fell
    // silent, or this process took the source's last samples later than the estimates).
    if (heard.warned || source == sources_.end() || source->second.finished ||
        quiet(source->second, now) || !quiet(heard, now) ||
        source->second.stamp_s - heard.stamp_s < rule_.silence_s) {
      continue;
    }
    heard.warned = true;
    std::snprintf(message, sizeof message,
                  "estimator %s silent for more than %.1f s while %s publishes (last estimate at "
                  "%.3f s)",
                  estimator.c_str(), rule_.silence_s, stream.first.c_str(), heard.stamp_s);
    advise(stream, estimator, heard.stamp_s, "estimator_silent", message);
  }
}

}  // namespace grindid::advisor
