// The report's figures, drawn by gnuplot from data files the report writes.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "grindid/report/gnuplot.hpp"
#include "grindid/report/report_options.hpp"
#include "grindid/report/source_analysis.hpp"

namespace grindid::report {

struct PlotFile {
  std::filesystem::path path;  // the PNG
  std::string title;
  std::string caption;
};

// Draws, for one source: h, b (and n) against time for every estimator on one axis with the
// contact segments shaded; settled h, b (and n) against power with interval bars; innovation
// and NIS traces. PNGs go to out_dir, data and scripts to work_dir.
std::vector<PlotFile> draw_source_plots(const SourceAnalysis& analysis, const Gnuplot& gnuplot,
                                        const PlotOptions& options, double confidence,
                                        const std::filesystem::path& out_dir,
                                        const std::filesystem::path& work_dir);

// A file-name-safe form of an id ("sim-1" stays, "a/b c" -> "a_b_c").
std::string safe_name(const std::string& id);

}  // namespace grindid::report
