#include "support/logged_process.hpp"

#include <fstream>
#include <sstream>
#include <thread>

namespace grindid::test {
namespace {

process::SpawnOptions into(const std::string& log_path, LoggedProcess::Log log) {
  process::SpawnOptions options;
  options.output = process::Output::kFile;
  options.output_file = log_path;
  options.append = log == LoggedProcess::Log::kAppend;
  return options;
}

}  // namespace

LoggedProcess::LoggedProcess(std::vector<std::string> argv, std::string log_path, Log log,
                             std::string name)
    : name_(std::move(name)), log_path_(std::move(log_path)), child_(argv, into(log_path_, log)) {}

void LoggedProcess::send(int signal) {
  child_.send(signal);
}

bool LoggedProcess::running() {
  const auto& status = child_.poll();
  if (status) exit_code_ = status->shell_code();
  return !status;
}

std::optional<int> LoggedProcess::wait(std::chrono::milliseconds timeout) {
  const auto status = child_.wait(timeout);
  if (!status) return std::nullopt;
  exit_code_ = status->shell_code();
  return exit_code_;
}

int LoggedProcess::wait_or_kill(std::chrono::milliseconds timeout) {
  if (const auto code = wait(timeout)) return *code;
  kill();
  return -1;
}

void LoggedProcess::kill() {
  exit_code_ = child_.kill().shell_code();
}

bool LoggedProcess::wait_for_log(const std::string& text, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (log().find(text) != std::string::npos) return true;
    if (!running()) return log().find(text) != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

std::string LoggedProcess::log() const {
  std::ifstream in(log_path_);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string LoggedProcess::command() const {
  std::string text;
  for (const auto& arg : child_.argv()) text += (text.empty() ? "" : " ") + arg;
  return text;
}

int run_to_exit(const std::vector<std::string>& argv, const std::string& log_path,
                std::chrono::milliseconds timeout, std::string& output) {
  LoggedProcess child(argv, log_path);
  child.wait_or_kill(timeout);
  output = child.log();
  return child.exit_code();
}

void clean_fastdds_shm() {
  std::string ignored;
  run_to_exit({GRINDID_FASTDDS_TOOL, "shm", "clean"}, "/dev/null", std::chrono::seconds(10),
              ignored);
}

}  // namespace grindid::test
