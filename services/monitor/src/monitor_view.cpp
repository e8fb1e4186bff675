#include "grindid/monitor/monitor_view.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

namespace grindid::monitor {
namespace {

using Row = std::vector<std::string>;

std::string fixed(double v, int decimals) {
  if (!std::isfinite(v)) return "-";
  char buffer[48];
  std::snprintf(buffer, sizeof buffer, "%.*f", decimals, v);
  return buffer;
}

std::string count(std::uint64_t v) {
  return std::to_string(v);
}

// Left-aligned columns separated by two spaces, one line per row (without its newline); the
// first row is the heading.
std::vector<std::string> column_lines(const std::vector<Row>& rows) {
  std::vector<std::size_t> width;
  for (const auto& row : rows) {
    width.resize(std::max(width.size(), row.size()), 0);
    for (std::size_t c = 0; c < row.size(); ++c) width[c] = std::max(width[c], row[c].size());
  }
  std::vector<std::string> lines;
  for (const auto& row : rows) {
    std::string line = "  ";
    for (std::size_t c = 0; c < row.size(); ++c) {
      line += row[c];
      if (c + 1 < row.size()) line += std::string(width[c] - row[c].size() + 2, ' ');
    }
    lines.push_back(std::move(line));
  }
  return lines;
}

std::string columns(const std::vector<Row>& rows) {
  std::string out;
  for (const auto& line : column_lines(rows)) out += line + "\n";
  return out;
}

// Upper case for alarms, so they stand out without colour too (--once, --plain, logs).
std::string severity_text(advisor::Severity severity) {
  return severity == advisor::Severity::kAlarm ? "ALARM" : advisor::severity_name(severity);
}

std::string severity_counts(const SeverityCounts& counts) {
  std::string out;
  for (const auto s :
       {advisor::Severity::kAlarm, advisor::Severity::kWarning, advisor::Severity::kInfo}) {
    if (!out.empty()) out += ", ";
    out += count(counts[severity_index(s)]) + " " + advisor::severity_name(s);
  }
  return out;
}

std::string advisories_section(const AdvisorySummary& a, bool ansi) {
  std::uint64_t active = 0, received = 0;
  for (std::size_t i = 0; i < a.active_counts.size(); ++i) {
    active += a.active_counts[i];
    received += a.received_counts[i];
  }
  std::string out = "\nADVISORIES (" + count(active) +
                    " active: " + severity_counts(a.active_counts) + "; received " +
                    count(received) + ": " + severity_counts(a.received_counts);
  if (a.invalid > 0) out += "; " + count(a.invalid) + " invalid skipped";
  out += ")\n";
  if (a.active.empty()) return out + "  (none active)\n";
  std::vector<Row> rows = {{"source", "severity", "code", "estimator", "age s", "message"}};
  for (const auto& r : a.active) {
    rows.push_back({stream_name(r.source_id, r.epoch), severity_text(r.severity), r.code,
                    r.estimator_id.empty() ? "-" : r.estimator_id, fixed(r.age_s, 1), r.message});
  }
  const auto lines = column_lines(rows);
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const bool alarm = i > 0 && a.active[i - 1].severity == advisor::Severity::kAlarm;
    out += alarm && ansi ? "\x1b[1;31m" + lines[i] + "\x1b[0m\n" : lines[i] + "\n";
  }
  if (a.hidden > 0) out += "  (" + count(a.hidden) + " older active ones not shown)\n";
  return out;
}

std::string state_text(Presence presence, bool is_new) {
  return is_new ? "new" : to_string(presence);
}

}  // namespace

std::string value_with_sd(double value, double sd) {
  if (!std::isfinite(value)) return "-";
  char buffer[64];
  if (std::isfinite(sd)) {
    std::snprintf(buffer, sizeof buffer, "%.5g +- %.3g", value, sd);
  } else {
    std::snprintf(buffer, sizeof buffer, "%.5g", value);
  }
  return buffer;
}

std::string stream_name(const std::string& source_id, std::uint64_t epoch) {
  if (epoch == 0) return source_id;
  char buffer[16];
  std::snprintf(buffer, sizeof buffer, "@%06llx",
                static_cast<unsigned long long>(epoch & 0xffffffULL));
  return source_id + buffer;
}

std::string render(const Snapshot& snapshot, const ViewOptions& options) {
  std::ostringstream out;
  if (options.ansi) out << "\x1b[H\x1b[2J";
  out << "grindid-monitor  domain " << options.domain_id;
  if (!options.clock_text.empty()) out << "  " << options.clock_text;
  out << "\n\nSOURCES (" << snapshot.sources.size() << ")\n";
  if (snapshot.sources.empty()) {
    out << "  (none seen yet)\n";
  } else {
    std::vector<Row> rows = {
        {"source", "kind", "state", "rate Hz", "contact", "power W", "published", "age s"}};
    for (const auto& s : snapshot.sources) {
      rows.push_back({stream_name(s.status.source_id, s.status.epoch),
                      s.status.source_kind.empty() ? "-" : s.status.source_kind,
                      state_text(s.presence, s.is_new), fixed(s.status.rate_hz, 1),
                      s.status.in_contact ? "yes" : "no", fixed(s.status.power_setpoint_w, 0),
                      count(s.status.samples_published), fixed(s.age_s, 1)});
    }
    out << columns(rows);
  }
  out << "\nESTIMATORS (" << snapshot.estimators.size() << ")\n";
  if (snapshot.estimators.empty()) {
    out << "  (none seen yet)\n";
  } else {
    std::vector<Row> rows = {{"estimator", "algorithm", "state", "source", "h (N/m^n)",
                              "b (N s/m^(n+1))", "n", "rate/s", "rejected", "repaired", "reopened",
                              "age s"}};
    for (const auto& e : snapshot.estimators) {
      const auto& l = e.latest;
      rows.push_back(
          {e.estimator_id, e.algorithm.empty() ? "-" : e.algorithm,
           state_text(e.presence, e.is_new), l ? stream_name(l->source_id, l->epoch) : "-",
           l ? value_with_sd(l->stiffness, l->stiffness_sd) : "-",
           l ? value_with_sd(l->damping, l->damping_sd) : "-",
           l ? value_with_sd(l->exponent, l->exponent_sd) : "-", fixed(e.rate_hz, 1),
           count(e.rejected), count(e.repaired), count(e.reopened), fixed(e.estimate_age_s, 2)});
    }
    out << columns(rows);
  }
  out << advisories_section(snapshot.advisories, options.ansi);
  if (!snapshot.events.empty()) {
    out << "\nEVENTS\n";
    for (const auto& event : snapshot.events) {
      out << "  " << fixed(event.age_s, 1) << " s ago  " << event.text << "\n";
    }
  }
  if (!options.footer.empty()) out << "\n" << options.footer << "\n";
  return out.str();
}

}  // namespace grindid::monitor
