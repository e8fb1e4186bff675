// Tunable choices of the report (configs/report.yaml); the defaults are the documented ones.
#pragma once

#include <cstddef>
#include <string>

#include "grindid/analysis/settled.hpp"

namespace grindid::report {

struct AnalysisOptions {
  double settled_fraction = analysis::kDefaultSettledFraction;  // of each contact segment
  double settling_band = 0.02;  // settled once the estimate stays within +-2 % of its settled value
  double confidence = 0.95;     // two-sided level of every interval
  double jitter_window_s =
      0.5;                     // high-pass = estimate minus its centred moving mean of this length
  double min_segment_s = 0.5;  // shorter contact runs are blips, not power levels
};

struct PlotOptions {
  bool enabled = true;
  std::string gnuplot = "gnuplot";    // program name or path
  std::string terminal = "pngcairo";  // falls back to "png" when gnuplot lacks pngcairo
  int width = 1100;
  int height = 520;
  std::size_t max_points = 6000;  // per series; longer series are thinned by a fixed stride
  double nis_window_s = 0.5;      // NIS is plotted as a moving mean over this window
};

struct ReportOptions {
  AnalysisOptions analysis;
  PlotOptions plots;
};

// Parses report.yaml; unknown keys and out-of-range values are errors naming file:line:key.
ReportOptions load_report_options(const std::string& path);
ReportOptions parse_report_options(const std::string& yaml_text, const std::string& name);

}  // namespace grindid::report
