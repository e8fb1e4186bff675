#include "grindid/report/report_options.hpp"

#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/yaml_document.hpp"

namespace grindid::report {
namespace {

double fraction(const config::MappingReader& m, const std::string& key, double fallback,
                bool include_one) {
  const double v = m.optional<double>(key, fallback);
  if (!(v > 0.0 && (include_one ? v <= 1.0 : v < 1.0))) {
    m.fail(key, std::string("must be in (0, 1") + (include_one ? "]" : ")"));
  }
  return v;
}

ReportOptions parse(const config::YamlDocument& doc) {
  ReportOptions o;
  if (!doc.root() || doc.root().IsNull()) return o;  // an empty file keeps every default
  const config::MappingReader root(doc, doc.root(), "");
  AnalysisOptions& a = o.analysis;
  a.settled_fraction = fraction(root, "settled_fraction", a.settled_fraction, true);
  a.settling_band = fraction(root, "settling_band", a.settling_band, false);
  a.confidence = fraction(root, "confidence", a.confidence, false);
  a.jitter_window_s = root.optional_positive<double>("jitter_window_s", a.jitter_window_s);
  a.min_segment_s = root.optional_non_negative<double>("min_segment_s", a.min_segment_s);
  if (const auto plots = root.optional_child("plots")) {
    PlotOptions& p = o.plots;
    p.enabled = plots->optional<bool>("enabled", p.enabled);
    p.gnuplot = plots->optional<std::string>("gnuplot", p.gnuplot);
    p.terminal = plots->optional<std::string>("terminal", p.terminal);
    if (p.terminal != "pngcairo" && p.terminal != "png") {
      plots->fail("terminal", "expected pngcairo or png, got '" + p.terminal + "'");
    }
    p.width = plots->optional<int>("width", p.width);
    if (p.width < 200 || p.width > 8000) plots->fail("width", "must be in 200..8000 pixels");
    p.height = plots->optional<int>("height", p.height);
    if (p.height < 150 || p.height > 8000) plots->fail("height", "must be in 150..8000 pixels");
    p.max_points = plots->optional<std::size_t>("max_points", p.max_points);
    if (p.max_points < 100) plots->fail("max_points", "must be >= 100");
    p.nis_window_s = plots->optional_positive<double>("nis_window_s", p.nis_window_s);
  }
  root.reject_unknown_keys();
  return o;
}

}  // namespace

ReportOptions load_report_options(const std::string& path) {
  return parse(config::YamlDocument::load(path));
}

ReportOptions parse_report_options(const std::string& yaml_text, const std::string& name) {
  return parse(config::YamlDocument::parse(yaml_text, name));
}

}  // namespace grindid::report
