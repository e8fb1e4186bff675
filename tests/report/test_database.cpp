#include "test_database.hpp"

#include <cmath>
#include <limits>
#include <map>
#include <random>
#include <stdexcept>
#include <system_error>

#include "grindid/estimation/estimator.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::report::testing {
namespace {

// The design contract's schema, verbatim.
constexpr const char* kSchema = R"(
PRAGMA journal_mode=WAL;
CREATE TABLE runs(run_id INTEGER PRIMARY KEY AUTOINCREMENT, started_utc TEXT NOT NULL, ended_utc TEXT,
  domain_id INTEGER, host TEXT, logger_config TEXT, samples_stored INTEGER, estimates_stored INTEGER,
  duplicates_ignored INTEGER);
CREATE TABLE samples(run_id INTEGER NOT NULL, source_id TEXT NOT NULL, seq INTEGER NOT NULL, stamp_s REAL,
  penetration_m REAL, velocity_mps REAL, force_n REAL, power_setpoint_w REAL, in_contact INTEGER,
  UNIQUE(source_id, seq));
CREATE TABLE estimates(run_id INTEGER NOT NULL, estimator_id TEXT NOT NULL, algorithm TEXT, source_id TEXT NOT NULL,
  seq INTEGER NOT NULL, stamp_s REAL, stiffness REAL, damping REAL, exponent REAL, stiffness_sd REAL,
  damping_sd REAL, exponent_sd REAL, predicted_force_n REAL, innovation_n REAL, nis REAL, flags INTEGER,
  update_ns INTEGER, UNIQUE(estimator_id, source_id, seq));
CREATE TABLE status(run_id INTEGER NOT NULL, received_utc TEXT, estimator_id TEXT, algorithm TEXT, updates INTEGER,
  skipped INTEGER, rejected INTEGER, repaired INTEGER, samples_received INTEGER, config_summary TEXT,
  finished INTEGER, reopened INTEGER);
CREATE TABLE truth(run_id INTEGER NOT NULL, source_id TEXT NOT NULL, seq_begin INTEGER NOT NULL, stamp_s REAL,
  power_setpoint_w REAL, stiffness REAL, damping REAL, exponent REAL, UNIQUE(source_id, seq_begin));
)";

class Statement {
 public:
  Statement(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &stmt_, nullptr) != SQLITE_OK) {
      throw std::runtime_error(std::string("prepare: ") + sqlite3_errmsg(db));
    }
  }
  ~Statement() { sqlite3_finalize(stmt_); }
  Statement& bind(int i, double v) {
    sqlite3_bind_double(stmt_, i, v);
    return *this;
  }
  Statement& bind(int i, std::int64_t v) {
    sqlite3_bind_int64(stmt_, i, v);
    return *this;
  }
  Statement& bind(int i, const std::string& v) {
    sqlite3_bind_text(stmt_, i, v.c_str(), -1, SQLITE_TRANSIENT);
    return *this;
  }
  void run() {
    if (sqlite3_step(stmt_) != SQLITE_DONE) throw std::runtime_error(sqlite3_errmsg(db_));
    sqlite3_reset(stmt_);
    sqlite3_clear_bindings(stmt_);
  }

 private:
  sqlite3* db_;
  sqlite3_stmt* stmt_ = nullptr;
};

struct Sample {
  std::int64_t seq;
  double t, x, xdot, force, power;
  bool contact;
  int level;  // -1 outside contact
};

// A recursive estimate's look: first-order approach to the target plus AR(1) wobble.
struct FakeEstimator {
  double h, b;
  double tau_s;                  // convergence time constant
  double wobble_rel;             // AR(1) noise, relative
  double wobble_phi;             // AR(1) coefficient
  double oscillation_rel = 0.0;  // a slow oscillation, relative (the paper's RLS "vibration")
  double eh = 0.0, eb = 0.0;
};

}  // namespace

TestDatabase::TestDatabase(const std::string& path) : path_(path) {
  std::filesystem::remove(path);
  std::filesystem::remove(path + "-wal");
  std::filesystem::remove(path + "-shm");
  if (sqlite3_open(path.c_str(), &db_) != SQLITE_OK)
    throw std::runtime_error("cannot open " + path);
  exec(kSchema);
}

TestDatabase::~TestDatabase() {
  sqlite3_close(db_);
}

void TestDatabase::exec(const std::string& sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql.c_str(), nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string message = error ? error : "?";
    sqlite3_free(error);
    throw std::runtime_error("sql: " + message + " in " + sql);
  }
}

std::int64_t TestDatabase::add_run(const std::string& started_utc) {
  exec("INSERT INTO runs(started_utc, ended_utc, domain_id, host, logger_config) VALUES('" +
       started_utc + "', '" + started_utc + "', 85, 'testhost', 'synthetic')");
  return sqlite3_last_insert_rowid(db_);
}

