// (c) The DDS path changes no number: a CSV replayed through acquisition -> estimator -> logger
// gives the estimates grindid-offline computes from the same file with the same tuning.
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include "db_checks.hpp"
#include "grindid/config/estimator_entry.hpp"
#include "grindid/config/input_mapping.hpp"
#include "grindid/config/mapping_reader.hpp"
#include "grindid/config/yaml_document.hpp"
#include "grindid/estimation/estimator.hpp"
#include "grindid/io/contact_csv_reader.hpp"
#include "grindid/store/queries.hpp"
#include "pipeline_fixture.hpp"

namespace grindid::pipeline_test {
namespace {

// The estimate columns of grindid-offline's CSV (stiffness .. flags) of a recorded row. The CSV
// prints the shortest text that reads back as the same double, so the comparison is exact.
std::vector<double> offline_fields(const store::EstimateRow& e) {
  return {e.stiffness,
          e.damping,
          e.exponent,
          e.stiffness_sd,
          e.damping_sd,
          e.exponent_sd,
          e.predicted_force_n,
          e.innovation_n,
          e.nis,
          static_cast<double>(e.flags)};
}

bool same_number(double a, double b) {
  return (std::isnan(a) && std::isnan(b)) || a == b;
}

bool same_fields(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (!same_number(a[i], b[i])) return false;
  }
  return true;
}

struct OfflineRow {
  std::string estimator_id;
  std::uint64_t seq = 0;
  std::vector<double> estimate_fields;  // stiffness .. flags
};

// estimator_id,seq,time_s,power_w,in_contact,stiffness,...,flags
std::vector<OfflineRow> read_offline_csv(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  std::vector<OfflineRow> rows;
  while (std::getline(in, line)) {
    std::vector<std::string> fields;
    std::stringstream split(line);
    for (std::string field; std::getline(split, field, ',');) fields.push_back(field);
    if (fields.size() != 15) ADD_FAILURE() << "unexpected offline row: " << line;
    if (fields.size() != 15) continue;
    OfflineRow row{fields[0], std::stoull(fields[1]), {}};
    for (auto field = fields.begin() + 5; field != fields.end(); ++field) {
      row.estimate_fields.push_back(std::strtod(field->c_str(), nullptr));
    }
    rows.push_back(std::move(row));
  }
  return rows;
}

TEST_F(PipelineTest, ReplayThroughDdsGivesTheOfflineEstimates) {
  constexpr int kDomain = 62;
  const auto csv = scratch("short_sim.csv");
  const auto offline_csv = scratch("offline_estimates.csv");
  const auto db_path = scratch("replay.db");
  ASSERT_EQ(run_to_end("write-sim", "grindid-offline",
                       {"--write-sim", csv, "--sim-config", test_config("short_sim.yaml")}),
            0);
  ASSERT_EQ(run_to_end("offline", "grindid-offline",
                       {"--config", test_config("offline_pair.yaml"), "--input", csv, "--output",
                        offline_csv}),
            0);

  auto& logger = start_logger(kDomain, db_path);
  auto& ukf = start_estimator(kDomain, "estimator_ukf.yaml");
  auto& rls = start_estimator(kDomain, "estimator_rls.yaml");
  auto& acquisition = start("acquisition", "grindid-acquisition",
                            {"--config", test_config("replay.yaml"), "--input", csv,
                             "--wait-readers", "3", "--wait-timeout", "30"},
                            kDomain);
  ASSERT_EQ(acquisition.wait_or_kill(60s), 0);
  ASSERT_EQ(ukf.wait_or_kill(30s), 0);
  ASSERT_EQ(rls.wait_or_kill(30s), 0);
  logger.send(SIGTERM);
  ASSERT_EQ(logger.wait_or_kill(30s), 0);

  store::Database db(db_path, store::Database::Mode::kReadOnly);
  const auto sources = store::list_sources(db);
  ASSERT_EQ(sources, std::vector<std::string>{"replay-short_sim"});
  std::map<std::pair<std::string, std::uint64_t>, store::EstimateRow> recorded;
  for (auto& row : store::read_estimates(db)) {
    recorded.emplace(std::make_pair(row.estimator_id, row.seq), row);
  }
  // Out of contact the estimators answer with skipped runs, which carry only the flags.
  std::map<std::pair<std::string, std::uint64_t>, std::uint32_t> skipped;
  for (const auto& run : store::read_skips(db)) {
    for (std::uint64_t i = 0; i < run.count; ++i) {
      skipped.emplace(std::make_pair(run.estimator_id, run.first_seq + i), run.flags);
    }
  }

  // 1. Against grindid-offline's own output, field by field, exactly.
  const auto offline = read_offline_csv(offline_csv);
  ASSERT_FALSE(offline.empty());
  EXPECT_EQ(offline.size(), recorded.size() + skipped.size());
  std::size_t mismatches = 0;
  for (const auto& row : offline) {
    const auto found = recorded.find({row.estimator_id, row.seq});
    if (found == recorded.end() && skipped.count({row.estimator_id, row.seq})) continue;
    if (found == recorded.end()) {
      if (++mismatches < 5)
        ADD_FAILURE() << "no recorded estimate " << row.estimator_id << " " << row.seq;
      continue;
    }
    if (!same_fields(offline_fields(found->second), row.estimate_fields) && ++mismatches < 5) {
      ADD_FAILURE() << row.estimator_id << " seq " << row.seq << " differs from grindid-offline";
    }
  }
  EXPECT_EQ(mismatches, 0u);

  // 2. Bit for bit against the estimation core run here on the same rows and tuning, so the
  //    check does not depend on grindid-offline's own reading of the file.
  const auto document = config::YamlDocument::load(test_config("offline_pair.yaml"));
  const config::MappingReader root(document, document.root(), "");
  const auto mapping = config::parse_input_mapping(root.child("input"));
  const auto records = io::read_contact_csv(csv, mapping);
  ASSERT_EQ(sample_seqs(db, "replay-short_sim").size(), records.size());
  for (const auto& estimator_config : config::parse_estimators(root, "estimators")) {
    SCOPED_TRACE(estimator_config.id);
    auto estimator = estimation::make_estimator(estimator_config);
    std::size_t different = 0;
    for (const auto& record : records) {
      const auto expected = estimator->update(
          {record.time_s, record.penetration_m, record.velocity_mps, record.force_n});
      const auto found = recorded.find({estimator_config.id, record.seq});
      if (const auto run = skipped.find({estimator_config.id, record.seq}); run != skipped.end()) {
        EXPECT_EQ(found, recorded.end()) << "seq " << record.seq << " answered twice";
        if (run->second != expected.flags && ++different < 5) {
          ADD_FAILURE() << "seq " << record.seq << ": skipped with flags " << run->second
                        << ", core flags " << expected.flags;
        }
        continue;
      }
      ASSERT_NE(found, recorded.end()) << "seq " << record.seq;
      const auto& got = found->second;
      const bool same =
          got.stiffness == expected.stiffness && got.damping == expected.damping &&
          got.exponent == expected.exponent && got.stiffness_sd == expected.stiffness_sd &&
          got.damping_sd == expected.damping_sd && got.exponent_sd == expected.exponent_sd &&
          got.predicted_force_n == expected.predicted_force_n &&
          got.innovation_n == expected.innovation_n && got.nis == expected.nis &&
          got.flags == expected.flags;
      if (!same && ++different < 5) {
        ADD_FAILURE() << "seq " << record.seq << ": recorded h " << got.stiffness << " b "
                      << got.damping << ", core h " << expected.stiffness << " b "
                      << expected.damping;
      }
    }
    EXPECT_EQ(different, 0u);
  }
}

}  // namespace
}  // namespace grindid::pipeline_test
