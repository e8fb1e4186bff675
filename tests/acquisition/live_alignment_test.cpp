// Two live inputs on one clock: force from the stand-in Net F/T sensor (1 kHz), motion from a
// TCP line feed that stops after a while. Every sample has the sensor's clock and its force
// exactly as sent; while the feed runs, samples carry its latest motion; once it has stopped,
// samples are stale (counted) and published force-only.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <map>
#include <sstream>
#include <thread>

#include "fake_netft_pattern.hpp"
#include "grindid/config/input_mapping.hpp"
#include "live_source.hpp"
#include "netft_input.hpp"
#include "sensor_files.hpp"
#include "stream_input.hpp"
#include "support/logged_process.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::acquisition {
namespace {

using namespace std::chrono_literals;

double motion_x(int i) {
  return 1.0e-3 + 1.0e-7 * i;
}

TEST(LiveAlignment, ForceFromNetftMotionFromAStreamStaleOnceTheStreamStops) {
  test::ScratchDir dir("live-alignment");
  const std::uint64_t records = 1500;
  test::LoggedProcess sensor(
      {GRINDID_FAKE_NETFT, "--port-file", dir.file("port"), "--summary", dir.file("summary"),
       "--rate", "1000", "--count", std::to_string(records), "--ft-step", "7", "--linger", "5"},
      dir.file("sensor.log"));
  const std::string port = test::wait_for_file(dir.file("port"), 5s);
  ASSERT_FALSE(port.empty()) << sensor.log();

  NetftConfig netft;
  netft.address = "127.0.0.1:" + std::to_string(std::stoi(port));
  InputPolicy policy;
  policy.silence_timeout_s = 0.5;
  policy.stop_on_silence = true;  // ends the run once the sensor has sent everything
  AlignerConfig aligner;
  aligner.max_staleness_s = 0.05;
  std::vector<std::unique_ptr<LiveInput>> inputs;
  inputs.push_back(std::make_unique<NetftInput>(netft, policy, LiveClock::now()));
  auto motion =
      std::make_unique<StreamInput>(StreamConfig{"tcp://127.0.0.1:0"},
                                    config::simulator_input_mapping(), policy, LiveClock::now());
  const std::uint16_t motion_port = motion->port();
  inputs.push_back(std::move(motion));
  const auto deadline = std::chrono::steady_clock::now() + 30s;
  LiveSource source(std::move(inputs), 0, aligner, "live", "live-test",
                    [&] { return std::chrono::steady_clock::now() > deadline; });

  // The motion feed: a line every 2 ms for 0.5 s, then the peer goes away.
  std::map<double, int> line_of_x;
  for (int i = 0; i < 250; ++i) line_of_x[motion_x(i)] = i;
  std::thread feed([&] {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in to{};
    to.sin_family = AF_INET;
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    to.sin_port = htons(motion_port);
    ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&to), sizeof to), 0);
    const std::string header = "t,x_m,xdot,F_N,P_W,contact\n";
    ASSERT_EQ(::write(fd, header.data(), header.size()), static_cast<ssize_t>(header.size()));
    for (int i = 0; i < 250; ++i) {
      std::ostringstream line;
      line.precision(17);
      line << i * 0.002 << "," << motion_x(i) << ",0.0002,0,800,1\n";
      const std::string text = line.str();
      ASSERT_EQ(::write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
      std::this_thread::sleep_for(2ms);
    }
    ::close(fd);
  });

  source.start();
  std::uint64_t published = 0, fresh = 0, force_only = 0, wrong = 0, motion_backwards = 0;
  int last_line = -1;
  bool stale_seen = false;
  std::uint64_t fresh_after_stale = 0;
  while (auto sample = source.next()) {
    ++published;
    const long long k = std::llround(sample->time_s * 1000.0);  // the sensor's clock names it
    if (sample->force_n != test::fake_netft_counts(static_cast<std::uint64_t>(k))[2] / 1.0e6) {
      ++wrong;
    }
    if (std::isnan(sample->penetration_m)) {
      ++force_only;
      EXPECT_TRUE(std::isnan(sample->velocity_mps));
      if (fresh > 0) stale_seen = true;
      continue;
    }
    ++fresh;
    if (stale_seen) ++fresh_after_stale;
    const auto line = line_of_x.find(sample->penetration_m);
    if (line == line_of_x.end()) {
      ++wrong;
      continue;
    }
    if (line->second < last_line) ++motion_backwards;
    last_line = line->second;
    EXPECT_EQ(sample->velocity_mps, 0.0002);
    EXPECT_EQ(sample->power_w, 800.0);  // the primary has no power: the feed's
  }
  feed.join();
  const auto counters = source.counters();
  EXPECT_NE(source.failure().find("no record for"), std::string::npos) << source.failure();
  ASSERT_TRUE(sensor.wait(10s).has_value()) << sensor.log();
  std::printf("aligned %llu samples: %llu with motion, %llu force-only (stale %llu)\n",
              static_cast<unsigned long long>(published), static_cast<unsigned long long>(fresh),
              static_cast<unsigned long long>(force_only),
              static_cast<unsigned long long>(counters.stale));
  EXPECT_EQ(wrong, 0u);
  EXPECT_EQ(motion_backwards, 0u);
  EXPECT_EQ(published, records);  // loopback, no injected faults: every record is a sample
  EXPECT_EQ(counters.stale, force_only);
  EXPECT_GE(fresh, 200u);              // the feed ran for about a third of the stream
  EXPECT_GE(force_only, 400u);         // and then stopped: the rest is stale
  EXPECT_LE(fresh_after_stale, 100u);  // once the feed has gone, no motion comes back
  EXPECT_EQ(counters.disconnects, 1u);
}

}  // namespace
}  // namespace grindid::acquisition
