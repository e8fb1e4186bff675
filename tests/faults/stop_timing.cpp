#include "stop_timing.hpp"

#include <iostream>

namespace grindid::faults_test {

Stop stop_and_time(pipeline_test::Process& process, int signal, std::chrono::milliseconds timeout) {
  const auto sent = std::chrono::steady_clock::now();
  process.send(signal);
  Stop stop;
  const auto code = process.wait(timeout);
  if (code) {
    stop.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - sent).count();
    stop.exit_code = *code;
  } else {
    stop.exit_code = process.wait_or_kill(std::chrono::seconds(0));
  }
  std::cout << process.name() << " exited " << stop.seconds << " s after signal " << signal
            << " (exit code " << stop.exit_code << ")\n";
  return stop;
}

::testing::AssertionResult exited_cleanly_in_time(const Stop& stop) {
  if (stop.seconds < 0.0) return ::testing::AssertionFailure() << "it did not exit (killed)";
  if (stop.exit_code != 0) {
    return ::testing::AssertionFailure() << "it exited with code " << stop.exit_code;
  }
  if (stop.seconds > kMaxStopSeconds) {
    return ::testing::AssertionFailure()
           << "it took " << stop.seconds << " s (bound " << kMaxStopSeconds << " s)";
  }
  return ::testing::AssertionSuccess();
}

}  // namespace grindid::faults_test
