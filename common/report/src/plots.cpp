#include "grindid/report/plots.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <optional>
#include <sstream>

#include "grindid/estimation/estimator.hpp"
#include "grindid/report/segment_trace.hpp"
#include "grindid/report/statistics.hpp"

namespace grindid::report {
namespace {

namespace fs = std::filesystem;

using Getter = double (*)(const store::EstimateRow&);

struct ParameterPlot {
  std::string key;
  std::string title;
  std::string axis;  // y label
  Getter value;
  double store::TruthRow::*truth;
  ParameterMetrics SegmentMetrics::*metrics;
};

const std::vector<ParameterPlot>& parameter_plots() {
  static const std::vector<ParameterPlot> list = {
      {"stiffness", "contact stiffness h", "h (N/m^n)",
       [](const store::EstimateRow& r) { return r.stiffness; }, &store::TruthRow::stiffness,
       &SegmentMetrics::stiffness},
      {"damping", "contact damping b", "b (N s/m^{n+1})",
       [](const store::EstimateRow& r) { return r.damping; }, &store::TruthRow::damping,
       &SegmentMetrics::damping},
      {"exponent", "Hunt-Crossley exponent n", "n",
       [](const store::EstimateRow& r) { return r.exponent; }, &store::TruthRow::exponent,
       &SegmentMetrics::exponent},
  };
  return list;
}

std::string capitalised(std::string text) {
  if (!text.empty() && text[0] >= 'a' && text[0] <= 'z')
    text[0] = static_cast<char>(text[0] - 'a' + 'A');
  return text;
}

std::size_t stride_for(std::size_t n, std::size_t max_points) {
  return max_points == 0 ? 1 : std::max<std::size_t>(1, (n + max_points - 1) / max_points);
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw PlotError("cannot write plot data " + path.string());
}

std::string num(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

bool in_any_segment(const SourceAnalysis& a, std::uint64_t seq) {
  for (const auto& s : a.segments) {
    if (s.contains(seq)) return true;
  }
  return false;
}

// y range from the 1st..99th percentile of in-contact estimates and the truth, padded, so the
// start-up transient from the initial guess does not flatten the interesting part.
std::pair<double, double> robust_range(const SourceAnalysis& a, const ParameterPlot& p) {
  std::vector<double> values;
  for (const auto& series : a.source->estimators) {
    for (const auto& row : series.rows) {
      if (in_any_segment(a, row.seq)) values.push_back(p.value(row));
    }
  }
  for (const auto& s : a.segments) {
    if (s.truth) values.push_back((*s.truth).*(p.truth));
  }
  double lo = percentile(values, 1.0);
  double hi = percentile(values, 99.0);
  if (!std::isfinite(lo) || !std::isfinite(hi)) return {kNaN, kNaN};
  const double pad = std::max(0.15 * (hi - lo), 0.02 * std::max(std::fabs(lo), std::fabs(hi)));
  return {lo - pad, hi + (pad > 0 ? pad : 1.0)};
}

std::string segment_shading(const SourceAnalysis& a) {
  std::ostringstream s;
  int object = 1;
  for (const auto& seg : a.segments) {
    s << "set object " << object++ << " rect from first " << num(seg.t_begin)
      << ", graph 0 to first " << num(seg.t_end)
      << ", graph 1 behind fillcolor rgb '#e6edf7' fillstyle solid 1.0 noborder\n";
    s << "set label " << object << " " << gnuplot_quote(num(seg.power_w) + " W") << " at first "
      << num(0.5 * (seg.t_begin + seg.t_end)) << ", graph 0.96 center font ',9'\n";
  }
  return s.str();
}

std::string header(const Gnuplot& gnuplot, const PlotOptions& o, const fs::path& png,
                   const std::string& title) {
  std::ostringstream s;
  s << gnuplot.terminal_line(o.width, o.height) << "\n"
    << "set output " << gnuplot_quote(png.string()) << "\n"
    << "set title " << gnuplot_quote(title) << " noenhanced\n"
    << "set grid\nset key below horizontal noenhanced\nset datafile missing 'nan'\n";
  return s.str();
}

// Series without a single finite point are left out: gnuplot fails on a plot with no data.
std::optional<PlotFile> time_plot(const SourceAnalysis& a, const ParameterPlot& p,
                                  const Gnuplot& gnuplot, const PlotOptions& o,
                                  const fs::path& out_dir, const fs::path& work_dir,
                                  const std::string& stem) {
  const std::string name = stem + "_" + p.key + "_time";
  std::ostringstream plot;
  std::string separator = "plot ";
  for (std::size_t i = 0; i < a.source->estimators.size(); ++i) {
    const auto& series = a.source->estimators[i];
    std::ostringstream data;
    bool has_points = false;
    const std::size_t stride = stride_for(series.rows.size(), o.max_points);
    for (std::size_t r = 0; r < series.rows.size(); r += stride) {
      const double v = p.value(series.rows[r]);
      has_points = has_points || std::isfinite(v);
      data << num(series.rows[r].stamp_s) << " " << num(v) << "\n";
    }
    if (!has_points) continue;
    const fs::path file = work_dir / (name + "_" + std::to_string(i) + ".dat");
    write_text(file, data.str());
    plot << separator << gnuplot_quote(file.string()) << " using 1:2 with lines lw 1.5 title "
         << gnuplot_quote(series.estimator_id + " (" + series.algorithm + ")");
    separator = ", \\\n     ";
  }
  if (separator == "plot ") return std::nullopt;
  if (a.has_truth()) {
    std::ostringstream data;
    for (const auto& s : a.segments) {
      if (!s.truth) continue;
      const double v = (*s.truth).*(p.truth);
      data << num(s.t_begin) << " " << num(v) << "\n" << num(s.t_end) << " " << num(v) << "\n\n";
    }
    const fs::path file = work_dir / (name + "_truth.dat");
    write_text(file, data.str());
    plot << separator << gnuplot_quote(file.string())
         << " using 1:2 with lines dashtype 2 lw 2 linecolor rgb 'black' title 'truth'";
  }
  const auto [lo, hi] = robust_range(a, p);
  std::ostringstream script;
  const fs::path png = out_dir / (name + ".png");
  script << header(gnuplot, o, png, capitalised(p.title) + " over time, " + a.source->name)
         << "set xlabel 'time (s)'\nset ylabel " << gnuplot_quote(p.axis) << "\n"
         << segment_shading(a);
  if (std::isfinite(lo) && hi > lo) script << "set yrange [" << num(lo) << ":" << num(hi) << "]\n";
  script << plot.str() << "\n";
  gnuplot.run(name, script.str());
  return PlotFile{
      png, capitalised(p.title) + " over time",
      "Every estimator on one axis; shaded: contact segments with their power set point; "
      "dashed: truth. The y axis covers the 1st-99th percentile of in-contact estimates, so "
      "the start-up transient may be clipped."};
}

// Settled value (or, with against_truth, its error against the truth in %) per power level with
// interval bars, one series per estimator, offset sideways so the bars stay apart.
std::optional<PlotFile> settled_plot(const SourceAnalysis& a, const ParameterPlot& p,
                                     const Gnuplot& gnuplot, const PlotOptions& o,
                                     double confidence, bool against_truth, const fs::path& out_dir,
                                     const fs::path& work_dir, const std::string& stem) {
  const std::string name = stem + "_" + p.key + (against_truth ? "_error" : "_settled");
  double pmin = INFINITY, pmax = -INFINITY;
  for (const auto& s : a.segments) {
    pmin = std::min(pmin, s.power_w);
    pmax = std::max(pmax, s.power_w);
  }
  const double spread = std::isfinite(pmax - pmin) && pmax > pmin ? pmax - pmin : 1000.0;
  const std::size_t k = a.source->estimators.size();
  const double dx = 0.012 * spread;
  std::ostringstream plot;
  std::string separator = "plot ";
  for (std::size_t i = 0; i < k; ++i) {
    const auto& id = a.source->estimators[i].estimator_id;
    std::ostringstream data;
    bool has_points = false;
    for (const auto& m : a.metrics) {
      if (m.estimator_id != id) continue;
      const auto& pm = m.*(p.metrics);
      // As a percentage of the truth when plotting errors, else in the parameter's unit.
      const double scale = against_truth ? 100.0 / pm.truth : 1.0;
      const double offset = against_truth ? 100.0 : 0.0;
      if ((against_truth && !pm.truth_known()) || !std::isfinite(pm.settled.mean)) continue;
      has_points = true;
      const double x = a.segments.at(static_cast<std::size_t>(m.segment)).power_w +
                       (static_cast<double>(i) - 0.5 * static_cast<double>(k - 1)) * dx;
      data << num(x) << " " << num(pm.settled.mean * scale - offset) << " "
           << num(pm.settled.lower() * scale - offset) << " "
           << num(pm.settled.upper() * scale - offset) << "\n";
    }
    if (!has_points) continue;
    const fs::path file = work_dir / (name + "_" + std::to_string(i) + ".dat");
    write_text(file, data.str());
    plot << separator << gnuplot_quote(file.string())
         << " using 1:2:3:4 with yerrorlines lw 1.5 pointsize 1.2 title " << gnuplot_quote(id);
    separator = ", \\\n     ";
  }
  if (separator == "plot ") return std::nullopt;
  if (against_truth) {
    plot << separator << "0 with lines dashtype 2 linecolor rgb 'black' title 'truth'";
  } else if (a.has_truth()) {
    std::ostringstream data;
    for (const auto& s : a.segments) {
      if (s.truth) data << num(s.power_w) << " " << num((*s.truth).*(p.truth)) << "\n";
    }
    const fs::path file = work_dir / (name + "_truth.dat");
    write_text(file, data.str());
    plot
        << separator << gnuplot_quote(file.string())
        << " using 1:2 with linespoints dashtype 2 pointtype 6 linecolor rgb 'black' title 'truth'";
  }
  char level[16];
  std::snprintf(level, sizeof level, "%g", confidence * 100.0);
  const std::string title = against_truth ? "Error of the settled " + p.title + " against the truth"
                                          : "Settled " + p.title + " against power";
  std::ostringstream script;
  const fs::path png = out_dir / (name + ".png");
  script << header(gnuplot, o, png, title + ", " + a.source->name)
         << "set xlabel 'power set point (W)'\nset ylabel "
         << gnuplot_quote(against_truth ? "settled / truth - 1 (%)" : p.axis) << "\n"
         << "set xrange [" << num(pmin - 0.08 * spread) << ":" << num(pmax + 0.08 * spread) << "]\n"
         << "set offsets 0, 0, graph 0.08, graph 0.08\n"
         << plot.str() << "\n";
  gnuplot.run(name, script.str());
  return PlotFile{png, title,
                  std::string("Mean over the settled window with ") + level +
                      " % intervals (autocorrelation-aware); estimators are offset sideways for "
                      "legibility" +
                      (against_truth ? "." : " (the paper's Figure 4, generalised).")};
}

// Innovation (top) and moving-mean NIS (bottom) of the in-contact updates. The moving mean
// restarts in every segment so the gaps do not blend levels.
std::optional<PlotFile> innovation_plot(const SourceAnalysis& a, const Gnuplot& gnuplot,
                                        const PlotOptions& o, const fs::path& out_dir,
                                        const fs::path& work_dir, const std::string& stem) {
  const std::string name = stem + "_innovation_nis";
  std::ostringstream innovation_plot, nis_plot;
  std::string separator = "plot ";
  for (std::size_t i = 0; i < a.source->estimators.size(); ++i) {
    const auto& series = a.source->estimators[i];
    std::ostringstream data;
    bool has_points = false;
    for (const auto& segment : a.segments) {
      std::vector<const store::EstimateRow*> updated;
      for (const auto& row : series.rows) {
        if ((row.flags & estimation::kUpdated) && segment.contains(row.seq))
          updated.push_back(&row);
      }
      if (updated.empty()) continue;
      has_points = true;
      std::vector<double> nis;
      for (const auto* r : updated) nis.push_back(r->nis);
      const double span = updated.back()->stamp_s - updated.front()->stamp_s;
      const double step = updated.size() > 1 ? span / static_cast<double>(updated.size() - 1) : 0.0;
      const std::size_t half =
          step > 0 ? std::max<std::size_t>(1, static_cast<std::size_t>(0.5 * o.nis_window_s / step))
                   : 1;
      const std::vector<double> nis_mean = centred_moving_mean(nis, half);
      const std::size_t stride = stride_for(updated.size() * a.segments.size(), o.max_points);
      for (std::size_t j = 0; j < updated.size(); j += stride) {
        data << num(updated[j]->stamp_s) << " " << num(updated[j]->innovation_n) << " "
             << num(nis_mean[j] > 0 ? nis_mean[j] : kNaN) << "\n";
      }
      data << "\n";  // a blank line: gnuplot does not join the segments across the gap
    }
    if (!has_points) continue;
    const fs::path file = work_dir / (name + "_" + std::to_string(i) + ".dat");
    write_text(file, data.str());
    const std::string title = gnuplot_quote(series.estimator_id);
    innovation_plot << separator << gnuplot_quote(file.string()) << " using 1:2 with lines title "
                    << title;
    nis_plot << separator << gnuplot_quote(file.string()) << " using 1:3 with lines title "
             << title;
    separator = ", \\\n     ";
  }
  if (separator == "plot ") return std::nullopt;
  nis_plot << separator << "1 with lines dashtype 2 linecolor rgb 'black' title 'NIS = 1'";
  PlotOptions tall = o;
  tall.height = o.height * 3 / 2;  // two panels
  std::ostringstream script;
  const fs::path png = out_dir / (name + ".png");
  script << header(gnuplot, tall, png, "") << "set key outside right top vertical\n"
         << "set multiplot layout 2,1 title "
         << gnuplot_quote("Innovation and NIS, " + a.source->name) << " noenhanced\n"
         << segment_shading(a) << "set title 'innovation F - F_{pred} (N)'\nset xlabel ''\n"
         << "set ylabel 'N'\n"
         << innovation_plot.str() << "\n"
         << "set title 'NIS, moving mean over " << num(o.nis_window_s) << " s'\nset logscale y\n"
         << "set xlabel 'time (s)'\nset ylabel 'NIS'\n"
         << nis_plot.str() << "\nunset multiplot\n";
  gnuplot.run(name, script.str());
  return PlotFile{
      png, "Innovation and NIS",
      "Updated, in-contact samples only. A well-tuned filter has NIS near 1; RLS NIS uses the "
      "configured force noise sd."};
}

}  // namespace

std::string safe_name(const std::string& id) {
  std::string out;
  for (char c : id) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '-' || c == '.' || c == '_';
    out += ok ? c : '_';
  }
  return out.empty() ? "unnamed" : out;
}

std::vector<PlotFile> draw_source_plots(const SourceAnalysis& a, const Gnuplot& gnuplot,
                                        const PlotOptions& options, double confidence,
                                        const fs::path& out_dir, const fs::path& work_dir) {
  std::vector<PlotFile> plots;
  if (a.source->estimators.empty()) return plots;
  auto keep = [&](std::optional<PlotFile> plot) {
    if (plot) plots.push_back(std::move(*plot));
  };
  const std::string stem = safe_name(a.source->name);
  const bool with_exponent = a.any_estimates_exponent();
  for (const auto& p : parameter_plots()) {
    if (p.key == "exponent" && !with_exponent) continue;
    keep(time_plot(a, p, gnuplot, options, out_dir, work_dir, stem));
  }
  if (!a.segments.empty()) {
    for (const auto& p : parameter_plots()) {
      if (p.key == "exponent" && !with_exponent) continue;
      keep(settled_plot(a, p, gnuplot, options, confidence, false, out_dir, work_dir, stem));
    }
    for (const auto& p : parameter_plots()) {
      if (!a.has_truth() || (p.key == "exponent" && !with_exponent)) continue;
      keep(settled_plot(a, p, gnuplot, options, confidence, true, out_dir, work_dir, stem));
    }
    keep(innovation_plot(a, gnuplot, options, out_dir, work_dir, stem));
  }
  return plots;
}

}  // namespace grindid::report
