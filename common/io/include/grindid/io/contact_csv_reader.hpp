// Streaming reader of contact CSV files (the simulator's, a replayed recording, ...).
// Format: a header row naming the columns, then one row per sample; fields separated by ',',
// surrounding blanks ignored, no quoting; blank lines and lines starting with '#' are ignored.
// Columns are found by the names of the InputMapping and multiplied by their scale to SI.
// A row is malformed when its field count differs from the header's, a mapped field is not a
// number or not finite, in_contact is not 0/1, or its time does not increase. Policy kSkip
// drops it (counted, reported to the sink, listed in skip_reasons()); kFail throws CsvError.
// Without a velocity column, velocity comes from VelocityDifferentiator (see there why), which
// delays the records by a few samples; without in_contact, contact is x > x_min && F > F_min.
#pragma once

#include <cstdint>
#include <deque>
#include <fstream>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "grindid/config/input_mapping.hpp"
#include "grindid/io/contact_record.hpp"
#include "grindid/io/csv_error.hpp"
#include "grindid/io/velocity_differentiator.hpp"

namespace grindid::io {

// Receives "FILE:LINE: reason" for each skipped row.
using MalformedRowSink = std::function<void(const std::string& reason)>;

class ContactCsvReader {
 public:
  // Throws CsvError when the file cannot be opened, has no header, or lacks a mapped column.
  ContactCsvReader(const std::string& path, const config::InputMapping& mapping,
                   MalformedRowSink on_skip = {});

  // The next record, or nullopt at the end. Throws CsvError on a malformed row under kFail.
  std::optional<ContactRecord> next();

  std::size_t rows_read() const { return rows_read_; }  // rows accepted so far
  std::size_t rows_skipped() const { return rows_skipped_; }
  // The first kMaxStoredReasons reasons ("FILE:LINE: reason"); rows_skipped() counts them all.
  const std::vector<std::string>& skip_reasons() const { return skip_reasons_; }
  static constexpr std::size_t kMaxStoredReasons = 1000;

  bool velocity_differentiated() const { return !velocity_.has_value(); }
  bool has_truth() const;
  bool has_power() const { return power_.has_value(); }
  // For progress reports.
  std::uint64_t bytes_consumed() const { return bytes_consumed_; }
  std::uint64_t file_size() const { return file_size_; }
  const std::string& path() const { return path_; }

 private:
  struct Column {
    std::size_t index;
    double scale;
    std::string name;
  };

  bool read_line(std::string& line);
  void read_header();
  // A mapped column that is not in the header is an error, unless it is not required (truth
  // columns: a recording from the plant has none, a simulated one has them).
  std::optional<Column> locate(const std::optional<config::ColumnSpec>& spec, const char* role,
                               const std::vector<std::string>& header, bool required = true) const;
  // Parses one data row; returns the reason it is malformed, or "" when it is fine.
  std::string parse_row(const std::string& text, ContactRecord& record) const;
  void reject(const std::string& reason);
  std::optional<ContactRecord> read_next_row();

  std::string path_;
  config::InputMapping mapping_;
  MalformedRowSink on_skip_;
  std::ifstream in_;
  std::uint64_t file_size_ = 0;
  std::uint64_t bytes_consumed_ = 0;
  std::size_t line_number_ = 0;
  std::size_t field_count_ = 0;
  std::optional<Column> time_, penetration_, force_, velocity_, power_, in_contact_;
  std::optional<Column> true_stiffness_, true_damping_, true_exponent_;
  std::optional<double> last_time_;
  std::size_t rows_read_ = 0;
  std::size_t rows_skipped_ = 0;
  std::vector<std::string> skip_reasons_;

  // Records waiting for their differentiated velocity.
  std::unique_ptr<VelocityDifferentiator> differentiator_;
  std::deque<ContactRecord> pending_;
  bool input_done_ = false;
  std::uint64_t next_seq_ = 0;
};

// Reads a whole file (convenience for tests and small files).
std::vector<ContactRecord> read_contact_csv(const std::string& path,
                                            const config::InputMapping& mapping,
                                            MalformedRowSink on_skip = {});

}  // namespace grindid::io