double TestDatabase::query_double(const std::string& sql) {
  sqlite3_stmt* stmt = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &stmt, nullptr) != SQLITE_OK) {
    throw std::runtime_error(std::string("prepare: ") + sqlite3_errmsg(db_) + " in " + sql);
  }
  double value = std::numeric_limits<double>::quiet_NaN();
  if (sqlite3_step(stmt) == SQLITE_ROW && sqlite3_column_type(stmt, 0) != SQLITE_NULL) {
    value = sqlite3_column_double(stmt, 0);
  }
  sqlite3_finalize(stmt);
  return value;
}

std::string cached_database(const std::string& name,
                            const std::function<void(const std::string& path)>& build) {
  // One private folder per test process; it goes away when the process ends.
  static const grindid::test::ScratchDir scratch("report-db");
  static std::map<std::string, std::string> built;
  auto found = built.find(name);
  if (found != built.end()) return found->second;
  const std::string path = scratch.file(name + ".db");
  build(path);
  return built.emplace(name, path).first->second;
}

void fill_synthetic_run(TestDatabase& db, std::int64_t run_id, const SyntheticRun& run) {
  std::mt19937_64 rng(run.seed);
  std::normal_distribution<double> gauss(0.0, 1.0);
  const double dt = 1.0 / run.rate_hz;
  const double pi = std::acos(-1.0);

  std::vector<Sample> samples;
  std::vector<std::int64_t> truth_seq;
  double t = 0.0;
  std::int64_t seq = 0;
  for (std::size_t level = 0; level < run.levels.size(); ++level) {
    const Level& l = run.levels[level];
    const double x0 = (20.0 + 10.0 * static_cast<double>(level)) / l.stiffness;
    auto add = [&](double duration, bool contact) {
      const auto n = static_cast<int>(std::lround(duration * run.rate_hz));
      for (int i = 0; i < n; ++i, ++seq, t += dt) {
        Sample s{seq, t, 0.0, 0.0, 0.0, l.power_w, contact, contact ? static_cast<int>(level) : -1};
        if (contact) {
          const double w1 = 2 * pi * 53.75, w2 = 2 * pi * 22.0;
          s.x = x0 + 2e-5 * std::sin(w1 * t) + 3e-5 * std::sin(w2 * t);
          s.xdot = 2e-5 * w1 * std::cos(w1 * t) + 3e-5 * w2 * std::cos(w2 * t);
          s.force = l.stiffness * s.x + l.damping * s.x * s.xdot + 0.02 * gauss(rng);
        } else {
          s.x = -1e-4;
          s.force = 0.01 * gauss(rng);
        }
        samples.push_back(s);
      }
    };
    add(run.approach_s, false);
    truth_seq.push_back(seq);
    add(run.contact_s, true);
    add(run.gap_s, false);
  }

  db.exec("BEGIN");
  Statement insert_sample(db.handle(),
                          "INSERT INTO samples VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9)");
  for (const auto& s : samples) {
    insert_sample.bind(1, run_id).bind(2, run.source_id).bind(3, s.seq).bind(4, s.t).bind(5, s.x);
    insert_sample.bind(6, s.xdot).bind(7, s.force).bind(8, s.power);
    insert_sample.bind(9, static_cast<std::int64_t>(s.contact ? 1 : 0)).run();
  }
  if (run.with_truth) {
    Statement insert_truth(db.handle(), "INSERT INTO truth VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8)");
    for (std::size_t level = 0; level < run.levels.size(); ++level) {
      const Level& l = run.levels[level];
      insert_truth.bind(1, run_id).bind(2, run.source_id).bind(3, truth_seq[level]);
      insert_truth.bind(4, static_cast<double>(truth_seq[level]) * dt).bind(5, l.power_w);
      insert_truth.bind(6, l.stiffness).bind(7, l.damping).bind(8, 1.0).run();
    }
  }

  struct Named {
    std::string id, algorithm;
    FakeEstimator e;
    std::int64_t cost_ns;
  };
  std::vector<Named> estimators = {
      {"ukf-a", "ukf", {1.0e4, 100.0, 0.25, 2e-4, 0.95}, 21000},
      {"rls-b",
       run.estimate_exponent ? "rls-log" : "rls",
       {1.0e4, 100.0, 0.9, 3e-3, 0.995, 4e-3},
       2500},
  };
  Statement insert_estimate(
      db.handle(),
      "INSERT INTO estimates VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, "
      "?15, ?16, ?17)");
  Statement insert_status(db.handle(),
                          "INSERT INTO status VALUES(?1, '2024-01-01T00:00:10Z', ?2, ?3, ?4, ?5, "
                          "?6, ?7, ?8, ?9, 1, ?10)");
  for (auto& named : estimators) {
    FakeEstimator& e = named.e;
    std::int64_t updates = 0, skipped = 0, rejected = 0, repaired = 0, reopened = 0;
    for (const auto& s : samples) {
      std::uint32_t flags = 0;
      if (s.contact) {
        const Level& l = run.levels[static_cast<std::size_t>(s.level)];
        const double k = dt / e.tau_s;
        e.h += k * (l.stiffness - e.h);
        e.b += k * (l.damping - e.b);
        e.eh = e.wobble_phi * e.eh +
               e.wobble_rel * std::sqrt(1 - e.wobble_phi * e.wobble_phi) * gauss(rng);
        e.eb = e.wobble_phi * e.eb +
               3 * e.wobble_rel * std::sqrt(1 - e.wobble_phi * e.wobble_phi) * gauss(rng);
        flags = estimation::kUpdated;
        ++updates;
        if (named.id == "rls-b" && s.seq % 500 == 7) {
          flags = estimation::kRejectedGate;
          ++rejected;
          --updates;
        }
        if (named.id == "rls-b" && s.seq % 1000 == 11) {
          flags |= estimation::kCovarianceRepaired;
          ++repaired;
        }
        if (named.id == "rls-b" && s.seq % 700 == 3) {
          flags |= estimation::kReopened;
          ++reopened;
        }
      } else {
        flags = estimation::kSkippedNoContact;
        ++skipped;
      }
      const double wave = 1.0 + e.oscillation_rel * std::sin(2 * pi * 3.0 * s.t);
      const double h = e.h * (1.0 + e.eh) * wave;
      const double b = e.b * (1.0 + e.eb) * wave;
      const double predicted = s.contact ? h * s.x + b * s.x * s.xdot : 0.0;
      const double innovation = s.contact ? s.force - predicted : 0.0;
      insert_estimate.bind(1, run_id)
          .bind(2, named.id)
          .bind(3, named.algorithm)
          .bind(4, run.source_id);
      const bool with_n = estimation::estimates_exponent(named.algorithm);
      insert_estimate.bind(5, s.seq).bind(6, s.t).bind(7, h).bind(8, b);
      insert_estimate.bind(9, with_n ? 1.0 + 0.5 * e.eh : 1.0);
      insert_estimate.bind(10, 0.001 * h).bind(11, 0.01 * b).bind(12, with_n ? 0.01 : 0.0);
      insert_estimate.bind(13, predicted);
      insert_estimate.bind(14, innovation).bind(15, innovation * innovation / (0.02 * 0.02));
      insert_estimate.bind(16, static_cast<std::int64_t>(flags));
      insert_estimate.bind(17, named.cost_ns + static_cast<std::int64_t>(s.seq % 97) * 10).run();
    }
    insert_status.bind(1, run_id).bind(2, named.id).bind(3, named.algorithm).bind(4, updates);
    insert_status.bind(5, skipped).bind(6, rejected).bind(7, repaired);
    insert_status.bind(8, static_cast<std::int64_t>(samples.size()));
    insert_status.bind(9, named.algorithm + " synthetic").bind(10, reopened).run();
  }
  db.exec("UPDATE runs SET samples_stored = " + std::to_string(samples.size()) +
          ", estimates_stored = " + std::to_string(2 * samples.size()) +
          ", duplicates_ignored = 0 WHERE run_id = " + std::to_string(run_id));
  db.exec("COMMIT");
}

