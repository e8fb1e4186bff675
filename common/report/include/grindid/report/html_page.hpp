// The self-contained HTML page of one run: tables as HTML, figures as base64 data URIs.
#pragma once

#include <string>
#include <vector>

#include "grindid/report/plots.hpp"
#include "grindid/report/report_options.hpp"
#include "grindid/report/run_data.hpp"
#include "grindid/report/table.hpp"

namespace grindid::report {

// One source: the overview tables, then the figures, then the detailed tables.
struct HtmlSection {
  std::string heading;
  std::string paragraph;  // under the heading, when not empty
  std::vector<const Table*> overview;
  std::vector<PlotFile> plots;  // read and embedded
  std::vector<const Table*> details;
};

// Throws std::runtime_error when a PNG cannot be read.
std::string render_html_page(const RunData& data, const std::vector<HtmlSection>& sections,
                             const ReportOptions& options);

// One paragraph per method choice, shared by the HTML and the text report.
std::vector<std::string> method_notes(const ReportOptions& options);

}  // namespace grindid::report
