#include "grindid/io/contact_csv_reader.hpp"

#include <cmath>
#include <filesystem>
#include <limits>

#include "csv_fields.hpp"

namespace grindid::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool ignorable(std::string_view line) {
  const std::string_view t = detail::trim(line);
  return t.empty() || t.front() == '#';
}

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

ContactCsvReader::ContactCsvReader(const std::string& path, const config::InputMapping& mapping,
                                   MalformedRowSink on_skip)
    : path_(path), mapping_(mapping), on_skip_(std::move(on_skip)), in_(path) {
  if (!in_) throw CsvError(path_, 0, "cannot open the input file");
  std::error_code ec;
  const auto size = std::filesystem::file_size(path_, ec);
  file_size_ = ec ? 0 : size;
  read_header();
  if (!velocity_) {
    differentiator_ = std::make_unique<VelocityDifferentiator>(mapping_.velocity_filter_cutoff_hz);
  }
}

bool ContactCsvReader::read_line(std::string& line) {
  if (!std::getline(in_, line)) return false;
  bytes_consumed_ += line.size() + 1;
  ++line_number_;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return true;
}

std::optional<ContactCsvReader::Column> ContactCsvReader::locate(
    const std::optional<config::ColumnSpec>& spec, const char* role,
    const std::vector<std::string>& header, bool required) const {
  if (!spec) return std::nullopt;
  std::optional<Column> found;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] != spec->name) continue;
    if (found) {
      throw CsvError(path_, line_number_,
                     "column '" + spec->name + "' (" + role + ") appears twice in the header");
    }
    found = Column{i, spec->scale, spec->name};
  }
  if (!found && required) {
    throw CsvError(path_, line_number_,
                   "column '" + spec->name + "' (" + role +
                       ") is not in the header (columns: " + join(header) + ")");
  }
  return found;
}

void ContactCsvReader::read_header() {
  std::string line;
  do {
    if (!read_line(line)) throw CsvError(path_, line_number_, "no header row");
  } while (ignorable(line));
  if (line.rfind("\xEF\xBB\xBF", 0) == 0) line.erase(0, 3);  // UTF-8 byte order mark
  std::vector<std::string> header;
  for (const auto field : detail::split_fields(line)) header.emplace_back(field);
  field_count_ = header.size();
  time_ = locate(mapping_.time, "time", header);
  penetration_ = locate(mapping_.penetration, "penetration", header);
  force_ = locate(mapping_.force, "force", header);
  velocity_ = locate(mapping_.velocity, "velocity", header);
  power_ = locate(mapping_.power, "power", header);
  in_contact_ = locate(mapping_.in_contact, "in_contact", header);
  true_stiffness_ = locate(mapping_.true_stiffness, "true_stiffness", header, false);
  true_damping_ = locate(mapping_.true_damping, "true_damping", header, false);
  true_exponent_ = locate(mapping_.true_exponent, "true_exponent", header, false);
}

bool ContactCsvReader::has_truth() const {
  return true_stiffness_.has_value() || true_damping_.has_value() || true_exponent_.has_value();
}

std::string ContactCsvReader::parse_row(const std::string& text, ContactRecord& r) const {
  const auto fields = detail::split_fields(text);
  if (fields.size() != field_count_) {
    return "expected " + std::to_string(field_count_) + " fields, got " +
           std::to_string(fields.size());
  }
  std::string reason;
  const auto value = [&](const std::optional<Column>& column, double fallback) {
    if (!column || !reason.empty()) return fallback;
    double v = 0.0;
    const auto field = fields[column->index];
    switch (detail::parse_number(field, v)) {
      case detail::NumberStatus::kOk:
        return v * column->scale;
      case detail::NumberStatus::kNotANumber:
        reason = "column '" + column->name + "': '" + std::string(field) + "' is not a number";
        break;
      case detail::NumberStatus::kNotFinite:
        reason = "column '" + column->name + "': non-finite value '" + std::string(field) + "'";
        break;
    }
    return fallback;
  };
  r.time_s = value(time_, 0.0);
  r.penetration_m = value(penetration_, 0.0);
  r.force_n = value(force_, 0.0);
  r.velocity_mps = value(velocity_, 0.0);
  r.power_w = value(power_, kNaN);
  r.true_stiffness = value(true_stiffness_, kNaN);
  r.true_damping = value(true_damping_, kNaN);
  r.true_exponent = value(true_exponent_, kNaN);
  const double contact = in_contact_ ? value(in_contact_, 0.0) : 0.0;
  if (!reason.empty()) return reason;
  if (in_contact_) {
    if (contact != 0.0 && contact != 1.0) {
      return "column '" + in_contact_->name + "': expected 0 or 1, got '" +
             std::string(fields[in_contact_->index]) + "'";
    }
    r.in_contact = contact == 1.0;
  } else {
    r.in_contact = r.penetration_m > mapping_.contact_min_penetration_m &&
                   r.force_n > mapping_.contact_min_force_n;
  }
  if (last_time_ && !(r.time_s > *last_time_)) {
    return "time " + std::string(fields[time_->index]) +
           " does not increase (previous accepted row: " +
           std::to_string(*last_time_ / time_->scale) + ")";
  }
  return "";
}

void ContactCsvReader::reject(const std::string& reason) {
  if (mapping_.on_malformed == config::InputMapping::OnMalformed::kFail) {
    throw CsvError(path_, line_number_, reason);
  }
  const std::string where = path_ + ":" + std::to_string(line_number_) + ": " + reason;
  ++rows_skipped_;
  if (skip_reasons_.size() < kMaxStoredReasons) skip_reasons_.push_back(where);
  if (on_skip_) on_skip_(where);
}

std::optional<ContactRecord> ContactCsvReader::read_next_row() {
  std::string line;
  while (read_line(line)) {
    if (ignorable(line)) continue;
    ContactRecord record;
    const std::string reason = parse_row(line, record);
    if (!reason.empty()) {
      reject(reason);
      continue;
    }
    record.seq = next_seq_++;
    record.line = line_number_;
    last_time_ = record.time_s;
    ++rows_read_;
    return record;
  }
  return std::nullopt;
}

std::optional<ContactRecord> ContactCsvReader::next() {
  if (!differentiator_) return read_next_row();
  for (;;) {
    if (const auto velocity = differentiator_->pop()) {
      ContactRecord record = pending_.front();
      pending_.pop_front();
      record.velocity_mps = *velocity;
      return record;
    }
    if (input_done_) return std::nullopt;
    auto row = read_next_row();
    if (!row) {
      input_done_ = true;
      differentiator_->finish();
      continue;
    }
    differentiator_->push(row->time_s, row->penetration_m);
    pending_.push_back(*row);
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
