// The stream epoch rule (stream_epoch.hpp): live sources a new epoch per start, replay and sim
// the same epoch for the same recording or config, every epoch in SQLite's signed INTEGER and
// never 0 (the epoch of rows recorded before epochs existed).
#include "stream_epoch.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "support/scratch_dir.hpp"

namespace grindid::acquisition {
namespace {

constexpr std::uint64_t kSqliteMax = (std::uint64_t{1} << 63) - 1;

TEST(StreamEpoch, ALiveSourceStartedLaterIsANewEpochInUtcMicroseconds) {
  const auto start = std::chrono::system_clock::time_point(std::chrono::seconds(1766250000));
  EXPECT_EQ(start_time_epoch(start), 1766250000000000u);
  EXPECT_NE(start_time_epoch(start + std::chrono::microseconds(1)), start_time_epoch(start));
  AcquisitionOptions live;
  live.source = "stream";
  EXPECT_EQ(stream_epoch(live, start), start_time_epoch(start));
}

TEST(StreamEpoch, AReplayIsTheHashOfItsRecordingSoTheSameFileIsTheSameStream) {
  test::ScratchDir dir("stream-epoch");
  const auto a = dir.file("a.csv");
  const auto copy = dir.file("copy.csv");
  const auto changed = dir.file("changed.csv");
  std::ofstream(a) << "t,x_m,xdot,F_N,P_W,contact\n0,0.001,0,16.4,500,1\n";
  std::ofstream(copy) << "t,x_m,xdot,F_N,P_W,contact\n0,0.001,0,16.4,500,1\n";
  std::ofstream(changed) << "t,x_m,xdot,F_N,P_W,contact\n0,0.001,0,16.5,500,1\n";
  const auto epoch = recording_epoch(a);
  EXPECT_EQ(recording_epoch(copy), epoch);  // the bytes count, not the name
  EXPECT_NE(recording_epoch(changed), epoch);
  EXPECT_NE(epoch, 0u);
  EXPECT_LE(epoch, kSqliteMax);
  AcquisitionOptions replay;
  replay.source = "replay";
  replay.input_file = a;
  // Whenever it is replayed.
  EXPECT_EQ(stream_epoch(replay, std::chrono::system_clock::now()), epoch);
  EXPECT_THROW(recording_epoch(dir.file("missing.csv")), std::runtime_error);
}

TEST(StreamEpoch, ASimulationIsTheHashOfItsConfigAndSeed) {
  sim::SimulationConfig config;
  config.seed = 7;
  const auto epoch = simulation_epoch(config);
  EXPECT_EQ(simulation_epoch(config), epoch);
  EXPECT_NE(epoch, 0u);
  EXPECT_LE(epoch, kSqliteMax);
  auto other_seed = config;
  other_seed.seed = 8;
  EXPECT_NE(simulation_epoch(other_seed), epoch);
  auto other_level = config;
  other_level.levels.at(2).stiffness *= 1.01;
  EXPECT_NE(simulation_epoch(other_level), epoch);
  AcquisitionOptions sim_options;
  sim_options.simulation = config;
  EXPECT_EQ(stream_epoch(sim_options, std::chrono::system_clock::now()), epoch);
}

}  // namespace
}  // namespace grindid::acquisition
