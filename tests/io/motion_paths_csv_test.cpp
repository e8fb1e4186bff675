// Every motion path end to end: a small generated CSV with the raw roles, in the units a cell
// writes them (mm, um, g, kN, vectors in the sensor frame), mapped by YAML as a user would,
// read by ContactCsvReader, and compared with the analytic x and x-dot.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <string>
#include <tuple>

#include "grindid/config/input_mapping.hpp"
#include "grindid/config/yaml_document.hpp"
#include "grindid/io/contact_csv_reader.hpp"
#include "io_test_support.hpp"

namespace grindid::io {
namespace {

constexpr double kTwoPi = 6.283185307179586;
constexpr double kG = 9.80665;
constexpr double kDepth = 1.0e-3;

// The process: 1 mm depth, a robot mode (17 Hz, 5 um) and the wheel (53.75 Hz, 2 um).
double x_at(double t) {
  return kDepth + 5e-6 * std::sin(kTwoPi * 17.0 * t + 0.4) +
         2e-6 * std::sin(kTwoPi * 53.75 * t + 1.1);
}
double v_at(double t) {
  return 5e-6 * kTwoPi * 17.0 * std::cos(kTwoPi * 17.0 * t + 0.4) +
         2e-6 * kTwoPi * 53.75 * std::cos(kTwoPi * 53.75 * t + 1.1);
}
double a_at(double t) {
  const double w1 = kTwoPi * 17.0, w2 = kTwoPi * 53.75;
  return -w1 * w1 * 5e-6 * std::sin(w1 * t + 0.4) - w2 * w2 * 2e-6 * std::sin(w2 * t + 1.1);
}
double force_at(double t) {
  return 30.0 + 4.0e6 * (x_at(t) - kDepth);
}
// What a 5 Hz first-order depth gauge reports of the vibration: it only sees the depth well.
double gauge_at(double t) {
  double x = kDepth;
  for (const auto& [a, f, p] : {std::tuple{5e-6, 17.0, 0.4}, std::tuple{2e-6, 53.75, 1.1}}) {
    const double r = f / 5.0;
    x += a / std::sqrt(1.0 + r * r) * std::sin(kTwoPi * f * t + p - std::atan(r));
  }
  return x;
}

config::InputMapping parse(const std::string& yaml) {
  const config::YamlDocument doc = config::YamlDocument::parse(yaml, "test.yaml");
  config::MappingReader root(doc, doc.root(), "");
  return config::parse_input_mapping(root.child("input"));
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.12g", v);
  return text;
}

// A CSV of `seconds` at rate_hz: header, then row(t) for each sample.
std::string csv(const std::string& header, double rate_hz, double seconds,
                const std::function<std::string(double)>& row) {
  std::string text = header + "\n";
  const auto n = static_cast<std::size_t>(seconds * rate_hz);
  for (std::size_t i = 0; i < n; ++i) text += row(static_cast<double>(i) / rate_hz) + "\n";
  return text;
}

struct Accuracy {
  std::size_t records = 0;
  double worst_x_m = 0.0, worst_v_mps = 0.0, worst_f_n = 0.0;
};

// Worst errors of the records more than margin_s away from both ends.
Accuracy check(const std::string& text, const std::string& yaml, double margin_s,
               const std::string& label) {
  test::TempFile file(label, text);
  const auto records = read_contact_csv(file.path(), parse(yaml));
  Accuracy a;
  a.records = records.size();
  if (records.empty()) return a;
  const double end = records.back().time_s;
  for (const auto& r : records) {
    if (r.time_s < margin_s || r.time_s > end - margin_s) continue;
    a.worst_x_m = std::max(a.worst_x_m, std::abs(r.penetration_m - x_at(r.time_s)));
    a.worst_v_mps = std::max(a.worst_v_mps, std::abs(r.velocity_mps - v_at(r.time_s)));
    a.worst_f_n = std::max(a.worst_f_n, std::abs(r.force_n - force_at(r.time_s)));
  }
  return a;
}

// The wheel's velocity amplitude is 0.68 mm/s, the robot mode's 0.53 mm/s.
constexpr double kVelocityTolerance = 1e-6;  // m/s: 0.2 % of the peak
constexpr double kPositionTolerance = 2e-9;  // m: the CSV keeps 12 digits

TEST(MotionPathsCsv, PenetrationAndVelocity) {
  const auto a = check(csv("t,x_mm,v_mm_s,F_kN", 512.0, 2.0,
                           [](double t) {
                             return number(t) + "," + number(x_at(t) * 1e3) + "," +
                                    number(v_at(t) * 1e3) + "," + number(force_at(t) * 1e-3);
                           }),
                       "input:\n  columns:\n    time: {name: t}\n"
                       "    penetration: {name: x_mm, scale: 1.0e-3}\n"
                       "    velocity: {name: v_mm_s, scale: 1.0e-3}\n"
                       "    force: {name: F_kN, scale: 1000}\n",
                       0.0, "grindid_path_pen_vel");
  EXPECT_EQ(a.records, 1024u);
  EXPECT_LT(a.worst_x_m, 1e-14);  // as read, to the CSV's 12 digits
  EXPECT_LT(a.worst_v_mps, 1e-14);
  EXPECT_LT(a.worst_f_n, 1e-9);
}

TEST(MotionPathsCsv, PenetrationOnlyIsDifferentiated) {
  const auto a =
      check(csv("t,x_mm,F_kN", 512.0, 2.0,
                [](double t) {
                  return number(t) + "," + number(x_at(t) * 1e3) + "," + number(force_at(t) * 1e-3);
                }),
            "input:\n  columns:\n    time: {name: t}\n"
            "    penetration: {name: x_mm, scale: 1.0e-3}\n"
            "    force: {name: F_kN, scale: 1000}\n",
            0.1, "grindid_path_pen");
  EXPECT_EQ(a.records, 1024u);
  EXPECT_LT(a.worst_x_m, 1e-14);  // as read, to the CSV's 12 digits
  EXPECT_LT(a.worst_v_mps, kVelocityTolerance);
}

TEST(MotionPathsCsv, DisplacementOnlyIsDifferentiated) {
  const auto a =
      check(csv("t,depth_um,F_N", 512.0, 2.0,
                [](double t) {
                  return number(t) + "," + number(x_at(t) * 1e6) + "," + number(force_at(t));
                }),
            "input:\n  columns:\n    time: {name: t}\n"
            "    displacement: {name: depth_um, scale: 1.0e-6}\n"
            "    force: {name: F_N}\n",
            0.1, "grindid_path_disp");
  EXPECT_EQ(a.records, 1024u);
  EXPECT_LT(a.worst_x_m, kPositionTolerance);
  EXPECT_LT(a.worst_v_mps, kVelocityTolerance);
}

// The rig: accelerometer in g, a slow gauge in um that is 20 ms late, force as a 3-axis
// dynamometer in the tool frame (normal (0, 0.6, 0.8)) 1 ms late.
std::string rig_row(double t) {
  const double fn = force_at(t - 1e-3);
  // Components whose projection on the normal is fn, plus a tangential 12 N the normal drops.
  const double fx = 5.0, fy = 0.6 * fn - 0.8 * 12.0, fz = 0.8 * fn + 0.6 * 12.0;
  return number(t) + "," + number(a_at(t) / kG) + "," + number(gauge_at(t - 20e-3) * 1e6) + "," +
         number(fx) + "," + number(fy) + "," + number(fz);
}
const char* kRigYaml =
    "input:\n  columns:\n    time: {name: t}\n"
    "    acceleration: {name: a_g, scale: 9.80665}\n"
    "    displacement: {name: depth_um, scale: 1.0e-6, delay_s: 0.02}\n"
    "    force_x: {name: Fx, delay_s: 0.001}\n"
    "    force_y: {name: Fy, delay_s: 0.001}\n"
    "    force_z: {name: Fz, delay_s: 0.001}\n"
    "  normal: [0, 0.6, 0.8]\n";

TEST(MotionPathsCsv, AccelerationAndDisplacementAreFused) {
  const auto a = check(csv("t,a_g,depth_um,Fx,Fy,Fz", 512.0, 10.0, rig_row), kRigYaml, 3.0,
                       "grindid_path_fusion");
  EXPECT_EQ(a.records, 5120u);
  EXPECT_LT(a.worst_x_m, kPositionTolerance);
  EXPECT_LT(a.worst_v_mps, kVelocityTolerance);
  EXPECT_LT(a.worst_f_n, 1e-3);
}

TEST(MotionPathsCsv, FusedAndDecimatedFromAFasterCell) {
  const auto a =
      check(csv("t,a_g,depth_um,Fx,Fy,Fz", 4096.0, 8.0, rig_row),
            std::string(kRigYaml) + "  output_rate_hz: 512\n", 3.0, "grindid_path_fusion_4k");
  EXPECT_EQ(a.records, 4096u);
  EXPECT_LT(a.worst_x_m, kPositionTolerance);
  EXPECT_LT(a.worst_v_mps, kVelocityTolerance);
  EXPECT_LT(a.worst_f_n, 2e-3);
}

TEST(MotionPathsCsv, AccelerationVectorWithNominalDepth) {
  // A DC-coupled 3-axis accelerometer on the tool, normal (0, 0.6, 0.8), gravity along its z:
  // 0.8 g of it along the normal, which the fusion's high band must not integrate.
  const auto a = check(csv("t,ax,ay,az,F_N", 512.0, 10.0,
                           [](double t) {
                             return number(t) + ",0.01," + number(0.6 * a_at(t)) + "," +
                                    number(0.8 * a_at(t) + kG) + "," + number(force_at(t));
                           }),
                       "input:\n  columns:\n    time: {name: t}\n"
                       "    acceleration_x: {name: ax}\n"
                       "    acceleration_y: {name: ay}\n"
                       "    acceleration_z: {name: az}\n"
                       "    force: {name: F_N}\n"
                       "  normal: [0, 0.6, 0.8]\n"
                       "  nominal_depth_m: 1.0e-3\n",
                       3.0, "grindid_path_nominal");
  EXPECT_EQ(a.records, 5120u);
  EXPECT_LT(a.worst_x_m, kPositionTolerance);
  EXPECT_LT(a.worst_v_mps, kVelocityTolerance);
}

TEST(MotionPathsCsv, NonFiniteRawValuesAreCountedSkips) {
  std::string text = csv("t,a_g,depth_um,F_N", 512.0, 1.0, [](double t) {
    return number(t) + "," + number(a_at(t) / kG) + "," + number(gauge_at(t) * 1e6) + "," +
           number(force_at(t));
  });
  text += "1.0,nan,1000,30\n1.001,0,inf,30\n1.002,0,1000,-nan\n1.003,0,1000,30\n";
  test::TempFile file("grindid_path_nan", text);
  std::vector<std::string> reported;
  const auto records = read_contact_csv(
      file.path(),
      parse("input:\n  columns:\n    time: {name: t}\n"
            "    acceleration: {name: a_g, scale: 9.80665}\n"
            "    displacement: {name: depth_um, scale: 1.0e-6}\n    force: {name: F_N}\n"),
      [&](const std::string& reason) { reported.push_back(reason); });
  EXPECT_EQ(records.size(), 513u);
  ASSERT_EQ(reported.size(), 3u);
  EXPECT_EQ(reported[0], file.path() + ":514: column 'a_g': non-finite value 'nan'");
  EXPECT_EQ(reported[1], file.path() + ":515: column 'depth_um': non-finite value 'inf'");
  EXPECT_EQ(reported[2], file.path() + ":516: column 'F_N': non-finite value '-nan'");
  for (const auto& r : records) {
    ASSERT_TRUE(std::isfinite(r.penetration_m) && std::isfinite(r.velocity_mps) &&
                std::isfinite(r.force_n))
        << r.line;
  }
}

TEST(MotionPathsCsv, CrossoverTooHighForTheRateNamesFileLineAndKey) {
  test::TempFile file("grindid_path_crossover",
                      csv("t,a,d,F", 100.0, 1.0, [](double t) { return number(t) + ",0,0,0"; }));
  try {
    read_contact_csv(file.path(), parse("input:\n  columns:\n    time: {name: t}\n"
                                        "    acceleration: {name: a}\n"
                                        "    displacement: {name: d}\n    force: {name: F}\n"
                                        "  crossover_hz: 20\n"));
    FAIL() << "accepted";
  } catch (const CsvError& e) {
    // The rate is known once 32 rows were read: the error is at the 32nd data row.
    EXPECT_EQ(std::string(e.what()).rfind(file.path() + ":33: crossover_hz: must be > 0 and "
                                                        "below a tenth of the rate",
                                          0),
              0u)
        << e.what();
  }
}

TEST(MotionPathsCsv, OneRowIsTooFewToMeasureTheRateOfAFusedFile) {
  test::TempFile file("grindid_path_one_row", "t,a,d,F\n0,0,0.001,0\n");
  try {
    read_contact_csv(file.path(), parse("input:\n  columns:\n    time: {name: t}\n"
                                        "    acceleration: {name: a}\n"
                                        "    displacement: {name: d}\n    force: {name: F}\n"));
    FAIL() << "accepted";
  } catch (const CsvError& e) {
    EXPECT_EQ(std::string(e.what()),
              file.path() +
                  ":2: the acceleration + displacement fusion motion path needs at "
                  "least 2 samples to measure the input rate");
  }
}

}  // namespace
}  // namespace grindid::io
