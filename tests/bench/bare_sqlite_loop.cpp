#include "bare_sqlite_loop.hpp"

#include <sqlite3.h>

#include <chrono>

#include "grindid/store/database.hpp"
#include "grindid/store/schema.hpp"

namespace grindid::bench {
namespace {

using store::Database;
using store::StoreError;

class Prepared {
 public:
  Prepared(sqlite3* db, const char* sql) : db_(db) {
    if (sqlite3_prepare_v2(db, sql, -1, &statement_, nullptr) != SQLITE_OK) fail();
  }
  ~Prepared() { sqlite3_finalize(statement_); }
  Prepared(const Prepared&) = delete;
  Prepared& operator=(const Prepared&) = delete;

  Prepared& bind(int i, std::int64_t v) { return check(sqlite3_bind_int64(statement_, i, v)); }
  Prepared& bind(int i, std::uint64_t v) { return bind(i, static_cast<std::int64_t>(v)); }
  Prepared& bind(int i, double v) { return check(sqlite3_bind_double(statement_, i, v)); }
  // SQLITE_STATIC: the caller's string outlives the step.
  Prepared& bind(int i, const std::string& v) {
    return check(
        sqlite3_bind_text(statement_, i, v.data(), static_cast<int>(v.size()), SQLITE_STATIC));
  }
  void step_and_reset() {
    if (sqlite3_step(statement_) != SQLITE_DONE) fail();
    sqlite3_reset(statement_);
  }

 private:
  Prepared& check(int code) {
    if (code != SQLITE_OK) fail();
    return *this;
  }
  [[noreturn]] void fail() const {
    throw StoreError(std::string("bare loop: ") + sqlite3_errmsg(db_));
  }

  sqlite3* db_;
  sqlite3_stmt* statement_ = nullptr;
};

void insert_estimate(Prepared& insert, std::int64_t run_id, const store::EstimateRow& e) {
  insert.bind(1, run_id)
      .bind(2, e.estimator_id)
      .bind(3, e.algorithm)
      .bind(4, e.source_id)
      .bind(5, e.seq)
      .bind(6, e.stamp_s)
      .bind(7, e.stiffness)
      .bind(8, e.damping)
      .bind(9, e.exponent)
      .bind(10, e.stiffness_sd)
      .bind(11, e.damping_sd)
      .bind(12, e.exponent_sd)
      .bind(13, e.predicted_force_n)
      .bind(14, e.innovation_n)
      .bind(15, e.nis)
      .bind(16, static_cast<std::int64_t>(e.flags))
      .bind(17, static_cast<std::int64_t>(e.update_ns))
      .bind(18, e.epoch)
      .step_and_reset();
}

}  // namespace

double bare_sqlite_rows_per_second(const std::string& path, std::uint64_t rows,
                                   const SeqRowsOf& rows_of) {
  const auto start = std::chrono::steady_clock::now();
  Database db(path, Database::Mode::kReadWriteCreate);
  store::create_schema(db);
  db.exec("INSERT INTO runs(started_utc, logger_config) VALUES('bench', 'bare loop')");
  const std::int64_t run_id = db.last_insert_rowid();
  Prepared sample(db.handle(),
                  "INSERT OR IGNORE INTO samples(run_id, source_id, seq, stamp_s, penetration_m, "
                  "velocity_mps, force_n, power_setpoint_w, in_contact, utc_s, epoch) "
                  "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)");
  Prepared estimate(db.handle(),
                    "INSERT OR IGNORE INTO estimates(run_id, estimator_id, algorithm, source_id, "
                    "seq, stamp_s, stiffness, damping, exponent, stiffness_sd, damping_sd, "
                    "exponent_sd, predicted_force_n, innovation_n, nis, flags, update_ns, epoch) "
                    "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, "
                    "?16, ?17, ?18)");
  constexpr auto kTransaction = std::chrono::seconds(1);
  db.exec("BEGIN");
  auto commit_at = std::chrono::steady_clock::now() + kTransaction;
  std::uint64_t inserted = 0;
  for (std::uint64_t seq = 0; inserted < rows; ++seq) {
    const SeqRows r = rows_of(seq);
    const auto& s = r.sample;
    sample.bind(1, run_id)
        .bind(2, s.source_id)
        .bind(3, s.seq)
        .bind(4, s.stamp_s)
        .bind(5, s.penetration_m)
        .bind(6, s.velocity_mps)
        .bind(7, s.force_n)
        .bind(8, s.power_setpoint_w)
        .bind(9, static_cast<std::int64_t>(s.in_contact))
        .bind(10, s.utc_s)
        .bind(11, s.epoch)
        .step_and_reset();
    insert_estimate(estimate, run_id, r.first);
    insert_estimate(estimate, run_id, r.second);
    inserted += 3;
    // The clock once per 256 seqs, not per row.
    if (seq % 256 == 255 && std::chrono::steady_clock::now() >= commit_at) {
      db.exec("COMMIT");
      db.exec("BEGIN");
      commit_at = std::chrono::steady_clock::now() + kTransaction;
    }
  }
  db.exec("COMMIT");
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  return static_cast<double>(inserted) / elapsed.count();
}

}  // namespace grindid::bench
