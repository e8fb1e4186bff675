#include "grindid/report/advisory_tables.hpp"

#include <algorithm>
#include <tuple>

#include "grindid/store/queries.hpp"

namespace grindid::report {

Table advisory_count_table(const std::vector<store::AdvisoryRow>& advisories) {
  Table t;
  t.name = "advisory_counts";
  t.title = "Advisories per code and severity";
  t.note = "As grindid-advisor published them and the logger stored them (once each).";
  t.columns = {{"code", "code"}, {"severity", "severity"}, {"count", "count"}};
  for (const auto& c : store::count_advisories(advisories)) {
    t.add_row({c.code, c.severity, c.count});
  }
  return t;
}

Table advisory_list_table(const std::vector<store::AdvisoryRow>& advisories) {
  Table t;
  t.name = "advisories";
  t.title = "Advisories by sample time";
  t.note =
      "time: the sample time the advisory refers to (s since its stream began). value: what was "
      "seen; reference: what it was compared with; limit: the threshold it crossed, in the unit of "
      "value - reference (advisor_rules.hpp).";
  t.columns = {{"stamp_s", "time (s)", 5, 3},
               {"source_id", "source"},
               {"epoch", "epoch"},
               {"estimator_id", "estimator"},
               {"severity", "severity"},
               {"code", "code"},
               {"message", "message"},
               {"value", "value"},
               {"reference", "reference"},
               {"limit", "limit"}};
  std::vector<const store::AdvisoryRow*> sorted;
  for (const auto& a : advisories) sorted.push_back(&a);
  std::stable_sort(sorted.begin(), sorted.end(), [](const auto* a, const auto* b) {
    return std::tie(a->stamp_s, a->source_id, a->epoch, a->estimator_id, a->code) <
           std::tie(b->stamp_s, b->source_id, b->epoch, b->estimator_id, b->code);
  });
  for (const auto* a : sorted) {
    t.add_row({number(a->stamp_s), a->source_id, static_cast<std::int64_t>(a->epoch),
               a->estimator_id, a->severity, a->code, a->message, number(a->value),
               number(a->reference), number(a->limit)});
  }
  return t;
}

std::vector<Table> advisory_tables(const std::vector<store::AdvisoryRow>& advisories) {
  if (advisories.empty()) return {};
  return {advisory_count_table(advisories), advisory_list_table(advisories)};
}

std::string advisory_count_line(const std::vector<store::AdvisoryRow>& advisories) {
  if (advisories.empty()) return "no advisories";
  std::string line = "advisories:";
  bool first = true;
  for (const auto& c : store::count_advisories(advisories)) {
    line += (first ? " " : ", ") + std::to_string(c.count) + " " + c.code + " (" + c.severity + ")";
    first = false;
  }
  return line;
}

}  // namespace grindid::report