void fill_run_with_unsettled_segments(TestDatabase& db, std::int64_t run_id) {
  fill_synthetic_run(db, run_id, {});
  const std::string run = std::to_string(run_id);
  const auto level = [&](const char* power) {
    return "(SELECT seq FROM samples WHERE run_id = " + run +
           " AND in_contact = 1 AND power_setpoint_w = " + power + ")";
  };
  db.exec("DELETE FROM estimates WHERE run_id = " + run +
          " AND estimator_id = 'rls-b' AND seq IN " + level("1500") +
          " AND seq > (SELECT (MIN(seq) + MAX(seq)) / 2 FROM " + level("1500") + ")");
  db.exec("UPDATE estimates SET flags = 4 WHERE run_id = " + run +
          " AND estimator_id = 'ukf-a' AND seq IN " + level("3000"));
}

void add_advisories_table(TestDatabase& db) {
  db.exec(R"(
CREATE TABLE advisories(run_id INTEGER NOT NULL, received_utc TEXT, source_id TEXT NOT NULL,
  epoch INTEGER NOT NULL DEFAULT 0, estimator_id TEXT NOT NULL DEFAULT '', stamp_s REAL,
  severity TEXT NOT NULL, code TEXT NOT NULL, message TEXT, value REAL, reference REAL,
  limit_value REAL, UNIQUE(source_id, epoch, estimator_id, code, stamp_s));
)");
}

}  // namespace grindid::report::testing
