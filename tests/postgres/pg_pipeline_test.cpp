// The real executables with --db postgresql://... on the test binary's own server: the demo
// pipeline stores every sample once and both estimators' estimates of every in-contact sample,
// two cells' loggers share one database, and grindid-report and grindid-summary print the same
// tables from PostgreSQL as from SQLite for the same run, and a server restart under a real-time
// run loses nothing. DDS domains 110-113 (tests/pipeline keeps the table of the others).
#include <csignal>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <thread>

#include "grindid/store/store_reader.hpp"
#include "pipeline_fixture.hpp"
#include "support/pg_server.hpp"

namespace grindid::pipeline_test {
namespace {

constexpr int kBothStoresDomain = 110;
constexpr int kCell1Domain = 111;
constexpr int kCell2Domain = 112;
constexpr int kRestartDomain = 113;

class PgPipeline : public PipelineTest {
 protected:
  void SetUp() override {
    GRINDID_REQUIRE_PG();
    PipelineTest::SetUp();
    static int databases = 0;
    uri_ =
        test::shared_pg_server()->create_database("pipeline_test_" + std::to_string(++databases));
  }

  void TearDown() override {
    if (!dir_.empty()) PipelineTest::TearDown();  // empty: skipped before the set-up
  }

  Process& start_pg_logger(const std::string& name, int domain) {
    return start(name, "grindid-logger",
                 {"--config", test_config("logger_fast.yaml"), "--db", uri_}, domain);
  }

  // What a program printed (its log: stdout and stderr) after running to its end with exit 0.
  std::string output_of(const std::string& name, const std::string& executable,
                        std::vector<std::string> args) {
    EXPECT_EQ(run_to_end(name, executable, std::move(args)), 0);
    return read_file(scratch(name + ".log"));
  }

  static std::string read_file(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }

  std::string uri_;
};

// seqs of one source's samples, and per estimator the seqs it answered (estimates and the samples
// of its skip rows).
struct Recorded {
  std::vector<std::uint64_t> samples;
  std::set<std::uint64_t> in_contact;
  std::map<std::string, std::set<std::uint64_t>> answered;
};

Recorded recorded(store::StoreReader& db, const std::string& source) {
  Recorded r;
  store::RowFilter filter;
  filter.source_id = source;
  for (const auto& s : db.read_samples(filter)) {
    r.samples.push_back(s.seq);
    if (s.in_contact) r.in_contact.insert(s.seq);
  }
  for (const auto& e : db.read_estimates(filter)) r.answered[e.estimator_id].insert(e.seq);
  for (const auto& k : db.read_skips(filter)) {
    for (std::uint64_t i = 0; i < k.count; ++i) r.answered[k.estimator_id].insert(k.first_seq + i);
  }
  return r;
}

void expect_complete(const Recorded& r, std::uint64_t published,
                     const std::vector<std::string>& estimators) {
  ASSERT_EQ(r.samples.size(), published);  // exactly once: the unique key forbids more
  for (std::uint64_t i = 0; i < r.samples.size(); ++i) ASSERT_EQ(r.samples[i], i);
  EXPECT_FALSE(r.in_contact.empty());
  for (const auto& estimator : estimators) {
    SCOPED_TRACE(estimator);
    const auto& answered =
        r.answered.count(estimator) ? r.answered.at(estimator) : std::set<std::uint64_t>{};
    for (const auto seq : r.in_contact) ASSERT_TRUE(answered.count(seq)) << "seq " << seq;
  }
}

TEST_F(PgPipeline, TheDemoPipelineStoresEverythingOnceAndReportsAsFromSqlite) {
  const auto file = scratch("run.db");
  const auto expected = short_sim_samples();
  auto& sqlite_logger = start_logger(kBothStoresDomain, file);
  auto& pg_logger = start_pg_logger("logger-pg", kBothStoresDomain);
  auto& ukf = start_estimator(kBothStoresDomain, "estimator_ukf.yaml");
  auto& rls = start_estimator(kBothStoresDomain, "estimator_rls.yaml");
  auto& acquisition = start_sim(kBothStoresDomain, 4);
  ASSERT_EQ(acquisition.wait_or_kill(60s), 0);
  ASSERT_EQ(ukf.wait_or_kill(30s), 0);
  ASSERT_EQ(rls.wait_or_kill(30s), 0);
  for (auto* logger : {&sqlite_logger, &pg_logger}) {
    logger->send(SIGTERM);
    ASSERT_EQ(logger->wait_or_kill(30s), 0);
  }
  EXPECT_NE(pg_logger.log().find("into " + uri_), std::string::npos);

  const auto pg = store::open_store_reader(uri_);
  expect_complete(recorded(*pg, "sim-7"), expected, {"ukf", "rls"});
  const auto runs = pg->list_runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].end_state, std::string(store::kRunStopped));
  EXPECT_EQ(runs[0].samples_stored, static_cast<std::int64_t>(expected));
  EXPECT_FALSE(runs[0].host.empty());

