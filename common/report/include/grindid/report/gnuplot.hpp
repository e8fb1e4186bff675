// Runs gnuplot on a script file and turns every failure into an exception with gnuplot's own
// words, so a broken plot never passes silently.
#pragma once

#include <filesystem>
#include <stdexcept>
#include <string>

namespace grindid::report {

class PlotError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct ProgramResult {
  int exit_code = -1;  // -1 when it could not be started or died by a signal
  std::string output;  // stdout and stderr together
};

// Starts program with one argument, output captured to capture_file; never throws.
ProgramResult run_program(const std::string& program, const std::string& argument,
                          const std::filesystem::path& capture_file);

class Gnuplot {
 public:
  // Checks that gnuplot runs and picks the terminal: `preferred` when available, else "png".
  // Throws PlotError when gnuplot cannot be started or has neither terminal.
  Gnuplot(std::string program, const std::string& preferred_terminal,
          const std::filesystem::path& work_dir);

  const std::string& terminal() const { return terminal_; }
  // The `set terminal ...` line for a PNG of this size.
  std::string terminal_line(int width, int height) const;

  // Writes work_dir/name.gp and runs it. Throws PlotError naming the script and quoting
  // gnuplot's messages on a nonzero exit. Returns gnuplot's messages (warnings) otherwise.
  std::string run(const std::string& name, const std::string& script) const;

 private:
  std::string program_;
  std::string terminal_;
  std::filesystem::path work_dir_;
};

// A gnuplot single-quoted string literal (quotes doubled).
std::string gnuplot_quote(const std::string& text);

}  // namespace grindid::report
