#include "grindid/monitor/advisory_board.hpp"

#include <algorithm>
#include <cmath>

namespace grindid::monitor {

std::size_t severity_index(advisor::Severity severity) {
  return static_cast<std::size_t>(severity);
}

AdvisoryBoard::AdvisoryBoard(AdvisorySettings settings) : settings_(settings) {}

std::string AdvisoryBoard::add(const AdvisoryUpdate& update, TimePoint published) {
  const auto severity = advisor::parse_severity(update.severity);
  std::string defect;
  if (update.source_id.empty()) {
    defect = "no source id";
  } else if (update.code.empty()) {
    defect = "no code";
  } else if (!severity) {
    defect = "unknown severity '" + update.severity + "'";
  } else if (!std::isfinite(update.stamp_s)) {
    defect = "sample time not finite";
  }
  if (!defect.empty()) {
    ++invalid_;
    return defect;
  }
  ++received_[severity_index(*severity)];
  const Key key{update.source_id, update.epoch, update.code, update.estimator_id};
  auto found = active_.find(key);
  // A writer's history can arrive after its newer advisories (another writer, a late join).
  if (found != active_.end() && found->second.published > published) return {};
  Entry& entry = active_[key];
  entry.published = published;
  entry.row = AdvisoryRow{update.source_id, update.epoch,   update.estimator_id, update.code,
                          *severity,        update.message, update.stamp_s,      0.0};
  return {};
}

AdvisorySummary AdvisoryBoard::summary(TimePoint now) {
  AdvisorySummary out;
  out.received_counts = received_;
  out.invalid = invalid_;
  std::map<std::string, std::vector<const Entry*>> by_source;
  for (auto it = active_.begin(); it != active_.end();) {
    if (now - it->second.published > settings_.active_for) {
      it = active_.erase(it);
      continue;
    }
    by_source[it->second.row.source_id].push_back(&it->second);
    ++out.active_counts[severity_index(it->second.row.severity)];
    ++it;
  }
  for (auto& [source, entries] : by_source) {
    std::stable_sort(entries.begin(), entries.end(),
                     [](const Entry* a, const Entry* b) { return a->published > b->published; });
    const std::size_t shown = std::min(entries.size(), settings_.max_per_source);
    out.hidden += entries.size() - shown;
    for (std::size_t i = 0; i < shown; ++i) {
      AdvisoryRow row = entries[i]->row;
      row.age_s = std::max(0.0, std::chrono::duration<double>(now - entries[i]->published).count());
      out.active.push_back(std::move(row));
    }
  }
  return out;
}

}  // namespace grindid::monitor
