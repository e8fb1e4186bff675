// Streaming reader of contact CSV files (the simulator's, a replayed recording, ...): the file
// side of ContactLineDecoder, which parses and preprocesses the lines (format and rules there).
#pragma once

#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "grindid/config/input_mapping.hpp"
#include "grindid/io/contact_line_decoder.hpp"
#include "grindid/io/contact_record.hpp"
#include "grindid/io/csv_error.hpp"

namespace grindid::io {

class ContactCsvReader {
 public:
  // Throws CsvError when the file cannot be opened, has no header, or lacks a mapped column.
  ContactCsvReader(const std::string& path, const config::InputMapping& mapping,
                   MalformedRowSink on_skip = {});

  // The next record, or nullopt at the end. Throws CsvError on a malformed row under kFail.
  std::optional<ContactRecord> next();

  std::size_t rows_read() const { return decoder_.rows_read(); }  // rows accepted so far
  std::size_t rows_skipped() const { return decoder_.rows_skipped(); }
  // The first kMaxStoredReasons reasons ("FILE:LINE: reason"); rows_skipped() counts them all.
  const std::vector<std::string>& skip_reasons() const { return decoder_.skip_reasons(); }
  static constexpr std::size_t kMaxStoredReasons = ContactLineDecoder::kMaxStoredReasons;

  bool velocity_differentiated() const { return decoder_.velocity_differentiated(); }
  bool has_truth() const { return decoder_.has_truth(); }
  bool has_power() const { return decoder_.has_power(); }
  const ContactLineDecoder& decoder() const { return decoder_; }
  // For progress reports.
  std::uint64_t bytes_consumed() const { return bytes_consumed_; }
  std::uint64_t file_size() const { return file_size_; }
  const std::string& path() const { return path_; }

 private:
  // Feeds the next line to the decoder; false at the end of the file.
  bool feed_line();

  std::string path_;
  ContactLineDecoder decoder_;
  std::ifstream in_;
  std::string line_;
  std::uint64_t file_size_ = 0;
  std::uint64_t bytes_consumed_ = 0;
  bool input_done_ = false;
};

// Reads a whole file (convenience for tests and small files).
std::vector<ContactRecord> read_contact_csv(const std::string& path,
                                            const config::InputMapping& mapping,
                                            MalformedRowSink on_skip = {});

}  // namespace grindid::io
