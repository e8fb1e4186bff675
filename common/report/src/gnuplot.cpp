#include "grindid/report/gnuplot.hpp"

#include <fstream>
#include <sstream>
#include <vector>

#include "grindid/process/process.hpp"

namespace grindid::report {
namespace {

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

void write_file(const std::filesystem::path& path, const std::string& text) {
  std::ofstream out(path);
  out << text;
  if (!out) throw PlotError("cannot write " + path.string());
}

}  // namespace

ProgramResult run_program(const std::string& program, const std::string& argument,
                          const std::filesystem::path& capture_file) {
  ProgramResult result;
  process::SpawnOptions options;
  options.output = process::Output::kFile;
  options.output_file = capture_file.string();
  try {
    process::Process child({program, argument}, options);
    const process::ExitStatus status = child.wait();
    result.output = read_file(capture_file);
    if (status.signaled) {
      result.output += "\n" + status.describe();
    } else {
      result.exit_code = status.code;
    }
  } catch (const process::SpawnError& error) {
    result.output = error.what();
  }
  return result;
}

Gnuplot::Gnuplot(std::string program, const std::string& preferred_terminal,
                 const std::filesystem::path& work_dir)
    : program_(std::move(program)), work_dir_(work_dir) {
  std::vector<std::string> candidates = {preferred_terminal};
  if (preferred_terminal != "png") candidates.push_back("png");
  std::string last_output;
  for (const auto& candidate : candidates) {
    const auto probe = work_dir_ / ("probe-" + candidate + ".gp");
    write_file(probe, "set terminal " + candidate + "\n");
    const ProgramResult r = run_program(program_, probe.string(), work_dir_ / "probe.log");
    if (r.exit_code == 0) {
      terminal_ = candidate;
      return;
    }
    last_output = r.output;
    if (r.exit_code < 0) break;  // gnuplot itself is missing: no point trying another terminal
  }
  throw PlotError("gnuplot ('" + program_ + "') cannot make PNG images: " + last_output +
                  " (install the Debian package gnuplot-nox)");
}

std::string Gnuplot::terminal_line(int width, int height) const {
  std::ostringstream line;
  line << "set terminal " << terminal_ << " size " << width << "," << height;
  if (terminal_ == "pngcairo") line << " enhanced font 'Sans,10'";
  return line.str();
}

std::string Gnuplot::run(const std::string& name, const std::string& script) const {
  const auto script_path = work_dir_ / (name + ".gp");
  write_file(script_path, script);
  const ProgramResult r = run_program(program_, script_path.string(), work_dir_ / (name + ".log"));
  if (r.exit_code != 0) {
    throw PlotError("gnuplot failed on " + script_path.string() + " (exit " +
                    std::to_string(r.exit_code) + "): " + r.output);
  }
  return r.output;
}

std::string gnuplot_quote(const std::string& text) {
  std::string out = "'";
  for (char c : text) {
    if (c == '\'') out += '\'';
    out += c;
  }
  return out + "'";
}

}  // namespace grindid::report
