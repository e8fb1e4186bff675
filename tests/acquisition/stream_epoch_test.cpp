// The stream epoch rule (stream_epoch.hpp): live sources a new epoch per start, replay and sim
// the same epoch for the same recording or config (an exported recording its own epoch column),
// every epoch in SQLite's signed INTEGER and never 0 (the epoch of rows recorded before epochs
// existed).
#include "stream_epoch.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "grindid/io/csv_error.hpp"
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

TEST(StreamEpoch, AnExportWithAnEpochColumnReplaysUnderThatEpoch) {
  test::ScratchDir dir("stream-epoch");
  const auto exported = dir.file("export.csv");
  // The samples table's columns, as `sqlite3 -header -csv` writes them (a comment and a byte
  // order mark are read as the contact reader reads them).
  std::ofstream(exported)
      << "\xEF\xBB\xBFrun_id,source_id,epoch,seq,stamp_s,penetration_m,velocity_mps,force_n,"
         "power_setpoint_w,in_contact,utc_s\n"
         "# exported\n"
         "1,sim-7,1234567890123,0,0,0.001,0,16.4,500,1,1766250000\n"
         "1,sim-7,1234567890123,1,0.002,0.001,0,16.4,500,1,1766250000.002\n";
  AcquisitionOptions replay;
  replay.source = "replay";
  replay.input_file = exported;
  EXPECT_EQ(stream_epoch(replay, std::chrono::system_clock::now()), 1234567890123u);
  EXPECT_NE(recording_epoch(exported), 1234567890123u);  // not the hash of the bytes

  // A recording without the column is named by its hash, as before.
  const auto plain = dir.file("plain.csv");
  std::ofstream(plain) << "t,x_m,xdot,F_N,P_W,contact\n0,0.001,0,16.4,500,1\n";
  replay.input_file = plain;
  EXPECT_EQ(stream_epoch(replay, std::chrono::system_clock::now()), recording_epoch(plain));
}

TEST(StreamEpoch, AnEpochColumnThatNamesNoSingleStreamIsAnErrorNamingTheLine) {
  test::ScratchDir dir("stream-epoch");
  AcquisitionOptions replay;
  replay.source = "replay";
  const auto expect_error = [&](const std::string& rows, const std::string& message) {
    replay.input_file = dir.file("bad.csv");
    std::ofstream(replay.input_file) << "t,epoch,F_N\n" << rows;
    try {
      stream_epoch(replay, std::chrono::system_clock::now());
      ADD_FAILURE() << "no error for " << rows;
    } catch (const io::CsvError& e) {
      EXPECT_NE(std::string(e.what()).find(message), std::string::npos) << e.what();
    }
  };
  expect_error("0,5,1\n0.1,6,1\n", "bad.csv:3: epoch 6 differs from the first row's 5");
  expect_error("0,0,1\n", "bad.csv:2: epoch '0' is not an integer in 1..2^63-1");
  expect_error("0,-3,1\n", "epoch '-3' is not");
  expect_error("0,9223372036854775808,1\n", "epoch '9223372036854775808' is not");
  expect_error("0,sim,1\n", "epoch 'sim' is not");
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
