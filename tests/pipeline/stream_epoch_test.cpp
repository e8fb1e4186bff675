// A stream is (source_id, epoch): a live source restarted under the same id (seq again from 0) is
// stored as a second stream beside the first and answered by a running estimator with fresh
// filters, while the same recording replayed twice is one stream, stored once, and an export of
// a recorded stream (with its epoch column) replays as that stream. A source restarted while
// the estimator still sees its killed predecessor loses nothing.
#include <sys/stat.h>

#include <algorithm>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>

#include "db_checks.hpp"
#include "grindid/store/queries.hpp"
#include "pipeline_fixture.hpp"

namespace grindid::pipeline_test {
namespace {

namespace fs = std::filesystem;

constexpr const char* kLiveSource = "live-1";

class StreamEpochTest : public PipelineTest {
 protected:
  // A live stream source reading `file` on its standard input (--source stream --input -): it
  // publishes the lines as they come and FINISHED at the end of the file.
  Process& start_stream_source(const std::string& name, const std::string& file, int domain,
                               const std::vector<std::string>& extra = {}) {
    std::vector<std::string> args{"--source",       "stream",    "--input",        "-",
                                  "--source-id",    kLiveSource, "--wait-readers", "2",
                                  "--wait-timeout", "30"};
    args.insert(args.end(), extra.begin(), extra.end());
    return start_with_stdin(name, file, "grindid-acquisition", args, domain);
  }

  // The project's QoS file with a longer participant lease: a process started with it stays matched
  // that long after a SIGKILL.
  static std::string qos_with_lease(const std::string& path, int lease_s) {
    const auto built = fs::path(bin("grindid-acquisition")).parent_path().parent_path() / "etc" /
                       "grindid" / "qos.xml";
    std::ifstream in(built);
    std::string xml((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    const auto lease = xml.find("<leaseDuration>");
    const auto sec = xml.find("<sec>1</sec>", lease);
    EXPECT_NE(lease, std::string::npos) << built;
    EXPECT_NE(sec, std::string::npos) << "no 1 s lease in " << built;
    if (lease == std::string::npos || sec == std::string::npos) return built.string();
    xml.replace(sec, std::string("<sec>1</sec>").size(),
                "<sec>" + std::to_string(lease_s) + "</sec>");
    std::ofstream(path) << xml;
    return path;
  }
};

std::vector<std::uint64_t> seqs_of(const std::vector<store::SampleRow>& rows) {
  std::vector<std::uint64_t> seqs;
  for (const auto& row : rows) seqs.push_back(row.seq);
  return seqs;
}

TEST_F(StreamEpochTest, ALiveSourceRestartedUnderItsIdIsASecondStreamAndIsAnsweredAfresh) {
  constexpr int kDomain = 190;
  const auto csv = write_simulation_csv(test_config("short_sim.yaml"));
  const auto expected = short_sim_samples();
  const auto db_path = scratch("restarted.db");
  auto& logger = start_logger(kDomain, db_path);
  // No --exit-when-finished: the same estimator process follows both starts of the source.
  auto& ukf = start_estimator(kDomain, "estimator_ukf.yaml", {});
  for (int start = 0; start < 2; ++start) {
    auto& source = start_stream_source("live-" + std::to_string(start), csv, kDomain);
    ASSERT_EQ(source.wait_or_kill(60s), 0) << "start " << start;
  }
  ASSERT_TRUE(wait_for_recorded(db_path, 0, static_cast<std::int64_t>(2 * expected), 60s));
  ukf.send(SIGTERM);
  ASSERT_EQ(ukf.wait_or_kill(30s), 0);
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(30s), 0);
  EXPECT_NE(ukf.log().find("source live-1 started again"), std::string::npos) << ukf.log();

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  const auto streams = store::list_streams(db);
  ASSERT_EQ(streams.size(), 2u);
  EXPECT_EQ(streams[0].source_id, kLiveSource);
  EXPECT_EQ(streams[1].source_id, kLiveSource);
  EXPECT_NE(streams[0].epoch, streams[1].epoch);
  const auto runs = store::list_runs(db);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].duplicates_ignored, 0);  // the second start is no duplicate of the first
  EXPECT_TRUE(store::truncated_sources(db).empty());

