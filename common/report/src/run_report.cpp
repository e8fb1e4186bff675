#include "grindid/report/run_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <optional>
#include <sstream>

#include "grindid/report/advisory_tables.hpp"
#include "grindid/report/gnuplot.hpp"
#include "grindid/report/html_page.hpp"
#include "grindid/report/report_tables.hpp"

namespace grindid::report {
namespace {

namespace fs = std::filesystem;

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path.string());
}

// A private scratch folder for gnuplot data and scripts.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (fs::temp_directory_path() / "grindid-report-XXXXXX").string();
    if (!mkdtemp(pattern.data()))
      throw std::runtime_error("cannot create a temporary folder in " +
                               fs::temp_directory_path().string());
    path_ = pattern;
  }
  ~ScratchDir() {
    if (keep_) return;
    std::error_code ignored;
    fs::remove_all(path_, ignored);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  const fs::path& path() const { return path_; }
  void keep() { keep_ = true; }

 private:
  fs::path path_;
  bool keep_ = false;
};

std::string run_json(const RunReport& report) {
  const auto& run = report.data->run;
  std::ostringstream out;
  out << "{\"run\":{\"run_id\":" << run.run_id << ",\"started_utc\":\""
      << json_escape(run.started_utc) << "\",\"ended_utc\":"
      << (run.ended_utc ? "\"" + json_escape(*run.ended_utc) + "\"" : std::string("null"))
      << ",\"host\":\"" << json_escape(run.host) << "\",\"sources\":[";
  for (std::size_t i = 0; i < report.analyses.size(); ++i) {
    out << (i ? "," : "") << "\"" << json_escape(report.analyses[i].source->name) << "\"";
  }
  out << "]},\n\"tables\":[\n";
  bool first = true;
  for (const auto& table : report.advisory_tables) {
    out << (first ? "" : ",\n") << render_json(table);
    first = false;
  }
  for (const auto& source_tables : report.tables) {
    for (const auto& table : source_tables) {
      out << (first ? "" : ",\n") << render_json(table);
      first = false;
    }
  }
  out << "]}\n";
  return out.str();
}

std::string percent_text(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.3g %%", fraction * 100.0);
  return buffer;
}

}  // namespace

RunReport analyse_run(store::StoreReader& db, std::int64_t run_id, const AnalysisOptions& options) {
  RunReport report;
  auto data = std::make_unique<RunData>(load_run(db, run_id));
  report.data = std::move(data);
  for (const auto& source : report.data->sources) {
    report.analyses.push_back(analyse_source(source, options));
    report.tables.push_back(
        all_tables(report.analyses.back(), report.data->status, options.confidence));
  }
  report.advisory_tables = advisory_tables(report.data->advisories);
  return report;
}

