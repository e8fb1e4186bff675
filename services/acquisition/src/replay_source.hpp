// Samples read from a recorded contact CSV, with the same column mapping as grindid-offline.
#pragma once

#include <string>

#include "grindid/config/input_mapping.hpp"
#include "grindid/io/contact_csv_reader.hpp"
#include "sample_source.hpp"

namespace grindid::acquisition {

class ReplaySource : public SampleSource {
 public:
  // Throws (from the reader) when the file is missing or lacks a mapped column.
  ReplaySource(const std::string& path, const config::InputMapping& mapping);
  std::optional<SourceSample> next() override;
  std::string kind() const override { return "replay"; }
  std::string default_source_id() const override;
  std::optional<std::uint64_t> total_samples() const override { return std::nullopt; }
  bool has_truth() const override { return false; }
  void report_end() const override;

 private:
  std::string path_;
  io::ContactCsvReader reader_;
};

}  // namespace grindid::acquisition
