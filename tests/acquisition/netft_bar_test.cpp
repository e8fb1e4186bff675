// The live bar: a stand-in Net F/T sensor streams 1 kHz for 3 s into
// `grindid-acquisition --source netft --netft-address 127.0.0.1:PORT --wait-readers 1`, and
// `grindid-logger --db FILE` records the stream. At least 98 % of the records must be stored,
// each with its force exactly as sent (counts / 1e6, bit for bit) and in the order sent.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <map>
#include <thread>

#include "fake_netft_pattern.hpp"
#include "grindid/store/database.hpp"
#include "grindid/store/queries.hpp"
#include "sensor_files.hpp"
#include "support/logged_process.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::acquisition {
namespace {

using namespace std::chrono_literals;

constexpr int kDomain = 100;

std::int64_t stored_samples(const std::string& db_path) {
  try {
    store::Database db(db_path, store::Database::Mode::kReadOnly);
    return store::count_samples(db);
  } catch (const std::exception&) {
    return 0;  // not created yet, or the schema is still being written
  }
}

// Waits until the count has not grown for `quiet` (the acquisition has published everything it
// received and the logger has committed it); returns the last count.
std::int64_t wait_until_stored_count_settles(const std::string& db_path,
                                             std::chrono::milliseconds quiet,
                                             std::chrono::milliseconds timeout) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::int64_t last = -1;
  auto last_change = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < deadline) {
    const auto now_count = stored_samples(db_path);
    const auto now = std::chrono::steady_clock::now();
    if (now_count != last) {
      last = now_count;
      last_change = now;
    } else if (now - last_change >= quiet) {
      break;
    }
    std::this_thread::sleep_for(50ms);
  }
  return last;
}

TEST(NetftBar, StandInSensorThroughAcquisitionIntoTheLogger) {
  test::ScratchDir dir("netft-bar");
  const std::uint64_t records = 3000;  // 1 kHz for 3 s
  const std::string db_path = dir.file("bar.db");
  const std::string domain = std::to_string(kDomain);

  test::LoggedProcess logger({GRINDID_LOGGER, "--db", db_path, "--domain", domain},
                             dir.file("logger.log"));
  // ft_step 7: the sensor's 7 kHz internal clock sampled every 7th tick, i.e. 1 kHz.
  test::LoggedProcess sensor(
      {GRINDID_FAKE_NETFT, "--port-file", dir.file("port"), "--summary", dir.file("summary"),
       "--rate", "1000", "--count", std::to_string(records), "--ft-step", "7", "--wait", "60",
       "--linger", "30"},
      dir.file("sensor.log"));
  const std::string port = test::wait_for_file(dir.file("port"), 10s);
  ASSERT_FALSE(port.empty()) << sensor.log();
  test::LoggedProcess acquisition({GRINDID_ACQUISITION, "--source", "netft", "--netft-address",
                                   "127.0.0.1:" + std::to_string(std::stoi(port)), "--wait-readers",
                                   "1", "--wait-timeout", "30", "--domain", domain},
                                  dir.file("acquisition.log"));

  // The sensor writes its summary once it has sent every record.
  const auto sent = test::read_summary(test::wait_for_file(dir.file("summary"), 60s));
  ASSERT_EQ(sent.count("records"), 1u) << sensor.log() << acquisition.log();
  ASSERT_EQ(sent.at("records"), static_cast<double>(records));
  EXPECT_EQ(sent.at("send_errors"), 0.0);
  // A live source runs until it is told to stop: once everything has arrived, as an operator
  // would, with SIGTERM. It then publishes FINISHED and sends the sensor the stop command.
  wait_until_stored_count_settles(db_path, 1500ms, 30s);
  acquisition.send(SIGTERM);
  ASSERT_TRUE(acquisition.wait(30s).has_value()) << acquisition.log();
  EXPECT_EQ(acquisition.exit_code(), 0) << acquisition.log();
  ASSERT_TRUE(sensor.wait(40s).has_value()) << sensor.log();
  const auto after = test::read_summary(test::wait_for_file(dir.file("summary"), 1s));
  EXPECT_EQ(after.at("stop_received"), 1.0) << "the acquisition did not send the stop command";
  logger.send(SIGTERM);
  ASSERT_TRUE(logger.wait(30s).has_value()) << logger.log();
  EXPECT_EQ(logger.exit_code(), 0) << logger.log();

  // Which record a force came from: the pattern gives every record its own Fz.
  std::map<double, std::uint64_t> record_of_force;
  for (std::uint64_t k = 0; k < records; ++k) {
    const double force = static_cast<double>(test::fake_netft_counts(k)[2]) / 1.0e6;
    ASSERT_TRUE(record_of_force.emplace(force, k).second) << "pattern repeats a force";
  }

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  const auto rows = store::read_samples(db);  // ordered by source_id, seq
  std::uint64_t unknown_force = 0, out_of_order = 0, wrong_time = 0, bad_utc = 0, with_motion = 0;
  long long previous_k = -1;
  double first_utc = NAN;
  for (const auto& row : rows) {
    EXPECT_EQ(row.source_id, "netft-127.0.0.1");
    const auto found = record_of_force.find(row.force_n);  // exact: no tolerance
    if (found == record_of_force.end()) {
      ++unknown_force;
      continue;
    }
    const auto k = static_cast<long long>(found->second);
    if (k <= previous_k) ++out_of_order;
    previous_k = k;
    // Sensor clock: ft_sequence / 7000 Hz from the first record (record 0 at time 0).
    if (std::llround(row.stamp_s * 1000.0) != k) ++wrong_time;
    if (!std::isfinite(row.utc_s) || row.utc_s < 1.0e9) ++bad_utc;
    if (std::isnan(first_utc)) first_utc = row.utc_s;
    if (!std::isnan(row.penetration_m) || !std::isnan(row.velocity_mps)) ++with_motion;
  }
  const double stored_fraction = static_cast<double>(rows.size()) / static_cast<double>(records);
  std::printf(
      "netft bar: sensor sent %llu records at 1 kHz in %.2f s; stored %zu (%.2f %%), "
      "unknown force %llu, out of order %llu, wrong stamp %llu\n",
      static_cast<unsigned long long>(records), sent.at("seconds"), rows.size(),
      100.0 * stored_fraction, static_cast<unsigned long long>(unknown_force),
      static_cast<unsigned long long>(out_of_order), static_cast<unsigned long long>(wrong_time));
  EXPECT_GE(stored_fraction, 0.98) << acquisition.log();
  EXPECT_LE(rows.size(), records);
  EXPECT_EQ(unknown_force, 0u);
  EXPECT_EQ(out_of_order, 0u);
  EXPECT_EQ(wrong_time, 0u);
  EXPECT_EQ(bad_utc, 0u);
  EXPECT_EQ(with_motion, 0u) << "no motion input: penetration and velocity must be NULL";
  // The seqs are the publication order: contiguous from 0.
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].seq != i) {
      ADD_FAILURE() << "seq " << rows[i].seq << " at position " << i;
      break;
    }
  }
}

}  // namespace
}  // namespace grindid::acquisition
