#include "grindid/sim/simulation_csv.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "grindid/sim/grinding_simulator.hpp"
#include "support/scratch_dir.hpp"

namespace grindid::sim {
namespace {

TEST(SimulationCsv, HeaderAndOneRowPerSample) {
  SimulationConfig config;
  config.contact_s = 0.5;
  config.levels.resize(2);
  const grindid::test::ScratchDir scratch("sim-csv");
  const auto path = scratch.path() / "sim.csv";
  const std::size_t rows = write_simulation_csv(config, path.string());
  EXPECT_EQ(rows, GrindingSimulator(config).total_samples());

  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "t,x_m,xdot,F_N,P_W,contact,h_true,b_true,n_true");
  std::size_t lines = 0;
  std::string line;
  std::string first;
  while (std::getline(in, line)) {
    if (lines == 0) first = line;
    ++lines;
  }
  EXPECT_EQ(lines, rows);
  EXPECT_EQ(first.substr(0, 2), "0,");
  EXPECT_NE(first.find(",500,0,16400,222.2,1"), std::string::npos) << first;
}

TEST(SimulationCsv, UnwritablePathThrows) {
  EXPECT_THROW(write_simulation_csv(SimulationConfig{}, "/nonexistent-dir/x.csv"),
               std::runtime_error);
}

}  // namespace
}  // namespace grindid::sim