  std::vector<std::vector<store::EstimateRow>> answers;
  for (const auto& stream : streams) {
    SCOPED_TRACE(stream.epoch);
    store::RowFilter filter;
    filter.source_id = stream.source_id;
    filter.epoch = stream.epoch;
    // Both streams complete: every sample from seq 0, and FINISHED with their count.
    const auto samples = seqs_of(store::read_samples(db, filter));
    ASSERT_EQ(samples.size(), expected);
    EXPECT_EQ(samples.front(), 0u);
    EXPECT_TRUE(contiguous(samples));
    bool finished = false;
    for (const auto& row : store::read_source_status(db, filter)) {
      if (row.state == "finished") finished = row.samples_published == expected;
    }
    EXPECT_TRUE(finished);
    // The estimator answered every sample of both (an estimate each, or out of contact a place in
    // a skipped run).
    filter.estimator_id = "ukf";
    answers.push_back(store::read_estimates(db, filter));
    ASSERT_EQ(store::count_answered(db, filter), static_cast<std::int64_t>(expected));
    for (const auto& point : store::read_estimate_series(db, "ukf", kLiveSource, {}, stream.epoch))
      ASSERT_TRUE(point.has_sample);
  }
  // Fresh filters for the second start: the same lines give the same estimates, bit for bit (a
  // filter that went on from the first stream's state would not).
  ASSERT_EQ(answers[0].size(), answers[1].size());
  std::size_t different = 0;
  for (std::size_t i = 0; i < answers[0].size(); ++i) {
    const auto& a = answers[0][i];
    const auto& b = answers[1][i];
    if (a.seq != b.seq || a.stiffness != b.stiffness || a.damping != b.damping) ++different;
  }
  EXPECT_EQ(different, 0u);
}

TEST_F(StreamEpochTest, ASourceRestartedBeforeItsKilledPredecessorIsDroppedLosesNothing) {
  constexpr int kDomain = 194;
  const auto csv = write_simulation_csv(test_config("short_sim.yaml"));
  const auto expected = short_sim_samples();
  const auto db_path = scratch("overlap.db");
  auto& logger = start_logger(kDomain, db_path);
  auto& ukf = start_estimator(kDomain, "estimator_ukf.yaml", {});
  // The first start reads a FIFO the test feeds, so it can be killed mid-stream. Its lease is
  // 5 s: the restarted source surely publishes while the estimator still sees the dead one.
  const auto fifo = scratch("first_start.fifo");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  auto& first = start_stream_source("live-0", fifo, kDomain,
                                    {"--qos", qos_with_lease(scratch("qos_lease5.xml"), 5)});
  constexpr std::size_t kFirstLines = 400;
  {
    std::ifstream lines(csv);
    std::ofstream feed(fifo);  // opens once the source has opened its end
    std::string line;
    for (std::size_t i = 0; i <= kFirstLines && std::getline(lines, line); ++i)
      feed << line << '\n';
    feed.flush();
    ASSERT_TRUE(wait_for_recorded_samples(db_path, kFirstLines, 30s)) << "the first start";
    first.send(SIGKILL);  // with its input still open: no FINISHED, no clean unmatch
    ASSERT_EQ(first.wait_or_kill(10s), 128 + SIGKILL);
  }
  auto& second = start_stream_source("live-1", csv, kDomain);
  ASSERT_EQ(second.wait_or_kill(60s), 0);
  ASSERT_TRUE(
      wait_for_recorded(db_path, 0, static_cast<std::int64_t>(kFirstLines + expected), 60s));
  ukf.send(SIGTERM);
  ASSERT_EQ(ukf.wait_or_kill(30s), 0);
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(30s), 0);
  EXPECT_NE(ukf.log().find("holding its samples"), std::string::npos)
      << "the restart was not seen while the killed source was still matched:\n"
      << ukf.log();

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  const auto streams = store::list_streams(db);
  ASSERT_EQ(streams.size(), 2u);
  store::RowFilter filter;
  filter.source_id = kLiveSource;
  filter.epoch = std::max(streams[0].epoch, streams[1].epoch);  // live epochs: the start time
  EXPECT_EQ(seqs_of(store::read_samples(db, filter)).size(), expected);
  // Every sample of the restarted stream is answered (estimates and skipped runs), from seq 0 on.
  filter.estimator_id = "ukf";
  EXPECT_EQ(store::count_answered(db, filter), static_cast<std::int64_t>(expected));
  const auto estimates = store::read_estimates(db, filter);
  const auto skips = store::read_skips(db, filter);
  ASSERT_FALSE(estimates.empty() && skips.empty());
  EXPECT_EQ(std::min(estimates.empty() ? expected : estimates.front().seq,
                     skips.empty() ? expected : skips.front().first_seq),
            0u);
}

