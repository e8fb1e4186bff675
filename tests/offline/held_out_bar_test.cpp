// The estimation bar on recordings the default tuning never saw: two recordings per exponent,
// five power levels each, from a cell unlike the tuning simulator (another wheel speed, a 17 Hz
// robot mode, other depths and parameters; at n = 1.5 h ~ 5e5-7e5 N/m^1.5 at x ~ 1 mm), written
// in mm, mm/s and N and read through configs/offline.yaml with only the unit scales changed.
// Every estimator's settled h and n must be within 0.5 % and b within 6 % of the truth, and
// |b error| below 3 of the estimator's reported sd at the segment's end, in at least 9 of
// every 10 segments. The errors are printed.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "grindid/estimation/estimator.hpp"
#include "grindid/sim/simulation_csv.hpp"
#include "offline_config.hpp"
#include "offline_run.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::offline {
namespace {

sim::SimulationConfig held_out_cell(double n, std::uint64_t seed) {
  sim::SimulationConfig c;
  c.exponent = n;
  c.seed = seed;
  c.wheel_rpm = 2800.0;
  c.robot_mode_hz = 17.0;
  c.depth_variation = 0.15;
  c.levels.clear();
  const double power[] = {500.0, 1500.0, 2000.0, 2500.0, 3000.0};
  if (n == 1.0) {
    const double h[] = {1.5e4, 1.7e4, 1.9e4, 2.1e4, 2.4e4};
    const double b[] = {200.0, 240.0, 290.0, 330.0, 390.0};
    const double force[] = {18.0, 26.0, 34.0, 42.0, 50.0};
    for (int i = 0; i < 5; ++i) c.levels.push_back({power[i], h[i], b[i], force[i]});
  } else {
    const double x0 = 1.0e-3;
    const double h[] = {5.0e5, 5.5e5, 6.0e5, 6.5e5, 7.0e5};
    const double b[] = {7.0e3, 8.1e3, 9.3e3, 1.05e4, 1.2e4};
    for (int i = 0; i < 5; ++i) c.levels.push_back({power[i], h[i], b[i], h[i] * std::pow(x0, n)});
  }
  return c;
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream in(line);
  for (std::string field; std::getline(in, field, ',');) fields.push_back(field);
  return fields;
}

// Rewrites the simulator's SI file with the penetration in mm and its rate in mm/s.
void write_in_millimetres(const std::string& si_path, const std::string& mm_path) {
  std::ifstream in(si_path);
  std::ofstream out(mm_path);
  std::string line;
  std::getline(in, line);
  auto header = split(line);
  std::size_t x = header.size(), v = header.size();
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] == "x_m") x = i, header[i] = "x_mm";
    if (header[i] == "xdot") v = i, header[i] = "xdot_mmps";
  }
  ASSERT_LT(x, header.size());
  ASSERT_LT(v, header.size());
  for (std::size_t i = 0; i < header.size(); ++i) out << (i ? "," : "") << header[i];
  out << "\n";
  char number[32];
  while (std::getline(in, line)) {
    auto fields = split(line);
    for (std::size_t i : {x, v}) {
      std::snprintf(number, sizeof number, "%.9g", std::stod(fields[i]) * 1.0e3);
      fields[i] = number;
    }
    for (std::size_t i = 0; i < fields.size(); ++i) out << (i ? "," : "") << fields[i];
    out << "\n";
  }
}

// The reported damping sd at the last in-contact row of each contact segment, per estimator.
std::map<std::string, std::vector<double>> reported_damping_sd(const std::string& estimates) {
  std::ifstream in(estimates);
  std::string line;
  std::getline(in, line);
  const auto header = split(line);
  auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < header.size(); ++i) {
      if (header[i] == name) return i;
    }
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  const std::size_t id = column("estimator_id"), contact = column("in_contact"),
                    sd = column("damping_sd");
  std::map<std::string, std::vector<double>> out;
  std::map<std::string, bool> was_in_contact;
  while (std::getline(in, line)) {
    const auto f = split(line);
    const bool now = f[contact] == "1";
    auto& list = out[f[id]];
    if (now && !was_in_contact[f[id]]) list.push_back(0.0);
    if (now) list.back() = std::stod(f[sd]);
    was_in_contact[f[id]] = now;
  }
  return out;
}

struct Score {
  int segments = 0;
  int passed = 0;
};

TEST(HeldOutBar, EveryEstimatorMeetsTheBarInNineOfTenSegments) {
  const grindid::test::ScratchDir scratch("held-out");
  std::map<std::string, Score> scores;
  for (const double n : {1.0, 1.5}) {
    for (const std::uint64_t seed : {201u, 202u}) {
      const std::string tag = "n" + std::to_string(n) + "-" + std::to_string(seed);
      const auto si = (scratch.path() / (tag + "-si.csv")).string();
      const auto mm = (scratch.path() / (tag + ".csv")).string();
      const auto estimates = (scratch.path() / (tag + "-estimates.csv")).string();
      sim::write_simulation_csv(held_out_cell(n, seed), si);
      write_in_millimetres(si, mm);

      OfflineConfig config = load_offline_config(std::string(GRINDID_CONFIG_DIR) + "/offline.yaml");
      config.input.penetration = config::ColumnSpec{"x_mm", 1.0e-3};
      config.input.velocity = config::ColumnSpec{"xdot_mmps", 1.0e-3};
      for (auto& e : config.estimators) {
        if (!estimation::estimates_exponent(e.algorithm)) e.exponent = n;
      }
      const RunResult result = run_offline(config, {mm, estimates});
      const auto sds = reported_damping_sd(estimates);
      const auto& truth = result.table.truth;
      ASSERT_EQ(truth.size(), 5u) << tag;
      for (std::size_t e = 0; e < result.table.estimators.size(); ++e) {
        const auto& lane = result.table.estimators[e];
        const bool with_n = estimation::estimates_exponent(config.estimators[e].algorithm);
        const auto& sd = sds.at(lane.estimator_id);
        ASSERT_EQ(lane.segments.size(), truth.size()) << lane.estimator_id;
        ASSERT_EQ(sd.size(), truth.size()) << lane.estimator_id;
        for (std::size_t s = 0; s < truth.size(); ++s) {
          const auto& got = lane.segments[s];
          const double h_err = got.stiffness_mean / truth[s].stiffness - 1.0;
          const double b_err = got.damping_mean / truth[s].damping - 1.0;
          const double n_err = with_n ? got.exponent_mean / truth[s].exponent - 1.0 : 0.0;
          const double b_in_sd = (got.damping_mean - truth[s].damping) / sd[s];
          const bool pass = std::abs(h_err) < 0.005 && std::abs(n_err) < 0.005 &&
                            std::abs(b_err) < 0.06 && std::abs(b_in_sd) < 3.0;
          std::printf("%-8s %s %4.0f W: h %+7.3f %%, b %+6.2f %% (%+5.2f sd), n %+6.3f %% %s\n",
                      lane.estimator_id.c_str(), tag.c_str(), got.power_w, 100 * h_err, 100 * b_err,
                      b_in_sd, 100 * n_err, pass ? "" : "MISSED");
          Score& score = scores[lane.estimator_id + " n=" + (n == 1.0 ? "1" : "1.5")];
          ++score.segments;
          score.passed += pass;
        }
      }
    }
  }
  for (const auto& [who, score] : scores) {
    std::printf("%-14s %d of %d segments within the bar\n", who.c_str(), score.passed,
                score.segments);
    EXPECT_GE(10 * score.passed, 9 * score.segments) << who;
  }
}

}  // namespace
}  // namespace grindid::offline
