// The one parser of the contact CSV format: turns CSV text lines (header first) into
// preprocessed ContactRecords. ContactCsvReader (files) and the acquisition's live `stream`
// source both use it, so live, replay and grindid-offline give the same numbers.
//
// Format: a header row naming the columns, then one row per sample; fields separated by ',',
// surrounding blanks ignored, no quoting; blank lines and lines starting with '#' are ignored.
// Columns are found by the names of the InputMapping and multiplied by their scale to SI;
// vector roles (force_x/_y/_z, acceleration_x/_y/_z) are projected onto input.normal.
// A row is malformed when its field count differs from the header's, a mapped field is not a
// number or not finite, in_contact is not 0/1, or its time does not increase. Policy kSkip
// drops it (counted, reported to the sink, listed in skip_reasons()); kFail throws CsvError.
// Accepted rows go through preprocess::Preprocessor (tare, fusion, alignment, decimation,
// contact), which holds records back for its look-ahead: pop() returns them in order.
#pragma once

#include <cstddef>
#include <deque>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "grindid/config/input_mapping.hpp"
#include "grindid/io/contact_record.hpp"
#include "grindid/io/csv_error.hpp"
#include "grindid/preprocess/preprocessor.hpp"

namespace grindid::io {

// Receives "SOURCE:LINE: reason" for each skipped row.
using MalformedRowSink = std::function<void(const std::string& reason)>;

class ContactLineDecoder {
 public:
  // source_name names the input in messages ("FILE" or "stdin" or "tcp://host:port").
  ContactLineDecoder(const config::InputMapping& mapping, std::string source_name,
                     MalformedRowSink on_skip = {});
  ~ContactLineDecoder();
  ContactLineDecoder(ContactLineDecoder&&) noexcept;
  ContactLineDecoder& operator=(ContactLineDecoder&&) noexcept;

  // One line without its newline (a trailing '\r' is dropped). Blank lines and '#' comments are
  // ignored; the first other line is the header. Throws CsvError for a bad header (a mapped
  // column missing) and, with on_malformed: fail, for a malformed row ("SOURCE:LINE: reason").
  void push_line(std::string_view line);
  // End of input: releases the records that filters still hold back. Throws CsvError when no
  // header was seen.
  void finish();
  // The next finished record, in order, or nullopt when none is ready yet.
  std::optional<ContactRecord> pop();

  std::size_t rows_read() const { return rows_read_; }  // rows accepted so far
  std::size_t rows_skipped() const { return rows_skipped_; }
  bool header_seen() const { return header_seen_; }
  std::size_t lines_seen() const { return line_number_; }
  // The first kMaxStoredReasons reasons ("SOURCE:LINE: reason"); rows_skipped() counts them all.
  const std::vector<std::string>& skip_reasons() const { return skip_reasons_; }
  static constexpr std::size_t kMaxStoredReasons = 1000;

  // Known once the header was seen.
  bool velocity_differentiated() const;
  bool has_truth() const;
  bool has_power() const { return power_.has_value(); }
  const preprocess::Preprocessor& preprocessor() const { return preprocessor_; }
  const std::string& source_name() const { return source_; }

 private:
  struct Column {
    std::size_t index;
    double scale;
    std::string name;
  };
  // Columns of a vector role and the weights that project them onto the normal.
  struct Projected {
    std::vector<Column> columns;
    std::vector<double> weights;
  };
  // What a record carries besides the preprocessed channels, kept until its turn comes.
  struct Passenger {
    std::size_t line = 0;
    double power_w = 0.0;
    double true_stiffness = 0.0, true_damping = 0.0, true_exponent = 0.0;
  };

  void read_header(std::string_view line);
  // A mapped column that is not in the header is an error, unless it is not required (truth
  // columns: a recording from the plant has none, a simulated one has them).
  std::optional<Column> locate(const std::optional<config::ColumnSpec>& spec, const char* role,
                               const std::vector<std::string>& header, bool required = true) const;
  std::optional<Projected> locate_vector(const std::optional<config::ColumnSpec>& scalar,
                                         const char* role,
                                         const std::vector<std::string>& header) const;
  // Parses one data row; returns the reason it is malformed, or "" when it is fine.
  std::string parse_row(std::string_view text, preprocess::RawSample& sample,
                        Passenger& passenger) const;
  void reject(const std::string& reason);
  void drain();

  config::InputMapping mapping_;
  std::string source_;
  MalformedRowSink on_skip_;
  preprocess::Preprocessor preprocessor_;
  bool header_seen_ = false;
  std::size_t line_number_ = 0;
  std::size_t field_count_ = 0;
  std::optional<Column> time_, penetration_, velocity_, displacement_, power_, in_contact_;
  std::optional<Projected> force_, acceleration_;
  std::optional<Column> true_stiffness_, true_damping_, true_exponent_;
  std::optional<double> last_time_;
  std::size_t rows_read_ = 0;
  std::size_t rows_skipped_ = 0;
  std::vector<std::string> skip_reasons_;

  std::deque<Passenger> passengers_;  // of the accepted rows not yet released
  std::uint64_t passenger_base_ = 0;  // input index of passengers_.front()
  std::deque<ContactRecord> ready_;
  std::uint64_t next_seq_ = 0;
};

}  // namespace grindid::io
