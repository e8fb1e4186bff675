// Service configuration: values from the YAML file, command-line overrides, and errors that
// name file, line and key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "acquisition_options.hpp"
#include "estimator_options.hpp"
#include "grindid/config/config_error.hpp"
#include "support/scratch_dir.hpp"

namespace grindid {
namespace {

std::string write_config(const std::string& name, const std::string& text) {
  const std::string path = grindid::test::process_scratch_dir().file(name);
  std::ofstream(path) << text;
  return path;
}

// Expects load(file) to throw a ConfigError whose message contains "file:line: key".
template <class Load>
void expect_config_error(Load load, const std::string& file, int line, const std::string& key) {
  try {
    load();
    FAIL() << "no ConfigError";
  } catch (const config::ConfigError& error) {
    const std::string expected = file + ":" + std::to_string(line) + ": " + key;
    EXPECT_NE(std::string(error.what()).find(expected), std::string::npos)
        << error.what() << " lacks " << expected;
  }
}

TEST(AcquisitionOptions, ConfigValuesAndCommandLineOverrides) {
  const auto file = write_config("acq_ok.yaml",
                                 "dds:\n  domain: 7\n  qos_file: my_qos.xml\n"
                                 "service:\n  speed: 0\n  wait_readers: 2\n"
                                 "simulation:\n  seed: 9\n  contact_s: 1\n");
  acquisition::CommandLine line;
  line.common.config_file = file;
  auto options = acquisition::load_options(line);
  EXPECT_EQ(options.domain_id, 7);
  EXPECT_EQ(options.qos_file,
            grindid::test::process_scratch_dir().file("my_qos.xml"));  // next to the config
  EXPECT_EQ(options.speed, 0.0);
  EXPECT_EQ(options.wait_readers, 2);
  EXPECT_EQ(options.simulation.seed, 9u);
  EXPECT_EQ(options.simulation.contact_s, 1.0);

  line.common.domain_id = 12;
  line.speed = 2.0;
  line.seed = 3;
  line.qos_file = "/x/qos.xml";
  options = acquisition::load_options(line);
  EXPECT_EQ(options.domain_id, 12);
  EXPECT_EQ(options.speed, 2.0);
  EXPECT_EQ(options.simulation.seed, 3u);
  EXPECT_EQ(options.qos_file, "/x/qos.xml");
}

TEST(AcquisitionOptions, DomainOutOfRangeNamesFileLineKey) {
  const auto file = write_config("acq_domain.yaml", "service:\n  speed: 1\ndds:\n  domain: 300\n");
  acquisition::CommandLine line;
  line.common.config_file = file;
  expect_config_error([&] { acquisition::load_options(line); }, file, 4, "dds.domain");
}

TEST(AcquisitionOptions, UnknownKeyNamesFileLineKey) {
  const auto file = write_config("acq_unknown.yaml", "service:\n  sped: 1\n");
  acquisition::CommandLine line;
  line.common.config_file = file;
  expect_config_error([&] { acquisition::load_options(line); }, file, 2, "service.sped");
}

TEST(AcquisitionOptions, QueueSizedFromQueueSecondsAtTheStreamRate) {
  const auto file = write_config("acq_queue.yaml",
                                 "service:\n  speed: 2\n  queue_s: 3\n  history_rate_hz: 100\n"
                                 "  ack_stall_timeout_s: 4\n");
  acquisition::CommandLine line;
  line.common.config_file = file;
  const auto options = acquisition::load_options(line);
  EXPECT_EQ(options.queue_s, 3.0);
  EXPECT_EQ(options.ack_stall_timeout_s, 4.0);
  EXPECT_EQ(acquisition::queue_samples(options), 600u);  // 3 s x 100 Hz x speed 2
  // Defaults: 30 s at the simulation's rate.
  const acquisition::AcquisitionOptions defaults;
  EXPECT_EQ(acquisition::queue_samples(defaults),
            static_cast<std::size_t>(std::ceil(30.0 * defaults.simulation.sample_rate_hz)));
}

TEST(AcquisitionOptions, BadQueueSecondsNameFileLineKey) {
  for (const char* value : {"0", "-1", "1e9", ".nan"}) {
    const auto file = write_config("acq_bad_queue.yaml",
                                   std::string("service:\n  speed: 1\n  queue_s: ") + value + "\n");
    acquisition::CommandLine line;
    line.common.config_file = file;
    SCOPED_TRACE(value);
    expect_config_error([&] { acquisition::load_options(line); }, file, 3, "service.queue_s");
  }
}

TEST(AcquisitionOptions, ReplayNeedsAnInputFile) {
  acquisition::CommandLine line;
  line.source = "replay";
  EXPECT_THROW(acquisition::load_options(line), std::invalid_argument);
}

TEST(EstimatorOptions, ConfigEntryWithCommandLineOverrides) {
  const auto file = write_config("est_ok.yaml",
                                 "estimator:\n  id: fast\n  algorithm: rls\n"
                                 "service:\n  exit_when_finished: true\n"
                                 "  source_lost_grace_s: 7.5\n");
  estimator::CommandLine line;
  line.common.config_file = file;
  auto options = estimator::load_options(line);
  EXPECT_EQ(options.estimator.id, "fast");
  EXPECT_EQ(options.estimator.algorithm, "rls");
  EXPECT_TRUE(options.exit_when_finished);
  EXPECT_DOUBLE_EQ(options.source_lost_grace_s, 7.5);

  line.algorithm = "ukf-n";
  line.id = "other";
  line.source_lost_grace_s = 3.0;
  options = estimator::load_options(line);
  EXPECT_EQ(options.estimator.algorithm, "ukf-n");
  EXPECT_EQ(options.estimator.id, "other");
  EXPECT_DOUBLE_EQ(options.source_lost_grace_s, 3.0);
}

TEST(EstimatorOptions, DefaultsWithoutConfig) {
  estimator::CommandLine line;
  const auto options = estimator::load_options(line);
  EXPECT_EQ(options.estimator.algorithm, "ukf");
  EXPECT_EQ(options.estimator.id, "ukf");
  EXPECT_FALSE(options.exit_when_finished);
  EXPECT_DOUBLE_EQ(options.source_lost_grace_s, 30.0);
}

TEST(EstimatorOptions, UnknownAlgorithmOnTheCommandLine) {
  estimator::CommandLine line;
  line.algorithm = "ukff";
  EXPECT_THROW(estimator::load_options(line), std::invalid_argument);
}

TEST(EstimatorOptions, BadConfigValuesNameFileLineKey) {
  const auto file = write_config("est_bad.yaml",
                                 "estimator:\n  algorithm: ukf\nservice:\n  status_period_s: 0\n");
  estimator::CommandLine line;
  line.common.config_file = file;
  expect_config_error([&] { estimator::load_options(line); }, file, 4, "service.status_period_s");

  const auto unknown = write_config("est_unknown.yaml", "estimator:\n  algorithm: ukf\nextra: 1\n");
  line.common.config_file = unknown;
  expect_config_error([&] { estimator::load_options(line); }, unknown, 3, "extra");
}

// The history keeps estimates_history estimates however many go in a batch.
TEST(EstimatorOptions, EstimateHistoryInBatchesKeepsTheSameEstimates) {
  estimator::CommandLine line;
  auto options = estimator::load_options(line);
  EXPECT_EQ(options.estimate_batch, 16u);
  EXPECT_EQ(estimator::estimate_history_batches(options), 30720u);
  line.estimate_batch = 256;
  options = estimator::load_options(line);
  EXPECT_EQ(estimator::estimate_history_batches(options), 1920u);
  options.estimates_history = 1000;  // rounded up: never fewer estimates than asked for
  EXPECT_EQ(estimator::estimate_history_batches(options), 4u);

  const auto file = write_config("est_batch.yaml",
                                 "estimator:\n  algorithm: ukf\nservice:\n  estimate_batch: 257\n");
  estimator::CommandLine from_file;
  from_file.common.config_file = file;
  expect_config_error([&] { estimator::load_options(from_file); }, file, 4,
                      "service.estimate_batch");
}

}  // namespace
}  // namespace grindid
