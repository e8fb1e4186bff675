#include "grindid/report/html_page.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "grindid/analysis/settled.hpp"
#include "grindid/report/base64.hpp"

namespace grindid::report {
namespace {

std::string read_binary(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read plot " + path.string());
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return bytes.str();
}

std::string fmt(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%g", v);
  return buffer;
}

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 1.5em; color: #222; max-width: 1400px; }
h1 { font-size: 1.5em; } h2 { font-size: 1.25em; border-bottom: 1px solid #ccc; }
table.grid { border-collapse: collapse; margin: 1em 0 0.3em 0; font-size: 0.85em; }
table.grid caption { text-align: left; font-weight: bold; padding-bottom: 0.3em; }
table.grid th, table.grid td { border: 1px solid #ccc; padding: 2px 6px; }
table.grid th { background: #eef2f8; }
td.num { text-align: right; font-variant-numeric: tabular-nums; }
p.note { font-size: 0.8em; color: #555; max-width: 1100px; }
figure { margin: 1em 0; } figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.85em; color: #444; }
.scroll { overflow-x: auto; }
)";

}  // namespace

std::vector<std::string> method_notes(const ReportOptions& o) {
  const auto& a = o.analysis;
  return {
      "Power levels are the contact segments: maximal runs of consecutive in-contact samples "
      "lasting at least " +
          fmt(a.min_segment_s) + " s; the power is the median set point.",
      "Settled window: the last " + fmt(a.settled_fraction * 100.0) +
          " % of each segment's samples, ending at the estimator's last clean update when the "
          "segment ends in alarms, rejections or skips (the lift-off, at most " +
          fmt(analysis::kSettledMaxTrimS) +
          " s). The settled value is the mean of the estimate there.",
      "Intervals (" + fmt(a.confidence * 100.0) +
          " %): consecutive estimates are strongly autocorrelated, so the standard error uses an "
          "effective sample size n_eff = n / tau, where tau is the integrated autocorrelation "
          "time from Geyer's initial monotone sequence estimator, and a Student t quantile with "
          "n_eff - 1 (at least 1) degrees of freedom. A slowly drifting estimate gets n_eff near "
          "1 and an honest, wide interval.",
      "Settling time: from engagement (first in-contact sample) until the estimate stays within "
      "+-" +
          fmt(a.settling_band * 100.0) +
          " % of its settled value for the rest of the segment; the range recomputes it with the "
          "settled value at both interval ends.",
      "Jitter (the paper's 'vibration and instability'): RMS of the high-passed estimate, i.e. "
      "the estimate minus its centred moving mean over " +
          fmt(a.jitter_window_s) + " s, in the settled window, relative to the settled value.",
      "Pairwise differences are formed sample by sample on the same seq and judged with the "
      "effective sample size of the difference series; force prediction compares squared errors "
      "(Diebold-Mariano style). A difference is significant when its interval excludes zero; "
      "settling times (one realisation each) when their ranges do not overlap.",
      "Force RMSE: predicted_force_n (from the prior state) against the measured force over the "
      "segment. Mean NIS over updated samples: about 1 for a well-tuned filter.",
  };
}

std::string render_html_page(const RunData& data, const std::vector<HtmlSection>& sections,
                             const ReportOptions& options) {
  std::ostringstream out;
  const std::string title = "grindid estimator comparison, run " + std::to_string(data.run.run_id);
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>"
      << html_escape(title) << "</title>\n<style>" << kStyle << "</style>\n</head>\n<body>\n<h1>"
      << html_escape(title) << "</h1>\n<p>Started " << html_escape(data.run.started_utc)
      << ", ended " << html_escape(data.run.ended_utc.value_or("(not closed)")) << ", host "
      << html_escape(data.run.host.empty() ? "?" : data.run.host) << ", domain "
      << (data.run.domain_id ? std::to_string(*data.run.domain_id) : std::string("?"))
      << ", samples stored " << data.run.samples_stored.value_or(-1) << ", estimates stored "
      << data.run.estimates_stored.value_or(-1)
      // Runs recorded before the table existed have no count.
      << (data.run.skips_stored ? ", skipped runs stored " + std::to_string(*data.run.skips_stored)
                                : std::string())
      << ".</p>\n";
  for (const auto& section : sections) {
    out << "<h2>" << html_escape(section.heading) << "</h2>\n";
    if (!section.paragraph.empty()) out << "<p>" << html_escape(section.paragraph) << "</p>\n";
    auto tables = [&](const std::vector<const Table*>& list) {
      for (const Table* table : list) {
        out << "<div class=\"scroll\">\n" << render_html(*table) << "</div>\n";
      }
    };
    tables(section.overview);
    for (const auto& plot : section.plots) {
      out << "<figure><img alt=\"" << html_escape(plot.title) << "\" src=\"data:image/png;base64,"
          << base64_encode(read_binary(plot.path)) << "\">\n<figcaption><b>"
          << html_escape(plot.title) << ".</b> " << html_escape(plot.caption)
          << "</figcaption></figure>\n";
    }
    tables(section.details);
  }
  out << "<h2>Method</h2>\n<ul>\n";
  for (const auto& note : method_notes(options)) out << "<li>" << html_escape(note) << "</li>\n";
  out << "</ul>\n</body>\n</html>\n";
  return out.str();
}

}  // namespace grindid::report
