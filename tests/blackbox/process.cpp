#include "process.hpp"

#include <fstream>
#include <sstream>
#include <thread>

namespace grindid::pipeline_test {
namespace {

process::SpawnOptions appending_to(const std::string& log_path) {
  process::SpawnOptions options;
  options.output = process::Output::kFile;
  options.output_file = log_path;
  options.append = true;
  return options;
}

}  // namespace

Process::Process(std::string name, std::vector<std::string> argv, std::string log_path)
    : name_(std::move(name)),
      log_path_(std::move(log_path)),
      child_(argv, appending_to(log_path_)) {}

void Process::send(int signal) {
  child_.send(signal);
}

bool Process::running() {
  return child_.running();
}

std::optional<int> Process::wait(std::chrono::milliseconds timeout) {
  if (const auto status = child_.wait(timeout)) return status->shell_code();
  return std::nullopt;
}

int Process::wait_or_kill(std::chrono::milliseconds timeout) {
  if (const auto code = wait(timeout)) return *code;
  child_.kill();
  return -1;
}

bool Process::wait_for_log(const std::string& text, std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < deadline) {
    if (log().find(text) != std::string::npos) return true;
    if (!running()) return log().find(text) != std::string::npos;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

std::string Process::log() const {
  std::ifstream in(log_path_);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string Process::command() const {
  std::string text;
  for (const auto& arg : child_.argv()) text += (text.empty() ? "" : " ") + arg;
  return text;
}

}  // namespace grindid::pipeline_test
