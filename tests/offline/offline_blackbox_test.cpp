// grindid-offline as a user runs it: simulated input, the shipped config, real processes.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "support/scratch_dir.hpp"

namespace {

namespace fs = std::filesystem;

const std::string kExe = GRINDID_OFFLINE_EXE;
const std::string kOfflineYaml = std::string(GRINDID_CONFIG_DIR) + "/offline.yaml";

struct Outcome {
  int exit_code = -1;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::string> lines_of(const fs::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  return lines;
}

class OfflineBlackbox : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = grindid::test::make_scratch_dir(std::string("offline-") + info->name());
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path file(const std::string& name) const { return dir_ / name; }

  Outcome run(const std::string& arguments) const {
    const fs::path out = file("stdout.txt");
    const fs::path err = file("stderr.txt");
    const std::string command =
        "'" + kExe + "' " + arguments + " >'" + out.string() + "' 2>'" + err.string() + "'";
    const int status = std::system(command.c_str());
    Outcome o;
    o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    o.out = slurp(out);
    o.err = slurp(err);
    return o;
  }

  // A short simulation: 5 levels x (1 + 0.5 + 2 + 0.5 + 1) s x 512 Hz = 12800 rows.
  fs::path simulate(const std::string& extra = "") const {
    const fs::path csv = file("sim.csv");
    const Outcome o = run("--write-sim '" + csv.string() + "' --contact-s 2 --seed 5 " + extra);
    EXPECT_EQ(o.exit_code, 0) << o.err;
    return csv;
  }

  fs::path write(const std::string& name, const std::string& text) const {
    std::ofstream(file(name)) << text;
    return file(name);
  }

  fs::path dir_;
};

constexpr std::size_t kSimRows = 12800;

TEST_F(OfflineBlackbox, HelpDescribesTheOptions) {
  const Outcome o = run("--help");
  EXPECT_EQ(o.exit_code, 0);
  for (const char* option : {"--config", "--input", "--output", "--decimation", "--log-level",
                             "--write-sim", "--sim-config", "--exponent", "--seed"}) {
    EXPECT_NE(o.out.find(option), std::string::npos) << option;
  }
}

TEST_F(OfflineBlackbox, WriteSimProducesTheSimulatorCsv) {
  const fs::path csv = simulate();
  const auto lines = lines_of(csv);
  ASSERT_EQ(lines.size(), kSimRows + 1);
  EXPECT_EQ(lines[0], "t,x_m,xdot,F_N,P_W,contact,h_true,b_true,n_true");
  // Same seed, same file.
  const fs::path again = file("again.csv");
  ASSERT_EQ(run("--write-sim '" + again.string() + "' --contact-s 2 --seed 5").exit_code, 0);
  EXPECT_EQ(slurp(csv), slurp(again));
}

TEST_F(OfflineBlackbox, HelpDescribesTheRawAndFlexibleModes) {
  const Outcome o = run("--help");
  EXPECT_EQ(o.exit_code, 0);
  for (const char* text : {"--raw", "--flexible", "--rate", "offline-rig.yaml", "gauge_um"}) {
    EXPECT_NE(o.out.find(text), std::string::npos) << text;
  }
}

TEST_F(OfflineBlackbox, WriteSimRawWritesTheRawChannelsAtTheSensorRate) {
  const fs::path csv = simulate("--raw --flexible");
  const auto lines = lines_of(csv);
  ASSERT_EQ(lines.size(), kSimRows + 1);
  EXPECT_EQ(lines[0], "t,ax_g,ay_g,az_g,gauge_um,Fx_N,Fy_N,Fz_N,P_W,h_true,b_true,n_true");
  // Before the first pass the gauge reads the 2 mm clearance, in micrometres.
  const std::string first = lines[1];
  const auto gauge_at = [](const std::string& row) {
    std::size_t at = 0;
    for (int comma = 0; comma < 4; ++comma) at = row.find(',', at) + 1;
    return std::stod(row.substr(at));
  };
  EXPECT_NEAR(gauge_at(first), -2000.0, 10.0) << first;

  const fs::path fast = file("fast.csv");
  ASSERT_EQ(
      run("--write-sim '" + fast.string() + "' --contact-s 2 --seed 5 --raw --rate 2048").exit_code,
      0);
  const auto fast_lines = lines_of(fast);
  ASSERT_EQ(fast_lines.size(), 4 * kSimRows + 1);
  EXPECT_EQ(fast_lines[2].rfind("0.00048828125,", 0), 0u) << fast_lines[2];
}

TEST_F(OfflineBlackbox, SimConfigSetsTheFlexibleAndRawKeys) {
  // The shipped sim.yaml (every key at its default) gives the same raw file as no config.
  const fs::path csv = simulate("--raw --flexible");
  const fs::path shipped = file("shipped.csv");
  ASSERT_EQ(run("--write-sim '" + shipped.string() + "' --contact-s 2 --seed 5 --raw --flexible " +
                "--sim-config '" + std::string(GRINDID_CONFIG_DIR) + "/sim.yaml'")
                .exit_code,
            0);
  EXPECT_EQ(slurp(csv), slurp(shipped));
  // A key changes the file; a bad value is an error naming it.
  const fs::path yaml = write("quiet.yaml",
                              "simulation:\n  flexible_manipulator: true\n  force_offset_n: 0\n"
                              "  force_drift_n_per_s: 0\n  force_wander_n: 0\n");
  const fs::path quiet = file("quiet.csv");
  ASSERT_EQ(run("--write-sim '" + quiet.string() + "' --contact-s 2 --seed 5 --raw --sim-config '" +
                yaml.string() + "'")
                .exit_code,
            0);
  EXPECT_NE(slurp(csv), slurp(quiet));
  const fs::path bad = write("bad.yaml", "simulation:\n  gauge_bandwidth_hz: -1\n");
  const Outcome o =
      run("--write-sim '" + file("x.csv").string() + "' --raw --sim-config '" + bad.string() + "'");
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find("gauge_bandwidth_hz"), std::string::npos) << o.err;
}

