#include "grindid/analysis/settled_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <string>

namespace grindid::analysis {
namespace {

struct Quantity {
  const char* title;
  const char* format;  // printf format of one value
  std::function<double(const SegmentSummary&)> mean;
  std::function<double(const SegmentSummary&)> sd;
  std::function<double(const SegmentTruth&)> truth;
};

std::string printf_string(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

// Columns on a terminal: UTF-8 continuation bytes ("±" is two bytes) take no column.
std::size_t display_width(const std::string& text) {
  std::size_t columns = 0;
  for (unsigned char c : text) columns += (c & 0xC0) != 0x80 ? 1 : 0;
  return columns;
}

std::string pad_left(const std::string& text, std::size_t width) {
  const std::size_t columns = display_width(text);
  return columns >= width ? text : std::string(width - columns, ' ') + text;
}

std::string cell(const Quantity& q, const SegmentSummary& s, const SegmentTruth* truth) {
  // Said in the cell, where the value would be: a partial value must not pass for a result.
  if (!s.complete()) return to_string(s.status);
  std::string text = printf_string(q.format, q.mean(s)) + " ± " + printf_string(q.format, q.sd(s));
  if (truth != nullptr && std::isfinite(q.truth(*truth)) && q.truth(*truth) != 0.0) {
    const double error = (q.mean(s) - q.truth(*truth)) / q.truth(*truth);
    text += " (" + printf_string("%+.2f", 100.0 * error) + " %)";
  }
  return text;
}

std::size_t segment_rows(const SettledTable& table) {
  std::size_t rows = table.truth.size();
  for (const auto& e : table.estimators) rows = std::max(rows, e.segments.size());
  return rows;
}

const SegmentSummary* find_segment(const EstimatorSegments& e, std::size_t row) {
  return row < e.segments.size() ? &e.segments[row] : nullptr;
}

double row_power(const SettledTable& table, std::size_t row) {
  for (const auto& e : table.estimators) {
    if (const auto* s = find_segment(e, row)) return s->power_w;
  }
  return 0.0;
}

std::string format_block(const SettledTable& table, const Quantity& q) {
  const std::size_t rows = segment_rows(table);
  const bool with_truth = !table.truth.empty();
  std::vector<std::vector<std::string>> grid;
  std::vector<std::string> header = {"seg", "P (W)"};
  if (with_truth) header.push_back("truth");
  for (const auto& e : table.estimators) header.push_back(e.estimator_id);
  grid.push_back(header);
  for (std::size_t row = 0; row < rows; ++row) {
    const SegmentTruth* truth = row < table.truth.size() ? &table.truth[row] : nullptr;
    std::vector<std::string> line = {std::to_string(row),
                                     printf_string("%.0f", row_power(table, row))};
    if (with_truth) {
      const bool known = truth != nullptr && std::isfinite(q.truth(*truth));
      line.push_back(known ? printf_string(q.format, q.truth(*truth)) : "-");
    }
    for (const auto& e : table.estimators) {
      const auto* s = find_segment(e, row);
      line.push_back(s ? cell(q, *s, truth) : "-");
    }
    grid.push_back(line);
  }
  std::vector<std::size_t> widths(header.size(), 0);
  for (const auto& line : grid) {
    for (std::size_t c = 0; c < line.size(); ++c) {
      widths[c] = std::max(widths[c], display_width(line[c]));
    }
  }
  std::string out = std::string(q.title) + "\n";
  for (const auto& line : grid) {
    for (std::size_t c = 0; c < line.size(); ++c) {
      out += (c ? "  " : "") + pad_left(line[c], widths[c]);
    }
    out += "\n";
  }
  return out;
}

}  // namespace

std::vector<SegmentTruth> truth_from_segments(const std::vector<SegmentSummary>& segments) {
  std::vector<SegmentTruth> truth;
  for (const auto& s : segments)
    truth.push_back({s.stiffness_mean, s.damping_mean, s.exponent_mean});
  return truth;
}

std::string format_settled_table(const SettledTable& table) {
  const std::vector<Quantity> quantities = {
      {"Damping b (N*s/m^(n+1))", "%.2f", [](const SegmentSummary& s) { return s.damping_mean; },
       [](const SegmentSummary& s) { return s.damping_sd; },
       [](const SegmentTruth& t) { return t.damping; }},
      {"Stiffness h (N/m^n)", "%.1f", [](const SegmentSummary& s) { return s.stiffness_mean; },
       [](const SegmentSummary& s) { return s.stiffness_sd; },
       [](const SegmentTruth& t) { return t.stiffness; }},
      {"Exponent n", "%.4f", [](const SegmentSummary& s) { return s.exponent_mean; },
       [](const SegmentSummary& s) { return s.exponent_sd; },
       [](const SegmentTruth& t) { return t.exponent; }},
  };
  std::string out = "Settled estimates: mean ± sd over the last " +
                    printf_string("%.0f", 100.0 * table.settled_fraction) +
                    " % of each contact segment (before its lift-off)";
  out += table.truth.empty() ? "\n" : " (relative error vs truth in brackets)\n";
  if (segment_rows(table) == 0) return out + "no contact segments found\n";
  for (const auto& q : quantities) out += "\n" + format_block(table, q);
  return out;
}

std::vector<std::string> segments_without_settled_value(const SettledTable& table) {
  std::vector<std::string> out;
  for (const auto& e : table.estimators) {
    for (const auto& s : e.segments) {
      if (s.complete()) continue;
      out.push_back(e.estimator_id + " segment " + std::to_string(s.segment) + ": " +
                    to_string(s.status) + " (" + std::to_string(s.settled_estimates) + " of " +
                    std::to_string(s.settled_samples) + " settled-window samples answered, " +
                    std::to_string(s.updates) + " updates)");
    }
  }
  return out;
}

}  // namespace grindid::analysis
