#include "grindid/io/contact_csv_reader.hpp"

#include <filesystem>

namespace grindid::io {

ContactCsvReader::ContactCsvReader(const std::string& path, const config::InputMapping& mapping,
                                   MalformedRowSink on_skip)
    : path_(path), decoder_(mapping, path, std::move(on_skip)), in_(path) {
  if (!in_) throw CsvError(path_, 0, "cannot open the input file");
  std::error_code ec;
  const auto size = std::filesystem::file_size(path_, ec);
  file_size_ = ec ? 0 : size;
  while (!decoder_.header_seen()) {
    if (!feed_line()) throw CsvError(path_, decoder_.lines_seen(), "no header row");
  }
}

bool ContactCsvReader::feed_line() {
  if (input_done_ || !std::getline(in_, line_)) {
    input_done_ = true;
    return false;
  }
  bytes_consumed_ += line_.size() + 1;
  decoder_.push_line(line_);
  return true;
}

std::optional<ContactRecord> ContactCsvReader::next() {
  for (;;) {
    if (auto record = decoder_.pop()) return record;
    if (input_done_) return std::nullopt;
    if (!feed_line()) decoder_.finish();
  }
}

std::vector<ContactRecord> read_contact_csv(const std::string& path,
                                            const config::InputMapping& mapping,
                                            MalformedRowSink on_skip) {
  ContactCsvReader reader(path, mapping, std::move(on_skip));
  std::vector<ContactRecord> records;
  while (auto record = reader.next()) records.push_back(*record);
  return records;
}

}  // namespace grindid::io