TEST_F(OfflineBlackbox, RawOptionsNeedWriteSim) {
  for (const char* option : {"--raw", "--flexible", "--rate 2048"}) {
    const Outcome o = run(std::string("--config '") + kOfflineYaml + "' --input x.csv " + option);
    EXPECT_NE(o.exit_code, 0) << option;
  }
}

TEST_F(OfflineBlackbox, RigConfigReadsARawRecording) {
  const fs::path csv = simulate("--raw --flexible");
  const Outcome o = run("--config '" + std::string(GRINDID_CONFIG_DIR) +
                        "/offline-rig.yaml' --input '" + csv.string() + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  for (const char* text : {"Stiffness h", "truth", "ukf-n", "rls-log"}) {
    EXPECT_NE(o.out.find(text), std::string::npos) << text << "\n" << o.out;
  }
  EXPECT_NE(o.out.find("16400.0"), std::string::npos) << o.out;  // truth h at 500 W
}

TEST_F(OfflineBlackbox, RunsEveryEstimatorAndPrintsTheTable) {
  const fs::path csv = simulate();
  const fs::path out = file("estimates.csv");
  const Outcome o = run("--config '" + kOfflineYaml + "' --input '" + csv.string() +
                        "' --output '" + out.string() + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;

  const auto lines = lines_of(out);
  ASSERT_EQ(lines.size(), 4 * kSimRows + 1);  // one row per estimator per sample
  EXPECT_EQ(lines[0].rfind("estimator_id,seq,time_s,power_w,in_contact,stiffness,damping,"
                           "exponent,stiffness_sd,damping_sd,exponent_sd,predicted_force_n,"
                           "innovation_n,nis,flags",
                           0),
            0u);
  std::size_t per_estimator[4] = {0, 0, 0, 0};
  const char* ids[4] = {"ukf,", "ukf-n,", "rls,", "rls-log,"};
  for (std::size_t i = 1; i < lines.size(); ++i) {
    for (int k = 0; k < 4; ++k) per_estimator[k] += lines[i].rfind(ids[k], 0) == 0 ? 1 : 0;
  }
  for (int k = 0; k < 4; ++k) EXPECT_EQ(per_estimator[k], kSimRows) << ids[k];
  // The four estimators answer each sample in turn, in seq order.
  EXPECT_EQ(lines[1].rfind("ukf,0,0,500,0,", 0), 0u) << lines[1];
  EXPECT_EQ(lines[4].rfind("rls-log,0,0,", 0), 0u) << lines[4];
  EXPECT_EQ(lines[5].rfind("ukf,1,0.001953125,", 0), 0u) << lines[5];

  // The table: three blocks, a row per power level, a column per estimator plus the truth.
  for (const char* text :
       {"Damping b", "Stiffness h", "Exponent n", "truth", "ukf-n", "rls-log", "last 5 %"}) {
    EXPECT_NE(o.out.find(text), std::string::npos) << text << "\n" << o.out;
  }
  for (const char* power : {" 500 ", " 1500 ", " 2000 ", " 2500 ", " 3000 "}) {
    EXPECT_NE(o.out.find(power), std::string::npos) << power;
  }
  EXPECT_NE(o.out.find("222.20"), std::string::npos) << o.out;  // truth b at 500 W
  EXPECT_NE(o.err.find("processed 12800 rows"), std::string::npos) << o.err;
}

TEST_F(OfflineBlackbox, DecimationWritesEveryKthSample) {
  const fs::path csv = simulate();
  const fs::path out = file("estimates.csv");
  const Outcome o = run("--config '" + kOfflineYaml + "' --input '" + csv.string() +
                        "' --output '" + out.string() + "' --decimation 10");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  const auto lines = lines_of(out);
  EXPECT_EQ(lines.size(), 4 * kSimRows / 10 + 1);
  EXPECT_EQ(lines[5].rfind("ukf,10,", 0), 0u) << lines[5];
}

TEST_F(OfflineBlackbox, MalformedRowsAreSkippedWithLineNumbers) {
  const fs::path csv = simulate();
  std::ofstream(csv, std::ios::app) << "1000,0.001,0\n"                // line 12802: 3 fields
                                    << "1001,abc,0,10,500,1,1,1,1\n";  // line 12803
  const Outcome o = run("--config '" + kOfflineYaml + "' --input '" + csv.string() + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_NE(o.err.find(csv.string() + ":12802: expected 9 fields, got 3"), std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find(csv.string() + ":12803: column 'x_m': 'abc' is not a number"),
            std::string::npos)
      << o.err;
  EXPECT_NE(o.err.find("2 malformed rows skipped"), std::string::npos) << o.err;
}

TEST_F(OfflineBlackbox, FailPolicyStopsAtTheFirstMalformedRow) {
  const fs::path csv = simulate();
  std::ofstream(csv, std::ios::app) << "1000,0.001,nan,10,500,1,1,1,1\n";  // line 12802
  std::string yaml = slurp(kOfflineYaml);
  const std::string skip = "on_malformed: skip";
  ASSERT_NE(yaml.find(skip), std::string::npos);
  yaml.replace(yaml.find(skip), skip.size(), "on_malformed: fail");
  const fs::path config = write("fail.yaml", yaml);
  const Outcome o = run("--config '" + config.string() + "' --input '" + csv.string() + "'");
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find(csv.string() + ":12802: column 'xdot': non-finite value 'nan'"),
            std::string::npos)
      << o.err;
}

TEST_F(OfflineBlackbox, UnknownKeyIsAnErrorNamingFileLineAndKey) {
  std::string yaml = slurp(kOfflineYaml);
  yaml += "outptu:\n  decimation: 2\n";
  const fs::path config = write("typo.yaml", yaml);
  const std::size_t line = lines_of(config).size() - 1;
  const Outcome o = run("--config '" + config.string() + "' --input '" + kOfflineYaml + "'");
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find(config.string() + ":" + std::to_string(line) + ": outptu: unknown key"),
            std::string::npos)
      << o.err;
}

TEST_F(OfflineBlackbox, MissingKeyIsAnErrorNamingTheKey) {
  const fs::path config = write("missing.yaml",
                                "input:\n  columns:\n    time: {name: t}\n    force: {name: F_N}\n"
                                "estimators:\n  - {algorithm: ukf}\n");
  const Outcome o = run("--config '" + config.string() + "' --input '" + kOfflineYaml + "'");
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find(config.string() + ":3: input.columns: grindid-offline needs a motion role "
                                         "(penetration, displacement or acceleration)"),
            std::string::npos)
      << o.err;
}

