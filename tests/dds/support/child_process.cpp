#include "child_process.hpp"

#include <csignal>
#include <fstream>
#include <sstream>

namespace grindid::test {
namespace {

process::SpawnOptions into(const std::string& log_path) {
  process::SpawnOptions options;
  options.output = process::Output::kFile;
  options.output_file = log_path;
  return options;
}

}  // namespace

ChildProcess::ChildProcess(std::vector<std::string> argv, std::string log_path)
    : log_path_(std::move(log_path)), child_(argv, into(log_path_)) {}

bool ChildProcess::running() {
  const auto& status = child_.poll();
  if (status) exit_code_ = status->shell_code();
  return !status;
}

bool ChildProcess::wait_for_exit(std::chrono::milliseconds timeout) {
  const auto status = child_.wait(timeout);
  if (status) exit_code_ = status->shell_code();
  return status.has_value();
}

void ChildProcess::terminate() {
  child_.send(SIGTERM);
}

void ChildProcess::kill() {
  exit_code_ = child_.kill().shell_code();
}

std::string ChildProcess::output() const {
  std::ifstream in(log_path_);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

int run_to_exit(const std::vector<std::string>& argv, const std::string& log_path,
                std::chrono::milliseconds timeout, std::string& output) {
  ChildProcess child(argv, log_path);
  if (!child.wait_for_exit(timeout)) child.kill();
  output = child.output();
  return child.exit_code();
}

void clean_fastdds_shm() {
  std::string ignored;
  run_to_exit({GRINDID_FASTDDS_TOOL, "shm", "clean"}, "/dev/null", std::chrono::seconds(10),
              ignored);
}

}  // namespace grindid::test
