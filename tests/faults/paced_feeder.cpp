#include "paced_feeder.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

namespace grindid::faults_test {
namespace {

using Clock = std::chrono::steady_clock;
constexpr auto kTick = std::chrono::milliseconds(10);

}  // namespace

PacedFeeder::PacedFeeder(std::string fifo_path, std::string csv_path, double rows_per_s)
    : fifo_path_(std::move(fifo_path)), csv_path_(std::move(csv_path)), rows_per_s_(rows_per_s) {
  if (::mkfifo(fifo_path_.c_str(), 0600) != 0) {
    throw std::runtime_error("mkfifo " + fifo_path_ + ": " + std::strerror(errno));
  }
  std::signal(SIGPIPE, SIG_IGN);
  thread_ = std::thread([this] { run(); });
}

PacedFeeder::~PacedFeeder() {
  stop();
}

void PacedFeeder::stop() {
  stop_ = true;
  if (thread_.joinable()) thread_.join();
}

// Non-blocking throughout, so stop() is never held up by a reader that does not read.
bool PacedFeeder::write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    if (stop_) return false;
    const auto written = ::write(fd, text.data() + done, text.size() - done);
    if (written > 0) {
      done += static_cast<std::size_t>(written);
    } else if (written < 0 && errno == EAGAIN) {
      pollfd ready{fd, POLLOUT, 0};
      ::poll(&ready, 1, static_cast<int>(kTick.count()));
    } else if (written < 0 && errno == EINTR) {
      continue;
    } else {
      reader_gone_ = errno == EPIPE;
      return false;
    }
  }
  return true;
}

void PacedFeeder::run() {
  std::ifstream csv(csv_path_);
  std::vector<std::string> rows;
  std::string header, line;
  std::getline(csv, header);
  while (std::getline(csv, line)) rows.push_back(line + "\n");

  // Opening for writing without a reader fails (ENXIO) instead of blocking: retry until the
  // acquisition opened its end.
  int fd = -1;
  while (!stop_ && fd < 0) {
    fd = ::open(fifo_path_.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd < 0) std::this_thread::sleep_for(kTick);
  }
  if (fd < 0) return;
  if (write_all(fd, header + "\n")) {
    const auto started = Clock::now();
    std::size_t next = 0;
    while (next < rows.size() && !stop_) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
      const auto due = std::min(rows.size(), static_cast<std::size_t>(elapsed * rows_per_s_) + 1);
      std::string chunk;
      for (std::size_t i = next; i < due; ++i) chunk += rows[i];
      rows_written_ = due;  // before the write: a bound even when it fails half-way
      if (!write_all(fd, chunk)) break;
      next = due;
      std::this_thread::sleep_for(kTick);
    }
  }
  ::close(fd);
}

}  // namespace grindid::faults_test
