// Writes estimates as CSV, one row per estimator per sample:
// estimator_id,seq,time_s,power_w,in_contact,stiffness,damping,exponent,stiffness_sd,damping_sd,
// exponent_sd,predicted_force_n,innovation_n,nis,flags   (flags: EstimateFlag bits, decimal)
#pragma once

#include <cstdint>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "grindid/estimation/estimator.hpp"

namespace grindid::io {

struct EstimateRow {
  std::string_view estimator_id;
  std::uint64_t seq = 0;
  double time_s = 0.0;
  double power_w = 0.0;  // NaN is written as "nan"
  bool in_contact = false;
  estimation::Estimate estimate;
};

class EstimateCsvWriter {
 public:
  // Creates/truncates path and writes the header. Throws std::runtime_error on failure.
  explicit EstimateCsvWriter(const std::string& path);
  ~EstimateCsvWriter();
  EstimateCsvWriter(const EstimateCsvWriter&) = delete;
  EstimateCsvWriter& operator=(const EstimateCsvWriter&) = delete;

  void write(const EstimateRow& row);
  // Flushes and closes; throws std::runtime_error if anything failed to reach the file.
  void close();
  std::size_t rows_written() const { return rows_; }

  static const std::vector<std::string>& columns();

 private:
  std::string path_;
  std::FILE* file_ = nullptr;
  std::size_t rows_ = 0;
  std::string line_;  // reused between rows to avoid an allocation per row
};

}  // namespace grindid::io
