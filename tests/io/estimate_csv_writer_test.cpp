#include "grindid/io/estimate_csv_writer.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <string>

#include "io_test_support.hpp"

namespace grindid::io {
namespace {

TEST(EstimateCsvWriter, HeaderAndRows) {
  test::TempFile file("grindid_estimates");
  {
    EstimateCsvWriter writer(file.path());
    EstimateRow row;
    row.estimator_id = "ukf-1";
    row.seq = 41;
    row.time_s = 0.080078125;
    row.power_w = 1500;
    row.in_contact = true;
    row.estimate.stiffness = 17900.5;
    row.estimate.damping = 257.8;
    row.estimate.exponent = 1.0;
    row.estimate.nis = 0.5;
    row.estimate.flags = estimation::kUpdated | estimation::kCovarianceRepaired;
    writer.write(row);
    row.estimator_id = "rls";
    row.power_w = std::numeric_limits<double>::quiet_NaN();
    writer.write(row);
    EXPECT_EQ(writer.rows_written(), 2u);
    writer.close();
  }
  std::ifstream in(file.path());
  std::string header, first, second, extra;
  std::getline(in, header);
  std::getline(in, first);
  std::getline(in, second);
  EXPECT_FALSE(std::getline(in, extra));
  EXPECT_EQ(header,
            "estimator_id,seq,time_s,power_w,in_contact,stiffness,damping,exponent,stiffness_sd,"
            "damping_sd,exponent_sd,predicted_force_n,innovation_n,nis,flags");
  EXPECT_EQ(first, "ukf-1,41,0.080078125,1500,1,17900.5,257.8,1,0,0,0,0,0,0.5,17");
  EXPECT_EQ(second.rfind("rls,41,0.080078125,nan,1,", 0), 0u) << second;
}

TEST(EstimateCsvWriter, UnwritablePathThrows) {
  EXPECT_THROW(EstimateCsvWriter("/nonexistent/dir/out.csv"), std::runtime_error);
}

}  // namespace
}  // namespace grindid::io
