// The logger's store side against the floor SQLite sets, in one run on one machine: rows/s of a
// bare sqlite3 loop (the grindid schema, prepared INSERT OR IGNORE, SQLITE_STATIC binds, one
// transaction per --batch rows) and of RecordWriter with the logger's settings, both writing the
// demo's mix (per seq one sample and the answers of two estimators) into fresh files.
//   grindid-logger-rows-bench --rows 600000 [--batch 100000] [--dir DIR]
#include <sqlite3.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "grindid/store/database.hpp"
#include "grindid/store/record_writer.hpp"
#include "grindid/store/schema.hpp"
#include "support/scratch_dir.hpp"

namespace {

using grindid::store::EstimateRow;
using grindid::store::SampleRow;
using Clock = std::chrono::steady_clock;

const char* const kEstimators[] = {"ukf-1", "rls-1"};
const char* const kAlgorithms[] = {"ukf", "rls"};

SampleRow sample(std::uint64_t seq) {
  SampleRow s;
  s.source_id = "sim-1";
  s.epoch = 1;
  s.seq = seq;
  s.stamp_s = 0.0005 * static_cast<double>(seq);
  s.penetration_m = 1e-4;
  s.velocity_mps = -0.01;
  s.force_n = 20.0;
  s.power_setpoint_w = 500;
  s.in_contact = true;
  s.utc_s = 1.7e9 + s.stamp_s;
  return s;
}

EstimateRow estimate(std::uint64_t seq, int which) {
  EstimateRow e;
  e.estimator_id = kEstimators[which];
  e.algorithm = kAlgorithms[which];
  e.source_id = "sim-1";
  e.epoch = 1;
  e.seq = seq;
  e.stamp_s = 0.0005 * static_cast<double>(seq);
  e.stiffness = 1e5;
  e.damping = 300;
  e.exponent = 1.5;
  e.stiffness_sd = 10;
  e.damping_sd = 1;
  e.exponent_sd = 0.01;
  e.predicted_force_n = 20;
  e.innovation_n = 0.1;
  e.nis = 1;
  e.update_ns = 100;
  return e;
}

void check(int rc, sqlite3* db, const char* what) {
  if (rc != SQLITE_OK && rc != SQLITE_DONE) {
    throw std::runtime_error(std::string(what) + ": " + sqlite3_errmsg(db));
  }
}

void bind_text(sqlite3_stmt* s, int index, const std::string& text) {
  sqlite3_bind_text(s, index, text.data(), static_cast<int>(text.size()), SQLITE_STATIC);
}

// The floor: what SQLite itself costs for these rows, with nothing of grindid around it.
double bare_rows_per_second(const std::string& path, std::uint64_t rows, std::uint64_t batch) {
  {
    grindid::store::Database schema(path, grindid::store::Database::Mode::kReadWriteCreate);
    grindid::store::create_schema(schema);
  }
  sqlite3* db = nullptr;
  check(sqlite3_open(path.c_str(), &db), db, "open");
  check(sqlite3_exec(db, "PRAGMA journal_mode=WAL; PRAGMA synchronous=NORMAL", nullptr, nullptr,
                     nullptr),
        db, "pragma");
  sqlite3_stmt* ins_sample = nullptr;
  sqlite3_stmt* ins_estimate = nullptr;
  check(sqlite3_prepare_v2(db,
                           "INSERT OR IGNORE INTO samples(run_id, source_id, seq, stamp_s, "
                           "penetration_m, velocity_mps, force_n, power_setpoint_w, in_contact, "
                           "utc_s, epoch) VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11)",
                           -1, &ins_sample, nullptr),
        db, "prepare");
  check(sqlite3_prepare_v2(
            db,
            "INSERT OR IGNORE INTO estimates(run_id, estimator_id, algorithm, source_id, seq, "
            "stamp_s, stiffness, damping, exponent, stiffness_sd, damping_sd, exponent_sd, "
            "predicted_force_n, innovation_n, nis, flags, update_ns, epoch) VALUES(?1, ?2, ?3, "
            "?4, ?5, ?6, ?7, ?8, ?9, ?10, ?11, ?12, ?13, ?14, ?15, ?16, ?17, ?18)",
            -1, &ins_estimate, nullptr),
        db, "prepare");
  const auto start = Clock::now();
  std::uint64_t written = 0;
  sqlite3_exec(db, "BEGIN", nullptr, nullptr, nullptr);
  for (std::uint64_t seq = 0; written < rows; ++seq) {
    const SampleRow s = sample(seq);
    sqlite3_bind_int64(ins_sample, 1, 1);
    bind_text(ins_sample, 2, s.source_id);
    sqlite3_bind_int64(ins_sample, 3, static_cast<sqlite3_int64>(s.seq));
    sqlite3_bind_double(ins_sample, 4, s.stamp_s);
    sqlite3_bind_double(ins_sample, 5, s.penetration_m);
    sqlite3_bind_double(ins_sample, 6, s.velocity_mps);
    sqlite3_bind_double(ins_sample, 7, s.force_n);
    sqlite3_bind_double(ins_sample, 8, s.power_setpoint_w);
    sqlite3_bind_int64(ins_sample, 9, 1);
    sqlite3_bind_double(ins_sample, 10, s.utc_s);
    sqlite3_bind_int64(ins_sample, 11, static_cast<sqlite3_int64>(s.epoch));
    check(sqlite3_step(ins_sample), db, "insert sample");
    sqlite3_reset(ins_sample);
    ++written;
    for (int which = 0; which < 2; ++which) {
      const EstimateRow e = estimate(seq, which);
      sqlite3_bind_int64(ins_estimate, 1, 1);
      bind_text(ins_estimate, 2, e.estimator_id);
      bind_text(ins_estimate, 3, e.algorithm);
      bind_text(ins_estimate, 4, e.source_id);
      sqlite3_bind_int64(ins_estimate, 5, static_cast<sqlite3_int64>(e.seq));
      const double values[] = {e.stamp_s,      e.stiffness,  e.damping,     e.exponent,
                               e.stiffness_sd, e.damping_sd, e.exponent_sd, e.predicted_force_n,
                               e.innovation_n, e.nis};
      for (int i = 0; i < 10; ++i) sqlite3_bind_double(ins_estimate, 6 + i, values[i]);
      sqlite3_bind_int64(ins_estimate, 16, e.flags);
      sqlite3_bind_int64(ins_estimate, 17, e.update_ns);
      sqlite3_bind_int64(ins_estimate, 18, static_cast<sqlite3_int64>(e.epoch));
      check(sqlite3_step(ins_estimate), db, "insert estimate");
      sqlite3_reset(ins_estimate);
      ++written;
    }
    if (written % batch < 3) {
      check(sqlite3_exec(db, "COMMIT; BEGIN", nullptr, nullptr, nullptr), db, "commit");
    }
  }
  check(sqlite3_exec(db, "COMMIT", nullptr, nullptr, nullptr), db, "commit");
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  sqlite3_finalize(ins_sample);
  sqlite3_finalize(ins_estimate);
  sqlite3_close(db);
  return static_cast<double>(written) / seconds;
}

// What the logger's writer does with the same rows (default WriterOptions: the logger's).
double writer_rows_per_second(const std::string& path, std::uint64_t rows) {
  grindid::store::RecordWriter writer(path, grindid::store::RunStart{0, "bench", "bench"});
  const auto start = Clock::now();
  std::uint64_t added = 0;
  for (std::uint64_t seq = 0; added < rows; ++seq) {
    writer.add(sample(seq));
    writer.add(estimate(seq, 0));
    writer.add(estimate(seq, 1));
    added += 3;
  }
  writer.flush();
  const double seconds = std::chrono::duration<double>(Clock::now() - start).count();
  if (writer.counters().rows_stored() != added) throw std::runtime_error("rows were not stored");
  return static_cast<double>(added) / seconds;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"grindid-logger-rows-bench: RecordWriter rows/s against a bare SQLite loop"};
  std::uint64_t rows = 600000;
  std::uint64_t batch = 100000;
  std::string dir;
  app.add_option("--rows", rows, "rows per measurement (one sample, two estimates per seq)");
  app.add_option("--batch", batch, "rows per transaction of the bare loop");
  app.add_option("--dir", dir, "folder for the two files (default: a fresh temporary one)");
  CLI11_PARSE(app, argc, argv);
  std::unique_ptr<grindid::test::ScratchDir> scratch;
  if (dir.empty()) {
    scratch = std::make_unique<grindid::test::ScratchDir>("logger-rows-bench");
    dir = scratch->path().string();
  }
  try {
    const double bare = bare_rows_per_second(dir + "/bare.db", rows, batch);
    const double writer = writer_rows_per_second(dir + "/writer.db", rows);
    std::printf("bare sqlite loop: %.0f rows/s\nRecordWriter:     %.0f rows/s (%.2fx bare)\n", bare,
                writer, writer / bare);
  } catch (const std::exception& error) {
    std::fprintf(stderr, "grindid-logger-rows-bench: %s\n", error.what());
    return 1;
  }
  return 0;
}
