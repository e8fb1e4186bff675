// What the kill-and-restart tests share (logger_restart_test, estimator_kill_test,
// acquisition_kill_test): a real-time run in which one process is SIGKILLed at a moment drawn
// from a fixed seed, so each case kills at the same moment in every run, and is started again.
// Each test is a subclass (its own suite name) instantiated with three cases.
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

#include "grindid/store/database.hpp"
#include "pipeline_fixture.hpp"

namespace grindid::faults_test {

struct KillCase {
  int domain;
  unsigned seed;  // chooses the kill moment
};

class KillRestartTest : public pipeline_test::PipelineTest,
                        public ::testing::WithParamInterface<KillCase> {
 protected:
  // A moment in [earliest, latest] drawn with the case's seed.
  std::chrono::milliseconds kill_moment(std::chrono::milliseconds earliest,
                                        std::chrono::milliseconds latest) const;

  // SIGKILL and reap; a failure when it does not die of it.
  static void kill(pipeline_test::Process& process);

  static std::string faults_config(const std::string& file);

  // The end of a run of one stream of source: the file sound, every one of its expected samples
  // stored once (seqs 0..expected-1) and each estimator's estimate of every one of them, once.
  static void expect_every_sample_stored_and_answered(store::Database& db,
                                                      const std::string& source,
                                                      std::uint64_t expected,
                                                      const std::vector<std::string>& estimators);
};

// "seed7": the case's name.
std::string seed_name(const ::testing::TestParamInfo<KillCase>& info);

}  // namespace grindid::faults_test
