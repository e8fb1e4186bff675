#include "grindid/io/contact_csv_reader.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "grindid/sim/grinding_simulator.hpp"
#include "grindid/sim/simulation_csv.hpp"
#include "io_test_support.hpp"

namespace grindid::io {
namespace {

using config::ColumnSpec;
using config::InputMapping;

InputMapping mm_mapping() {
  InputMapping m;
  m.time = {"t_ms", 1e-3};
  m.penetration = {"x_mm", 1e-3};
  m.velocity = ColumnSpec{"v_mm_s", 1e-3};
  m.force = {"F_kN", 1e3};
  return m;
}

TEST(ContactCsvReader, ReadsTheSimulatorFileExactly) {
  sim::SimulationConfig config;
  config.contact_s = 0.5;
  config.levels.resize(2);
  test::TempFile file("grindid_reader_sim");
  sim::write_simulation_csv(config, file.path());

  ContactCsvReader reader(file.path(), config::simulator_input_mapping());
  EXPECT_TRUE(reader.has_truth());
  EXPECT_FALSE(reader.velocity_differentiated());
  sim::GrindingSimulator simulator(config);
  std::size_t count = 0;
  while (const auto record = reader.next()) {
    const auto s = simulator.next();
    ASSERT_TRUE(s.has_value());
    ASSERT_EQ(record->seq, s->seq);
    ASSERT_EQ(record->line, s->seq + 2);  // header is line 1
    ASSERT_DOUBLE_EQ(record->time_s, s->time_s);
    ASSERT_NEAR(record->penetration_m, s->penetration_m, 1e-9 * std::abs(s->penetration_m));
    ASSERT_NEAR(record->force_n, s->force_n, 1e-9 * std::abs(s->force_n) + 1e-15);
    ASSERT_NEAR(record->velocity_mps, s->velocity_mps, 1e-9 * std::abs(s->velocity_mps) + 1e-15);
    ASSERT_EQ(record->power_w, s->power_w);
    ASSERT_EQ(record->in_contact, s->in_contact);
    ASSERT_EQ(record->true_damping, s->true_damping);
    ++count;
  }
  EXPECT_EQ(count, simulator.total_samples());
  EXPECT_EQ(reader.rows_read(), count);
  EXPECT_EQ(reader.rows_skipped(), 0u);
  EXPECT_EQ(reader.bytes_consumed(), reader.file_size());
}

TEST(ContactCsvReader, AppliesUnitScalesPerColumn) {
  test::TempFile file("grindid_reader_mm",
                      "t_ms,x_mm,v_mm_s,F_kN,extra\n"
                      "0,1.5,20,0.03,abc\n"
                      "2,1.25,-10,0.025,def\n");
  const auto records = read_contact_csv(file.path(), mm_mapping());
  ASSERT_EQ(records.size(), 2u);
  EXPECT_DOUBLE_EQ(records[0].time_s, 0.0);
  EXPECT_DOUBLE_EQ(records[1].time_s, 0.002);
  EXPECT_DOUBLE_EQ(records[0].penetration_m, 1.5e-3);
  EXPECT_DOUBLE_EQ(records[1].velocity_mps, -0.01);
  EXPECT_DOUBLE_EQ(records[0].force_n, 30.0);
  EXPECT_TRUE(std::isnan(records[0].power_w));
  EXPECT_TRUE(std::isnan(records[0].true_stiffness));
}

TEST(ContactCsvReader, DerivesContactWhenNotMapped) {
  test::TempFile file("grindid_reader_contact",
                      "t_ms,x_mm,v_mm_s,F_kN\n"
                      "0,-0.5,0,0.0\n"       // no penetration
                      "1,0.5,0,0.0001\n"     // 0.1 N: below F_min
                      "2,0.5,0,0.02\n"       // contact
                      "3,0.0005,0,0.02\n");  // 0.5 um: below x_min
  const auto records = read_contact_csv(file.path(), mm_mapping());
  ASSERT_EQ(records.size(), 4u);
  EXPECT_FALSE(records[0].in_contact);
  EXPECT_FALSE(records[1].in_contact);
  EXPECT_TRUE(records[2].in_contact);
  EXPECT_FALSE(records[3].in_contact);
}

TEST(ContactCsvReader, IgnoresBlankCommentLinesCarriageReturnsAndBlanks) {
  test::TempFile file("grindid_reader_blank",
                      "# recorded 2024\r\n"
                      " t_ms , x_mm ,v_mm_s,F_kN\r\n"
                      "\r\n"
                      "0, 1 ,2,+0.003\r\n"
                      "# pause\n"
                      "1,1,2,3e-3\r\n");
  ContactCsvReader reader(file.path(), mm_mapping());
  const auto a = reader.next();
  const auto b = reader.next();
  ASSERT_TRUE(a && b);
  EXPECT_FALSE(reader.next().has_value());
  EXPECT_EQ(a->line, 4u);
  EXPECT_EQ(b->line, 6u);
  EXPECT_DOUBLE_EQ(a->force_n, 3.0);
  EXPECT_DOUBLE_EQ(b->force_n, 3.0);
  EXPECT_EQ(reader.rows_skipped(), 0u);
}

TEST(ContactCsvReader, MissingColumnNamesItAndItsRole) {
  test::TempFile file("grindid_reader_header", "t_ms,x_mm,F_kN\n0,1,2\n");
  try {
    ContactCsvReader reader(file.path(), mm_mapping());
    FAIL() << "no error";
  } catch (const CsvError& error) {
    const std::string message = error.what();
    EXPECT_EQ(message.rfind(file.path() + ":1: column 'v_mm_s' (velocity) is not in the header", 0),
              0u)
        << message;
  }
  test::TempFile empty("grindid_reader_empty", "# nothing\n\n");
  EXPECT_THROW(ContactCsvReader(empty.path(), mm_mapping()), CsvError);
  EXPECT_THROW(ContactCsvReader("/nonexistent/file.csv", mm_mapping()), CsvError);
}

TEST(ContactCsvReader, TruthColumnsAreUsedOnlyWhenTheFileHasThem) {
  InputMapping mapping = mm_mapping();
  mapping.true_stiffness = ColumnSpec{"h_true", 1.0};
  test::TempFile recording("grindid_reader_no_truth", "t_ms,x_mm,v_mm_s,F_kN\n0,1,2,0.003\n");
  ContactCsvReader plain(recording.path(), mapping);
  EXPECT_FALSE(plain.has_truth());
  const auto row = plain.next();
  ASSERT_TRUE(row);
  EXPECT_TRUE(std::isnan(row->true_stiffness));

  test::TempFile simulated("grindid_reader_truth",
                           "t_ms,x_mm,v_mm_s,F_kN,h_true\n0,1,2,0.003,16400\n");
  ContactCsvReader with_truth(simulated.path(), mapping);
  EXPECT_TRUE(with_truth.has_truth());
  const auto truth_row = with_truth.next();
  ASSERT_TRUE(truth_row);
  EXPECT_DOUBLE_EQ(truth_row->true_stiffness, 16400.0);
}

constexpr double kTwoPi = 6.283185307179586;
constexpr double kRate = 512.0;

TEST(ContactCsvReader, DifferentiatesPenetrationWhenVelocityIsNotMapped) {
  std::string text = "t,x_mm,F\n";
  const double f = 22.0;
  const double a_mm = 0.3;
  for (int i = 0; i < 1024; ++i) {
    const double t = i / kRate;
    text +=
        std::to_string(t) + "," + std::to_string(1.0 + a_mm * std::sin(kTwoPi * f * t)) + ",20\n";
  }
  test::TempFile file("grindid_velocity_csv", text);
  config::InputMapping m;
  m.time = {"t", 1.0};
  m.penetration = {"x_mm", 1e-3};
  m.force = {"F", 1.0};
  const auto records = read_contact_csv(file.path(), m);
  ASSERT_EQ(records.size(), 1024u);
  const double peak = a_mm * 1e-3 * kTwoPi * f;
  for (std::size_t i = 40; i + 40 < records.size(); ++i) {
    ASSERT_EQ(records[i].seq, i);
    // to_string keeps 6 decimals of x (1 nm) and t (1 us): allow for that rounding.
    EXPECT_NEAR(records[i].velocity_mps, peak * std::cos(kTwoPi * f * records[i].time_s),
                0.01 * peak)
        << i;
  }
}

}  // namespace
}  // namespace grindid::io
