// The netft input against the stand-in sensor process over loopback UDP: 7 kHz for 10 s with
// injected drops, duplicates, reorderings, malformed datagrams and sensor errors. Every
// datagram sent is either published or counted under its fault, and what is published is
// exactly what was sent, in order.
#include <gtest/gtest.h>

#include <cmath>

#include "fake_netft_pattern.hpp"
#include "live_source.hpp"
#include "netft_input.hpp"
#include "sensor_files.hpp"
#include "support/logged_process.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::acquisition {
namespace {

using namespace std::chrono_literals;

TEST(NetftFakeSensor, SevenKilohertzForTenSecondsWithFaultsBalancesAndPublishesExactForces) {
  test::ScratchDir dir("netft-sensor");
  const std::uint64_t records = 70000;
  test::LoggedProcess sensor(
      {GRINDID_FAKE_NETFT, "--port-file", dir.file("port"), "--summary", dir.file("summary"),
       "--rate", "7000", "--count", std::to_string(records), "--inject-every", "100", "--ft-step",
       "1", "--linger", "5"},
      dir.file("sensor.log"));
  const std::string port = test::wait_for_file(dir.file("port"), 5s);
  ASSERT_FALSE(port.empty()) << sensor.log();

  NetftConfig config;
  config.address = "127.0.0.1:" + std::to_string(std::stoi(port));
  config.ft_rate_hz = 7000.0;
  InputPolicy policy;
  policy.silence_timeout_s = 0.5;
  policy.stop_on_silence = true;  // the end of the run: the sensor goes quiet
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  std::uint64_t published = 0;
  dds::SourceCounters counters;
  std::string failure;
  {
    std::vector<std::unique_ptr<LiveInput>> inputs;
    inputs.push_back(std::make_unique<NetftInput>(config, policy, LiveClock::now()));
    LiveSource source(std::move(inputs), 0, AlignerConfig{}, "netft", "netft-test",
                      [&] { return std::chrono::steady_clock::now() > deadline; });
    source.start();
    long long last_k = -1;
    std::uint64_t wrong_force = 0, out_of_order = 0;
    while (auto sample = source.next()) {
      // ft_step 1 at ft_rate_hz 7000: time = k / 7000 names the record.
      const long long k = std::llround(sample->time_s * 7000.0);
      if (k <= last_k) ++out_of_order;
      last_k = k;
      const double expected = test::fake_netft_counts(static_cast<std::uint64_t>(k))[2] / 1.0e6;
      if (sample->force_n != expected) ++wrong_force;  // bitwise: nothing but counts / cpf
      EXPECT_TRUE(std::isnan(sample->penetration_m));  // no motion input: force only
      EXPECT_TRUE(std::isfinite(sample->utc_s));
      ++published;
    }
    counters = source.counters();
    failure = source.failure();
    EXPECT_EQ(wrong_force, 0u);
    EXPECT_EQ(out_of_order, 0u);
  }  // the input sends the stop command here
  EXPECT_NE(failure.find("no record for"), std::string::npos) << failure;
  ASSERT_TRUE(sensor.wait(10s).has_value()) << sensor.log();
  const auto sent = test::read_summary(test::wait_for_file(dir.file("summary"), 1s));
  ASSERT_EQ(sent.at("records"), records);
  const auto count = [&](const char* key) { return static_cast<std::uint64_t>(sent.at(key)); };
  EXPECT_EQ(count("stop_received"), 1u);
  EXPECT_EQ(count("send_errors"), 0u);
  EXPECT_GT(count("dropped"), 100u);  // the faults really were injected
  // received + counted = sent, class by class.
  EXPECT_EQ(counters.received, count("datagrams"));
  EXPECT_EQ(published + counters.duplicated + counters.reordered + counters.malformed +
                counters.sensor_errors,
            count("datagrams"));
  EXPECT_EQ(counters.lost, count("dropped"));
  EXPECT_EQ(counters.duplicated, count("duplicated"));
  EXPECT_EQ(counters.reordered, count("reordered"));
  EXPECT_EQ(counters.malformed, count("malformed"));
  EXPECT_EQ(counters.sensor_errors, count("status_errors"));
  EXPECT_EQ(counters.time_backwards, 0u);
  EXPECT_EQ(published, records - count("dropped") - count("reordered") - count("status_errors"));
  std::printf(
      "sent %llu datagrams (%llu records) in %.2f s; published %llu; lost %llu, "
      "duplicated %llu, reordered %llu, malformed %llu, sensor errors %llu\n",
      static_cast<unsigned long long>(count("datagrams")), static_cast<unsigned long long>(records),
      sent.at("seconds"), static_cast<unsigned long long>(published),
      static_cast<unsigned long long>(counters.lost),
      static_cast<unsigned long long>(counters.duplicated),
      static_cast<unsigned long long>(counters.reordered),
      static_cast<unsigned long long>(counters.malformed),
      static_cast<unsigned long long>(counters.sensor_errors));
}

}  // namespace
}  // namespace grindid::acquisition

namespace grindid::acquisition {
namespace {

using namespace std::chrono_literals;

TEST(NetftFakeSensor, UnderOnBadInputStopTheFirstFaultEndsTheStreamWithItsReason) {
  test::ScratchDir dir("netft-stop");
  test::LoggedProcess sensor(
      {GRINDID_FAKE_NETFT, "--port-file", dir.file("port"), "--summary", dir.file("summary"),
       "--rate", "2000", "--count", "1000", "--inject-every", "100", "--linger", "1"},
      dir.file("sensor.log"));
  const std::string port = test::wait_for_file(dir.file("port"), 5s);
  ASSERT_FALSE(port.empty()) << sensor.log();
  NetftConfig config;
  config.address = "127.0.0.1:" + std::to_string(std::stoi(port));
  InputPolicy policy;
  policy.stop_on_bad_input = true;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  std::vector<std::unique_ptr<LiveInput>> inputs;
  inputs.push_back(std::make_unique<NetftInput>(config, policy, LiveClock::now()));
  LiveSource source(std::move(inputs), 0, AlignerConfig{}, "netft", "netft-test",
                    [&] { return std::chrono::steady_clock::now() > deadline; });
  source.start();
  std::uint64_t published = 0;
  while (source.next()) ++published;
  // The first fault is the record dropped at k = 20 (inject-every 100 / 5): records 0..19 came.
  EXPECT_EQ(published, 20u);
  EXPECT_NE(source.failure().find("lost before rdt_sequence 22"), std::string::npos)
      << source.failure();
  EXPECT_NE(source.failure().find("on_bad_input: stop"), std::string::npos) << source.failure();
  EXPECT_EQ(source.counters().lost, 1u);
  EXPECT_TRUE(sensor.wait(10s).has_value());
}

}  // namespace
}  // namespace grindid::acquisition