TEST_F(OfflineBlackbox, UnknownAlgorithmIsAnError) {
  const fs::path config = write("algo.yaml",
                                "input:\n  columns:\n    time: {name: t}\n"
                                "    penetration: {name: x_m}\n    force: {name: F_N}\n"
                                "estimators:\n  - {algorithm: ukf}\n  - id: b\n"
                                "    algorithm: ukff\n");
  const Outcome o = run("--config '" + config.string() + "' --input '" + kOfflineYaml + "'");
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find(config.string() + ":9: estimators[1].algorithm: unknown algorithm 'ukff'"),
            std::string::npos)
      << o.err;
}

TEST_F(OfflineBlackbox, WorksWithoutVelocityColumnAndInMillimetres) {
  // Rewrite the simulated file in mm without xdot: velocity must be differentiated.
  const fs::path csv = simulate();
  const fs::path mm = file("mm.csv");
  {
    std::ifstream in(csv);
    std::ofstream out(mm);
    std::string line;
    std::getline(in, line);
    out << "t,x_mm,F_N,P_W\n";
    while (std::getline(in, line)) {
      std::vector<std::string> f;
      std::stringstream fields(line);
      for (std::string v; std::getline(fields, v, ',');) f.push_back(v);
      out << f[0] << "," << std::stod(f[1]) * 1e3 << "," << f[3] << "," << f[4] << "\n";
    }
  }
  const fs::path config = write("mm.yaml",
                                "input:\n  columns:\n    time: {name: t}\n"
                                "    penetration: {name: x_mm, scale: 1.0e-3}\n"
                                "    force: {name: F_N}\n    power: {name: P_W}\n"
                                "estimators:\n  - {algorithm: ukf}\n");
  const fs::path out = file("estimates.csv");
  const Outcome o = run("--config '" + config.string() + "' --input '" + mm.string() +
                        "' --output '" + out.string() + "'");
  ASSERT_EQ(o.exit_code, 0) << o.err;
  EXPECT_EQ(lines_of(out).size(), kSimRows + 1);
  EXPECT_NE(o.err.find("differentiating penetration"), std::string::npos) << o.err;
  EXPECT_EQ(o.out.find("truth"), std::string::npos);
  EXPECT_NE(o.out.find(" 3000 "), std::string::npos) << o.out;
}

TEST_F(OfflineBlackbox, MissingInputIsAnError) {
  const Outcome o = run("--config '" + kOfflineYaml + "'");
  EXPECT_NE(o.exit_code, 0);
  EXPECT_NE(o.err.find("--input"), std::string::npos) << o.err;
}

}  // namespace
