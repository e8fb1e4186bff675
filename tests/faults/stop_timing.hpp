// How long a process takes to exit after a signal: the bound is 2 s after SIGTERM.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <string>

#include "pipeline_fixture.hpp"

namespace grindid::faults_test {

// The tests assert this (2 s plus margin for a loaded 2-core machine).
inline constexpr double kMaxStopSeconds = 2.5;

struct Stop {
  double seconds = -1.0;  // from the signal to the exit; -1: still running after the timeout
  int exit_code = -1;     // as Process::wait_or_kill (-1 when it had to be killed)
};

// Sends signal and waits up to timeout (then SIGKILLs). Prints the time taken, for the record.
Stop stop_and_time(pipeline_test::Process& process, int signal,
                   std::chrono::milliseconds timeout = std::chrono::seconds(30));

// Success when the process exited with code 0 within kMaxStopSeconds of the signal.
::testing::AssertionResult exited_cleanly_in_time(const Stop& stop);

}  // namespace grindid::faults_test
