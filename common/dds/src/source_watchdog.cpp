#include "grindid/dds/source_watchdog.hpp"

#include <cstdio>

namespace grindid::dds {

const char* to_string(SourceLiveness liveness) {
  switch (liveness) {
    case SourceLiveness::kRunning:
      return "running";
    case SourceLiveness::kSilent:
      return "silent";
    case SourceLiveness::kLost:
      return "lost";
    case SourceLiveness::kFinished:
      return "finished";
  }
  return "unknown";
}

std::string describe(const SourceLivenessChange& change) {
  const double quiet_s = static_cast<double>(change.quiet_for.count()) / 1000.0;
  char text[160];
  switch (change.to) {
    case SourceLiveness::kSilent:
      std::snprintf(text, sizeof text, "silent: no sample for %.1f s (%llu published)", quiet_s,
                    static_cast<unsigned long long>(change.samples_published));
      break;
    case SourceLiveness::kLost:
      std::snprintf(text, sizeof text,
                    "lost: no sample for %.1f s, no status either and no FINISHED (%llu "
                    "published): its stream is cut off",
                    quiet_s, static_cast<unsigned long long>(change.samples_published));
      break;
    default:
      std::snprintf(text, sizeof text, "%s again after %.1f s without samples",
                    to_string(change.to), quiet_s);
      break;
  }
  return "source " + change.source_id + " " + text;
}

bool is_alarm(const SourceLivenessChange& change) {
  return change.to == SourceLiveness::kSilent || change.to == SourceLiveness::kLost;
}

SourceWatchdog::SourceWatchdog(SourceWatchdogSettings settings) : settings_(settings) {}

SourceWatchdog::Source& SourceWatchdog::source(const std::string& source_id,
                                               Clock::time_point now) {
  auto [it, inserted] = sources_.try_emplace(source_id);
  if (inserted) {
    it->second.last_sample = now;
    it->second.last_heard = now;
  }
  return it->second;
}

void SourceWatchdog::on_sample(const std::string& source_id, Clock::time_point now) {
  auto& s = source(source_id, now);
  s.last_sample = now;
  s.last_heard = now;
}

void SourceWatchdog::on_status(const std::string& source_id, bool finished,
                               std::uint64_t samples_published, Clock::time_point now) {
  auto& s = source(source_id, now);
  s.last_heard = now;
  s.samples_published = samples_published;
  if (finished) {
    s.finished = true;
    s.reported = SourceLiveness::kFinished;
  } else if (s.finished) {
    // Restarted: judged afresh from now on, as a new source would be.
    s.finished = false;
    s.last_sample = now;
    s.reported = SourceLiveness::kRunning;
  }
}

SourceLiveness SourceWatchdog::judge(const Source& s, Clock::time_point now) const {
  if (s.finished) return SourceLiveness::kFinished;
  if (now - s.last_heard >= settings_.lost_after) return SourceLiveness::kLost;
  if (now - s.last_sample >= settings_.silent_after) return SourceLiveness::kSilent;
  return SourceLiveness::kRunning;
}

std::vector<SourceLivenessChange> SourceWatchdog::check(Clock::time_point now) {
  std::vector<SourceLivenessChange> changes;
  for (auto& [id, s] : sources_) {
    const auto judged = judge(s, now);
    if (judged == s.reported) continue;
    SourceLivenessChange change;
    change.source_id = id;
    change.from = s.reported;
    change.to = judged;
    change.quiet_for = std::chrono::duration_cast<std::chrono::milliseconds>(now - s.last_sample);
    change.samples_published = s.samples_published;
    s.reported = judged;
    changes.push_back(std::move(change));
  }
  return changes;
}

std::optional<SourceLiveness> SourceWatchdog::state(const std::string& source_id) const {
  const auto it = sources_.find(source_id);
  if (it == sources_.end()) return std::nullopt;
  return it->second.reported;
}

std::optional<SourceWatchdog::Clock::duration> SourceWatchdog::quiet_for(
    const std::string& source_id, Clock::time_point now) const {
  const auto it = sources_.find(source_id);
  if (it == sources_.end()) return std::nullopt;
  return now - it->second.last_heard;
}

}  // namespace grindid::dds