TEST_F(StreamEpochTest, TheSameRecordingReplayedTwiceIsStoredOnce) {
  constexpr int kDomain = 191;
  const auto csv = write_simulation_csv(test_config("short_sim.yaml"));
  const auto expected = short_sim_samples();
  const auto db_path = scratch("replayed.db");
  auto& logger = start_logger(kDomain, db_path);
  for (int pass = 0; pass < 2; ++pass) {
    auto& replay = start("replay-" + std::to_string(pass), "grindid-acquisition",
                         {"--config", test_config("replay.yaml"), "--input", csv, "--wait-readers",
                          "1", "--wait-timeout", "30"},
                         kDomain);
    ASSERT_EQ(replay.wait_or_kill(60s), 0) << "pass " << pass;
  }
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(30s), 0);

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  const auto streams = store::list_streams(db);
  ASSERT_EQ(streams.size(), 1u);  // one recording, one epoch
  EXPECT_EQ(streams[0].source_id, "replay-short_sim");
  EXPECT_NE(streams[0].epoch, 0u);
  EXPECT_EQ(store::count_samples(db), static_cast<std::int64_t>(expected));
  const auto runs = store::list_runs(db);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].duplicates_ignored, static_cast<std::int64_t>(expected));
}

// The samples of a database as `sqlite3 -header -csv db "SELECT * FROM samples"` writes them.
void export_samples(store::Database& db, const std::string& csv) {
  std::ofstream out(csv);
  out << "run_id,source_id,epoch,seq,stamp_s,penetration_m,velocity_mps,force_n,"
         "power_setpoint_w,in_contact,utc_s\n";
  char number[32];
  const auto exact = [&](double value) {
    std::snprintf(number, sizeof number, "%.17g", value);
    return std::string(number);
  };
  for (const auto& row : store::read_samples(db)) {
    out << row.run_id << "," << row.source_id << "," << row.epoch << "," << row.seq << ","
        << exact(row.stamp_s) << "," << exact(row.penetration_m) << "," << exact(row.velocity_mps)
        << "," << exact(row.force_n) << "," << exact(row.power_setpoint_w) << ","
        << (row.in_contact ? 1 : 0) << "," << exact(row.utc_s) << "\n";
  }
}

TEST_F(StreamEpochTest, AnExportOfARecordedStreamReplaysAsThatStream) {
  constexpr int kDomain = 184;
  const auto expected = short_sim_samples();
  const auto db_path = scratch("exported.db");
  auto& logger = start_logger(kDomain, db_path);
  ASSERT_EQ(start_sim(kDomain, 1).wait_or_kill(60s), 0);
  ASSERT_TRUE(wait_for_recorded_samples(db_path, static_cast<std::int64_t>(expected), 30s));
  const auto csv = scratch("export.csv");
  store::StreamKey recorded;
  {
    store::Database db(db_path, store::Database::Mode::kReadOnly);
    const auto streams = store::list_streams(db);
    ASSERT_EQ(streams.size(), 1u);
    recorded = streams[0];
    export_samples(db, csv);
  }
  // Under the source's id: the same stream again, once the simulation's writer is gone.
  auto& replay =
      start("replay", "grindid-acquisition",
            {"--config", test_config("replay_export.yaml"), "--input", csv, "--source-id",
             recorded.source_id, "--wait-readers", "1", "--wait-timeout", "30"},
            kDomain);
  ASSERT_EQ(replay.wait_or_kill(60s), 0);
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(30s), 0);
  EXPECT_NE(replay.log().find("epoch " + std::to_string(recorded.epoch) + ","), std::string::npos)
      << replay.log();

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  const auto streams = store::list_streams(db);
  ASSERT_EQ(streams.size(), 1u);  // the export's epoch, not a new one named by its hash
  EXPECT_EQ(streams[0], recorded);
  EXPECT_EQ(store::count_samples(db), static_cast<std::int64_t>(expected));
  const auto runs = store::list_runs(db);
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].duplicates_ignored, static_cast<std::int64_t>(expected));
}

}  // namespace
}  // namespace grindid::pipeline_test
