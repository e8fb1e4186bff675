// Rows per second into each store through RecordWriter, as the logger writes them: per seq one
// sample and two estimates (two estimators), default batches (2000 rows per transaction).
//   grindid-store-bench --rows 300000 --db run.db --db postgresql://grindid@db.plant/recordings
//   grindid-store-bench --rows 300000 --local   (an SQLite file and a private PostgreSQL server
//                                                with fsync on, both in a temporary folder)
//   grindid-store-bench --rows 300000 --bare-sqlite   (RecordWriter into an SQLite file, then a
//                                   bare insert loop of the same schema and rows: the reference)
#include <CLI/CLI.hpp>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "bare_sqlite_loop.hpp"
#include "grindid/store/record_writer.hpp"
#include "support/pg_server.hpp"
#include "support/scratch_dir.hpp"

namespace {

using grindid::store::EstimateRow;
using grindid::store::RecordWriter;
using grindid::store::SampleRow;

// The rows of one seq, the same for both loops: one sample and the estimates of two estimators.
SampleRow bench_sample(std::uint64_t epoch, std::uint64_t seq) {
  SampleRow s;
  s.source_id = "bench";
  s.epoch = epoch;
  s.seq = seq;
  s.stamp_s = 0.0005 * static_cast<double>(seq);
  s.penetration_m = 1e-4;
  s.velocity_mps = -0.01;
  s.force_n = 20.0;
  s.power_setpoint_w = 500;
  s.in_contact = true;
  s.utc_s = 1766250000.0 + s.stamp_s;
  return s;
}

EstimateRow bench_estimate(const SampleRow& s, const char* estimator) {
  EstimateRow e;
  e.estimator_id = estimator;
  e.algorithm = estimator;
  e.source_id = s.source_id;
  e.epoch = s.epoch;
  e.seq = s.seq;
  e.stamp_s = s.stamp_s;
  e.stiffness = 1.64e4;
  e.damping = 222.2;
  e.exponent = 1.0;
  e.stiffness_sd = e.damping_sd = e.exponent_sd = 0.1;
  e.predicted_force_n = 20.0;
  e.innovation_n = 0.01;
  e.nis = 0.5;
  e.update_ns = 4000;
  return e;
}

constexpr const char* kEstimators[] = {"ukf", "rls"};

std::uint64_t epoch_now() {
  return static_cast<std::uint64_t>(std::chrono::system_clock::now().time_since_epoch() /
                                    std::chrono::microseconds(1));
}

double rows_per_second(const std::string& uri, std::uint64_t rows) {
  const auto epoch = epoch_now();
  const auto start = std::chrono::steady_clock::now();
  RecordWriter writer(uri, grindid::store::RunStart{0, "bench", "grindid-store-bench"});
  for (std::uint64_t seq = 0; writer.counters().rows_stored() + writer.pending_rows() < rows;
       ++seq) {
    const SampleRow s = bench_sample(epoch, seq);
    writer.add(s);
    for (const char* estimator : kEstimators) writer.add(bench_estimate(s, estimator));
  }
  writer.close();
  const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - start;
  return static_cast<double>(writer.counters().rows_stored()) / elapsed.count();
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"grindid-store-bench: rows/s into SQLite and PostgreSQL through RecordWriter"};
  std::vector<std::string> stores;
  std::uint64_t rows = 300000;
  bool local = false, bare = false;
  cli.add_option("--db", stores, "a store URI (repeatable)");
  cli.add_option("--rows", rows, "rows per store (default 300000)");
  cli.add_flag("--local", local,
               "add an SQLite file and a private PostgreSQL server in a temporary folder");
  cli.add_flag("--bare-sqlite", bare,
               "RecordWriter into an SQLite file and a bare SQLite insert loop of the same rows, "
               "both in a temporary folder, and their ratio");
  CLI11_PARSE(cli, argc, argv);
  try {
    std::unique_ptr<grindid::test::ScratchDir> dir;
    std::unique_ptr<grindid::test::PgTestServer> server;
    if (local) {
      dir = std::make_unique<grindid::test::ScratchDir>("store-bench");
      stores.push_back(dir->file("bench.db"));
      const auto reason = grindid::test::PgTestServer::unavailable_reason();
      if (reason.empty()) {
        server = std::make_unique<grindid::test::PgTestServer>(/*durable=*/true);
        stores.push_back(server->create_database("bench"));
      } else {
        std::cerr << "no local PostgreSQL server: " << reason << "\n";
      }
    }
    if (bare) {
      const grindid::test::ScratchDir bare_dir("store-bench-bare");
      const double record_writer = rows_per_second(bare_dir.file("record_writer.db"), rows);
      const double loop = grindid::bench::bare_sqlite_rows_per_second(
          bare_dir.file("bare.db"), rows, [epoch = epoch_now()](std::uint64_t seq) {
            const SampleRow s = bench_sample(epoch, seq);
            return grindid::bench::SeqRows{s, bench_estimate(s, kEstimators[0]),
                                           bench_estimate(s, kEstimators[1])};
          });
      std::printf("RecordWriter (SQLite) %10.0f rows/s\n", record_writer);
      std::printf("bare SQLite loop      %10.0f rows/s\n", loop);
      std::printf("ratio RecordWriter / bare %.3f\n", record_writer / loop);
    }
    for (const auto& store : stores) {
      const double rate = rows_per_second(store, rows);
      std::printf("%-60s %10.0f rows/s\n", store.c_str(), rate);
    }
  } catch (const std::exception& error) {
    std::cerr << "grindid-store-bench: " << error.what() << "\n";
    return 1;
  }
  return 0;
}