  // The same run from either store: the settled-parameter tables are the same text.
  const auto from_sqlite = output_of("report-sqlite", "grindid-report",
                                     {"--summary", "--log-level", "warn", "--db", file});
  const auto from_pg =
      output_of("report-pg", "grindid-report", {"--summary", "--log-level", "warn", "--db", uri_});
  EXPECT_NE(from_sqlite.find("Settled contact parameters"), std::string::npos) << from_sqlite;
  // The first line says when each logger started its run: a fraction of a second apart.
  ASSERT_EQ(from_pg.rfind("Run 1 (started ", 0), 0u) << from_pg;
  EXPECT_EQ(from_pg.substr(from_pg.find('\n')), from_sqlite.substr(from_sqlite.find('\n')));
  // The files: every table of the run as CSV (the settled parameters among them), byte for byte.
  for (const auto& [name, db] :
       {std::pair<std::string, std::string>{"sqlite", file}, {"pg", uri_}}) {
    ASSERT_EQ(run_to_end("report-files-" + name, "grindid-report",
                         {"--no-plots", "--db", db, "--out", scratch("report-" + name)}),
              0);
  }
  int tables = 0;
  for (const auto& entry :
       std::filesystem::directory_iterator(scratch("report-sqlite/run-1/tables"))) {
    if (entry.path().extension() != ".csv") continue;
    ++tables;
    const auto twin = scratch("report-pg/run-1/tables/" + entry.path().filename().string());
    SCOPED_TRACE(twin);
    EXPECT_EQ(read_file(twin), read_file(entry.path().string()));
  }
  EXPECT_GT(tables, 0);
  const auto summary_sqlite = output_of("summary-sqlite", "grindid-summary",
                                        {"--log-level", "warn", "--db", "sqlite:" + file});
  const auto summary_pg =
      output_of("summary-pg", "grindid-summary", {"--log-level", "warn", "--db", uri_});
  EXPECT_EQ(summary_pg, summary_sqlite);
}

TEST_F(PgPipeline, TwoCellsLoggersWriteTheirSourcesIntoOneDatabase) {
  // The second cell simulates another seed: another source id.
  const auto second_config = scratch("cell2_sim.yaml");
  {
    std::ifstream in(test_config("short_sim.yaml"));
    std::string text(std::istreambuf_iterator<char>(in), {});
    text.replace(text.find("seed: 7"), 7, "seed: 8");
    std::ofstream(second_config) << text;
  }
  auto& logger1 = start_pg_logger("logger-cell1", kCell1Domain);
  auto& logger2 = start_pg_logger("logger-cell2", kCell2Domain);
  auto sim = [&](const std::string& name, const std::string& config, int domain) -> Process& {
    return start(name, "grindid-acquisition",
                 {"--config", config, "--source", "sim", "--speed", "0", "--wait-readers", "1",
                  "--wait-timeout", "30"},
                 domain);
  };
  auto& sim1 = sim("sim-cell1", test_config("short_sim.yaml"), kCell1Domain);
  auto& sim2 = sim("sim-cell2", second_config, kCell2Domain);
  ASSERT_EQ(sim1.wait_or_kill(60s), 0);
  ASSERT_EQ(sim2.wait_or_kill(60s), 0);
  for (auto* logger : {&logger1, &logger2}) {
    logger->send(SIGTERM);
    ASSERT_EQ(logger->wait_or_kill(30s), 0);
  }

  const auto db = store::open_store_reader(uri_);
  const auto runs = db->list_runs();
  ASSERT_EQ(runs.size(), 2u);
  std::set<int> domains;
  for (const auto& run : runs) {
    EXPECT_EQ(run.end_state, std::string(store::kRunStopped));
    if (run.domain_id) domains.insert(*run.domain_id);
  }
  EXPECT_EQ(domains, (std::set<int>{kCell1Domain, kCell2Domain}));
  expect_complete(recorded(*db, "sim-7"), simulated_samples(test_config("short_sim.yaml")), {});
  expect_complete(recorded(*db, "sim-8"), simulated_samples(second_config), {});
}

TEST_F(PgPipeline, AServerRestartUnderARealTimeRunLosesNothingAndRaisesTheAlarm) {
  auto& logger = start_pg_logger("logger-pg", kRestartDomain);
  auto& acquisition = start_sim(kRestartDomain, 1, "1");  // real time: about 5 s
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  // The logger has set up the tables once it says where it records.
  while (logger.log().find("recording domain") == std::string::npos &&
         std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  const auto db = store::open_store_reader(uri_);
  while (db->count_samples({}) < 300 && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(20ms);
  }
  ASSERT_GE(db->count_samples({}), 300) << logger.log();
  test::shared_pg_server()->stop();
  std::this_thread::sleep_for(1500ms);  // the logger keeps recording into its backlog
  test::shared_pg_server()->start();
  ASSERT_EQ(acquisition.wait_or_kill(60s), 0);
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(30s), 0);

  const auto log = logger.log();
  EXPECT_NE(log.find("STORAGE FAULT"), std::string::npos) << log;
  EXPECT_NE(log.find("storage recovered"), std::string::npos) << log;
  const auto after = store::open_store_reader(uri_);
  expect_complete(recorded(*after, "sim-7"), short_sim_samples(), {});
  const auto runs = after->list_runs();
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].end_state, std::string(store::kRunStopped));
  EXPECT_EQ(runs[0].samples_stored, static_cast<std::int64_t>(short_sim_samples()));
}

}  // namespace
}  // namespace grindid::pipeline_test