WrittenFiles write_run_report(const RunReport& report, const ReportOptions& options,
                              const fs::path& out_dir, const Progress& progress) {
  auto say = [&](const std::string& m) {
    if (progress) progress(m);
  };
  WrittenFiles files;
  files.folder = out_dir / ("run-" + std::to_string(report.data->run.run_id));
  fs::create_directories(files.folder / "tables");

  // Text, CSV and JSON of every table; file stems are <source>_<table>.
  std::ostringstream text;
  text << "grindid estimator comparison, run " << report.data->run.run_id << " (started "
       << report.data->run.started_utc << ")\n\n";
  for (const auto& analysis : report.analyses) {
    if (!analysis.source->cut_off.empty()) {
      text << "Source " << analysis.source->name << ": " << analysis.source->cut_off << "\n\n";
    }
  }
  // The run's advisories lead: what the process was warned about.
  text << advisory_count_line(report.data->advisories) << "\n\n";
  for (const auto& table : report.advisory_tables) {
    text << render_text(table) << "\n";
    const fs::path base = files.folder / "tables" / table.name;
    files.csv.push_back(base.string() + ".csv");
    files.json.push_back(base.string() + ".json");
    write_text(files.csv.back(), render_csv(table));
    write_text(files.json.back(), render_json(table));
  }
  for (std::size_t s = 0; s < report.analyses.size(); ++s) {
    const std::string stem = safe_name(report.analyses[s].source->name);
    for (const auto& table : report.tables[s]) {
      text << render_text(table) << "\n";
      const fs::path base = files.folder / "tables" / (stem + "_" + table.name);
      files.csv.push_back(base.string() + ".csv");
      files.json.push_back(base.string() + ".json");
      write_text(files.csv.back(), render_csv(table));
      write_text(files.json.back(), render_json(table));
    }
  }
  text << "Method\n";
  for (const auto& note : method_notes(options)) text << "- " << note << "\n";
  files.text = files.folder / "report.txt";
  write_text(files.text, text.str());
  write_text(files.folder / "report.json", run_json(report));
  say("tables written to " + (files.folder / "tables").string());

  std::vector<HtmlSection> sections;
  HtmlSection advisories;
  advisories.heading = "Advisories";
  advisories.paragraph = advisory_count_line(report.data->advisories);
  for (const auto& table : report.advisory_tables) advisories.overview.push_back(&table);
  sections.push_back(std::move(advisories));
  std::optional<ScratchDir> scratch;
  std::optional<Gnuplot> gnuplot;
  if (options.plots.enabled) {
    scratch.emplace();
    gnuplot.emplace(options.plots.gnuplot, options.plots.terminal, scratch->path());
    fs::create_directories(files.folder / "plots");
  }
  for (std::size_t s = 0; s < report.analyses.size(); ++s) {
    const SourceAnalysis& analysis = report.analyses[s];
    HtmlSection section;
    section.heading = "Source " + analysis.source->name;
    if (!analysis.source->cut_off.empty()) section.heading += " (" + analysis.source->cut_off + ")";
    for (std::size_t t = 0; t < report.tables[s].size(); ++t) {
      // table2 and the verdicts lead; the detailed tables follow the figures.
      (t < 2 ? section.overview : section.details).push_back(&report.tables[s][t]);
    }
    if (gnuplot) {
      try {
        section.plots =
            draw_source_plots(analysis, *gnuplot, options.plots, options.analysis.confidence,
                              files.folder / "plots", scratch->path());
      } catch (const PlotError& e) {
        scratch->keep();
        throw PlotError(std::string(e.what()) + " (data and scripts kept in " +
                        scratch->path().string() + ")");
      }
      for (const auto& plot : section.plots) files.png.push_back(plot.path);
      say(std::to_string(section.plots.size()) + " plots drawn for source " +
          analysis.source->name + " with gnuplot terminal " + gnuplot->terminal());
    }
    sections.push_back(std::move(section));
  }
  files.html = files.folder / "report.html";
  write_text(files.html, render_html_page(*report.data, sections, options));
  return files;
}

fs::path write_index(const std::vector<WrittenFiles>& runs, const fs::path& out_dir) {
  std::ostringstream out;
  out << "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>grindid "
         "reports</title></head>\n<body style=\"font-family: sans-serif\">\n<h1>grindid "
         "reports</h1>\n<ul>\n";
  for (const auto& run : runs) {
    const std::string link = fs::relative(run.html, out_dir).string();
    out << "<li><a href=\"" << html_escape(link) << "\">"
        << html_escape(run.folder.filename().string()) << "</a></li>\n";
  }
  out << "</ul>\n</body>\n</html>\n";
  const fs::path index = out_dir / "index.html";
  write_text(index, out.str());
  return index;
}

std::string summary_text(const RunReport& report) {
  std::ostringstream out;
  const auto& run = report.data->run;
  out << "Run " << run.run_id << " (started " << run.started_utc << ")\n";
  out << "  " << advisory_count_line(report.data->advisories) << "\n";
  if (report.analyses.empty()) out << "  no samples or estimates recorded\n";
  for (const auto& analysis : report.analyses) {
    if (analysis.segments.empty()) {
      out << "source " << analysis.source->name << ": no contact segments\n\n";
      continue;
    }
    out << render_text(table2_table(analysis));
    if (analysis.has_truth()) {
      out << "Largest |error| against the truth over the power levels:\n";
      for (const auto& series : analysis.source->estimators) {
        double h = 0.0, b = 0.0, n = 0.0;
        for (const auto& m : analysis.metrics) {
          if (m.estimator_id != series.estimator_id || !m.stiffness.truth_known()) continue;
          h = std::max(h, std::fabs(m.stiffness.relative_error()));
          b = std::max(b, std::fabs(m.damping.relative_error()));
          if (m.exponent.truth_known()) n = std::max(n, std::fabs(m.exponent.relative_error()));
        }
        out << "  " << series.estimator_id << " (" << series.algorithm << "): h " << percent_text(h)
            << ", b " << percent_text(b);
        if (algorithm_estimates_exponent(series.algorithm)) out << ", n " << percent_text(n);
        out << "\n";
      }
    }
    out << "Verdicts:\n";
    for (std::size_t i = 0; i < analysis.segments.size(); ++i) {
      char power[32];
      std::snprintf(power, sizeof power, "%g W", analysis.segments[i].power_w);
      out << "  " << power << ": " << analysis.verdicts[i] << "\n";
    }
    out << "\n";
  }
  return out.str();
}

}  // namespace grindid::report
