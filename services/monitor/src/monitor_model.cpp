#include "grindid/monitor/monitor_model.hpp"

#include "grindid/estimation/estimator.hpp"

namespace grindid::monitor {
namespace {

double seconds_between(TimePoint from, TimePoint to) {
  return std::chrono::duration<double>(to - from).count();
}

// Rates from spans shorter than this are mostly arrival jitter.
constexpr double kMinRateSpanS = 0.2;

}  // namespace

const char* to_string(Presence presence) {
  switch (presence) {
    case Presence::kActive:
      return "active";
    case Presence::kStale:
      return "stale";
    case Presence::kFinished:
      return "finished";
    case Presence::kGone:
      return "gone";
    case Presence::kSilent:
      return "silent";
  }
  return "?";
}

MonitorModel::MonitorModel(MonitorSettings settings)
    : settings_(settings), advisories_(settings.advisories) {}

void MonitorModel::add_event(TimePoint now, std::string text) {
  events_.emplace_back(now, std::move(text));
  while (events_.size() > settings_.max_events) events_.pop_front();
}

void MonitorModel::heard(Presenceful& p, const std::string& name, const std::string& writer,
                         TimePoint now) {
  const bool first = p.first_heard == TimePoint{};
  const bool was_stale = !first && now - p.last_heard > settings_.stale_after;
  if (first || p.gone || was_stale) {
    add_event(now, name + (first ? " appeared" : " reappeared"));
    p.first_heard = now;
    last_appearance_ = now;
  }
  p.gone = false;
  p.stale_reported = false;
  if (!writer.empty()) p.writers.insert(writer);
  p.last_heard = now;
}

void MonitorModel::on_estimate(const EstimateUpdate& update, const std::string& writer,
                               TimePoint now) {
  std::lock_guard lock(mutex_);
  Estimator& e = estimators_[update.estimator_id];
  heard(e, update.estimator_id, writer, now);
  e.algorithm = update.algorithm;
  // A new stream (other source, or seq starting over) restarts the rate measurement.
  if (e.latest && (e.latest->source_id != update.source_id || update.seq < e.latest->seq)) {
    e.arrivals.clear();
  }
  e.latest = update;
  e.last_estimate = now;
  e.arrivals.emplace_back(now, update.seq);
  if (update.flags & (estimation::kRejectedGate | estimation::kRejectedNonFinite))
    ++e.rejected_seen;
  if (update.flags & estimation::kCovarianceRepaired) ++e.repaired_seen;
  if (update.flags & estimation::kReopened) ++e.reopened_seen;
}

void MonitorModel::on_skipped_run(const EstimateUpdate& update, const std::string& writer,
                                  TimePoint now) {
  EstimateUpdate shown = update;
  {
    std::lock_guard lock(mutex_);
    const auto it = estimators_.find(update.estimator_id);
    if (it != estimators_.end() && it->second.latest &&
        it->second.latest->source_id == update.source_id &&
        it->second.latest->epoch == update.epoch) {
      const EstimateUpdate& last = *it->second.latest;
      shown.stiffness = last.stiffness;
      shown.damping = last.damping;
      shown.exponent = last.exponent;
      shown.stiffness_sd = last.stiffness_sd;
      shown.damping_sd = last.damping_sd;
      shown.exponent_sd = last.exponent_sd;
    }
  }
  on_estimate(shown, writer, now);
}

void MonitorModel::on_estimator_status(const EstimatorStatusUpdate& update,
                                       const std::string& writer, TimePoint now) {
  std::lock_guard lock(mutex_);
  Estimator& e = estimators_[update.estimator_id];
  heard(e, update.estimator_id, writer, now);
  if (e.algorithm.empty()) e.algorithm = update.algorithm;
  if (update.finished && !(e.status && e.status->finished)) {
    add_event(now, update.estimator_id + " finished");
  }
  e.status = update;
}

void MonitorModel::on_source_status(const SourceStatusUpdate& update, const std::string& writer,
                                    TimePoint now) {
  std::lock_guard lock(mutex_);
  Source& s = sources_[update.source_id];
  heard(s, "source " + update.source_id, writer, now);
  if (update.finished && !s.status.finished)
    add_event(now, "source " + update.source_id + " finished");
  s.status = update;
  if (source_watchdog_.state(update.source_id)) {
    source_watchdog_.on_status(update.source_id, update.finished, update.samples_published, now);
  }
}

void MonitorModel::on_source_sample(const std::string& source_id, TimePoint now) {
  std::lock_guard lock(mutex_);
  source_watchdog_.on_sample(source_id, now);
}

std::string MonitorModel::on_advisory(const AdvisoryUpdate& update, TimePoint published,
                                      TimePoint now) {
  std::lock_guard lock(mutex_);
  std::string skipped = advisories_.add(update, published);
  if (skipped.empty() && update.severity == advisor::severity_name(advisor::Severity::kAlarm)) {
    add_event(now, "ALARM " + update.code + " on source " + update.source_id +
                       (update.estimator_id.empty() ? "" : " (" + update.estimator_id + ")"));
  }
  return skipped;
}

void MonitorModel::on_writer_lost(const std::string& writer, TimePoint now) {
  std::lock_guard lock(mutex_);
  auto forget = [&](Presenceful& p, const std::string& name) {
    if (p.writers.erase(writer) > 0 && p.writers.empty() && !p.gone) {
      p.gone = true;
      add_event(now, name + " disappeared (left the domain)");
    }
  };
  for (auto& [id, e] : estimators_) forget(e, id);
  for (auto& [id, s] : sources_) forget(s, "source " + id);
}

Presence MonitorModel::presence_of(const Presenceful& p, bool finished, TimePoint now) const {
  if (p.gone) return Presence::kGone;
  if (finished) return Presence::kFinished;
  if (now - p.last_heard > settings_.stale_after) return Presence::kStale;
  return Presence::kActive;
}

double MonitorModel::rate_of(Estimator& e, TimePoint now) const {
  while (!e.arrivals.empty() && now - e.arrivals.front().first > settings_.rate_window) {
    e.arrivals.pop_front();
  }
  if (e.arrivals.size() < 2) return e.latest ? 0.0 : kNoValue;
  const double span = seconds_between(e.arrivals.front().first, e.arrivals.back().first);
  if (span < kMinRateSpanS) return kNoValue;
  // seq counts every estimate, including any a small reader history dropped.
  return static_cast<double>(e.arrivals.back().second - e.arrivals.front().second) / span;
}

Snapshot MonitorModel::snapshot(TimePoint now) {
  std::lock_guard lock(mutex_);
  Snapshot snap;
  auto note_stale = [&](Presenceful& p, Presence presence, const std::string& name) {
    if (presence == Presence::kStale && !p.stale_reported) {
      p.stale_reported = true;
      add_event(
          now,
          name + " went stale (silent for " +
              std::to_string(
                  std::chrono::duration_cast<std::chrono::seconds>(settings_.stale_after).count()) +
              " s)");
    }
  };
  for (auto& [id, e] : estimators_) {
    EstimatorRow row;
    row.estimator_id = id;
    row.algorithm = e.algorithm;
    row.latest = e.latest;
    row.status = e.status;
    row.rate_hz = rate_of(e, now);
    row.rejected = e.status ? e.status->rejected : e.rejected_seen;
    row.repaired = e.status ? e.status->repaired : e.repaired_seen;
    row.reopened = e.status ? e.status->reopened : e.reopened_seen;
    if (e.latest) row.estimate_age_s = seconds_between(e.last_estimate, now);
    row.heard_age_s = seconds_between(e.last_heard, now);
    row.presence = presence_of(e, e.status && e.status->finished, now);
    if (row.presence == Presence::kGone) row.rate_hz = kNoValue;  // no rate for what left
    row.is_new = row.presence == Presence::kActive && now - e.first_heard < settings_.new_for;
    note_stale(e, row.presence, id);
    snap.estimators.push_back(std::move(row));
  }
  for (const auto& change : source_watchdog_.check(now)) add_event(now, dds::describe(change));
  for (auto& [id, s] : sources_) {
    SourceRow row;
    row.status = s.status;
    row.age_s = seconds_between(s.last_heard, now);
    row.presence = presence_of(s, s.status.finished, now);
    const auto liveness = source_watchdog_.state(id);
    if (row.presence == Presence::kActive && liveness &&
        (*liveness == dds::SourceLiveness::kSilent || *liveness == dds::SourceLiveness::kLost)) {
      row.presence = Presence::kSilent;
    }
    row.is_new = row.presence == Presence::kActive && now - s.first_heard < settings_.new_for;
    note_stale(s, row.presence, "source " + id);
    snap.sources.push_back(std::move(row));
  }
  for (const auto& [when, text] : events_)
    snap.events.push_back({seconds_between(when, now), text});
  snap.advisories = advisories_.summary(now);
  return snap;
}

std::size_t MonitorModel::estimator_count() const {
  std::lock_guard lock(mutex_);
  return estimators_.size();
}

std::optional<TimePoint> MonitorModel::last_appearance() const {
  std::lock_guard lock(mutex_);
  return last_appearance_;
}

}  // namespace grindid::monitor
