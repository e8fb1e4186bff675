#include "grindid/app/stop_signal.hpp"

#include <algorithm>
#include <atomic>
#include <csignal>
#include <thread>

namespace grindid::app {
namespace {

std::atomic<int> g_signal{0};
std::atomic<bool> g_requested{false};

extern "C" void on_stop_signal(int number) {
  g_signal.store(number);
  g_requested.store(true);
}

}  // namespace

StopSignal::StopSignal() {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaction(SIGINT, &action, nullptr);
  sigaction(SIGTERM, &action, nullptr);
}

StopSignal::~StopSignal() {
  std::signal(SIGINT, SIG_DFL);
  std::signal(SIGTERM, SIG_DFL);
}

bool StopSignal::requested() const {
  return g_requested.load();
}

bool StopSignal::wait_for(std::chrono::milliseconds timeout) const {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (!requested()) {
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) return false;
    std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(
        deadline - now, std::chrono::milliseconds(10)));
  }
  return true;
}

void StopSignal::request() {
  g_requested.store(true);
}

int StopSignal::signal_number() const {
  return g_signal.load();
}

}  // namespace grindid::app
