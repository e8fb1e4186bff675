#include "grindid/io/contact_line_decoder.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "csv_fields.hpp"

namespace grindid::io {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

ContactLineDecoder::ContactLineDecoder(const config::InputMapping& mapping, std::string source_name,
                                       MalformedRowSink on_skip)
    : mapping_(mapping),
      source_(std::move(source_name)),
      on_skip_(std::move(on_skip)),
      preprocessor_(config::preprocess_config(mapping)) {}

ContactLineDecoder::~ContactLineDecoder() = default;
ContactLineDecoder::ContactLineDecoder(ContactLineDecoder&&) noexcept = default;
ContactLineDecoder& ContactLineDecoder::operator=(ContactLineDecoder&&) noexcept = default;

std::optional<ContactLineDecoder::Column> ContactLineDecoder::locate(
    const std::optional<config::ColumnSpec>& spec, const char* role,
    const std::vector<std::string>& header, bool required) const {
  if (!spec) return std::nullopt;
  std::optional<Column> found;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (header[i] != spec->name) continue;
    if (found) {
      throw CsvError(source_, line_number_,
                     "column '" + spec->name + "' (" + role + ") appears twice in the header");
    }
    found = Column{i, spec->scale, spec->name};
  }
  if (!found && required) {
    throw CsvError(source_, line_number_,
                   "column '" + spec->name + "' (" + role +
                       ") is not in the header (columns: " + join(header) + ")");
  }
  return found;
}

std::optional<ContactLineDecoder::Projected> ContactLineDecoder::locate_vector(
    const std::optional<config::ColumnSpec>& scalar, const char* role,
    const std::vector<std::string>& header) const {
  const std::string base(role);
  if (scalar) return Projected{{*locate(scalar, role, header)}, {1.0}};
  const bool force = base == "force";
  const std::optional<config::ColumnSpec>* components[3] = {
      force ? &mapping_.force_x : &mapping_.acceleration_x,
      force ? &mapping_.force_y : &mapping_.acceleration_y,
      force ? &mapping_.force_z : &mapping_.acceleration_z};
  Projected p;
  const char* suffix[3] = {"_x", "_y", "_z"};
  for (int axis = 0; axis < 3; ++axis) {
    if (!*components[axis]) continue;
    const std::string name = base + suffix[axis];
    p.columns.push_back(*locate(*components[axis], name.c_str(), header));
    p.weights.push_back(mapping_.normal[static_cast<std::size_t>(axis)]);
  }
  if (p.columns.empty()) return std::nullopt;
  return p;
}

void ContactLineDecoder::read_header(std::string_view text) {
  std::vector<std::string> header;
  for (const auto field : detail::split_fields(detail::without_byte_order_mark(text))) {
    header.emplace_back(field);
  }
  field_count_ = header.size();
  time_ = locate(mapping_.time, "time", header);
  penetration_ = locate(mapping_.penetration, "penetration", header);
  velocity_ = locate(mapping_.velocity, "velocity", header);
  displacement_ = locate(mapping_.displacement, "displacement", header);
  force_ = locate_vector(mapping_.force, "force", header);
  acceleration_ = locate_vector(mapping_.acceleration, "acceleration", header);
  power_ = locate(mapping_.power, "power", header);
  in_contact_ = locate(mapping_.in_contact, "in_contact", header);
  true_stiffness_ = locate(mapping_.true_stiffness, "true_stiffness", header, false);
  true_damping_ = locate(mapping_.true_damping, "true_damping", header, false);
  true_exponent_ = locate(mapping_.true_exponent, "true_exponent", header, false);
  header_seen_ = true;
}

bool ContactLineDecoder::velocity_differentiated() const {
  return !velocity_.has_value() && preprocessor_.motion_path() != preprocess::MotionPath::kNone;
}

bool ContactLineDecoder::has_truth() const {
  return true_stiffness_.has_value() || true_damping_.has_value() || true_exponent_.has_value();
}

std::string ContactLineDecoder::parse_row(std::string_view text, preprocess::RawSample& s,
                                          Passenger& passenger) const {
  const auto fields = detail::split_fields(text);
  if (fields.size() != field_count_) {
    return "expected " + std::to_string(field_count_) + " fields, got " +
           std::to_string(fields.size());
  }
  std::string reason;
  const auto read = [&](const Column& column) {
    if (!reason.empty()) return 0.0;
    double v = 0.0;
    const auto field = fields[column.index];
    switch (detail::parse_number(field, v)) {
      case detail::NumberStatus::kOk:
        // A finite number can still overflow when scaled to SI (1e308 g).
        if (!std::isfinite(v * column.scale)) {
          reason = "column '" + column.name + "': '" + std::string(field) +
                   "' times its scale is not a finite number";
          break;
        }
        return v * column.scale;
      case detail::NumberStatus::kNotANumber:
        reason = "column '" + column.name + "': '" + std::string(field) + "' is not a number";
        break;
      case detail::NumberStatus::kNotFinite:
        reason = "column '" + column.name + "': non-finite value '" + std::string(field) + "'";
        break;
    }
    return 0.0;
  };
  const auto value = [&](const std::optional<Column>& column, double fallback) {
    return column ? read(*column) : fallback;
  };
  const auto projected = [&](const std::optional<Projected>& p) {
    if (!p) return kNaN;
    double sum = 0.0;
    for (std::size_t i = 0; i < p->columns.size(); ++i) sum += p->weights[i] * read(p->columns[i]);
    if (reason.empty() && !std::isfinite(sum)) {
      std::string names;
      for (const auto& column : p->columns) names += (names.empty() ? "" : ", ") + column.name;
      reason = "columns " + names + ": their projection on the normal is not a finite number";
    }
    return sum;
  };
  s.time_s = value(time_, 0.0);
  s.penetration_m = value(penetration_, kNaN);
  s.velocity_mps = value(velocity_, kNaN);
  s.displacement_m = value(displacement_, kNaN);
  s.force_n = projected(force_);
  s.acceleration_mps2 = projected(acceleration_);
  passenger.power_w = value(power_, kNaN);
  passenger.true_stiffness = value(true_stiffness_, kNaN);
  passenger.true_damping = value(true_damping_, kNaN);
  passenger.true_exponent = value(true_exponent_, kNaN);
  const double contact = in_contact_ ? value(in_contact_, 0.0) : 0.0;
  if (!reason.empty()) return reason;
  if (in_contact_) {
    if (contact != 0.0 && contact != 1.0) {
      return "column '" + in_contact_->name + "': expected 0 or 1, got '" +
             std::string(fields[in_contact_->index]) + "'";
    }
    s.in_contact = contact == 1.0;
  }
  if (last_time_ && !(s.time_s > *last_time_)) {
    return "time " + std::string(fields[time_->index]) +
           " does not increase (previous accepted row: " +
           std::to_string(*last_time_ / time_->scale) + ")";
  }
  return "";
}

void ContactLineDecoder::reject(const std::string& reason) {
  if (mapping_.on_malformed == config::InputMapping::OnMalformed::kFail) {
    throw CsvError(source_, line_number_, reason);
  }
  const std::string where = source_ + ":" + std::to_string(line_number_) + ": " + reason;
  ++rows_skipped_;
  if (skip_reasons_.size() < kMaxStoredReasons) skip_reasons_.push_back(where);
  if (on_skip_) on_skip_(where);
}

void ContactLineDecoder::push_line(std::string_view line) {
  ++line_number_;
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  if (detail::ignorable(line)) return;
  if (!header_seen_) {
    read_header(line);
    return;
  }
  preprocess::RawSample sample;
  Passenger passenger;
  const std::string reason = parse_row(line, sample, passenger);
  if (!reason.empty()) {
    reject(reason);
    return;
  }
  passenger.line = line_number_;
  last_time_ = sample.time_s;
  ++rows_read_;
  passengers_.push_back(passenger);
  try {
    preprocessor_.push(sample);
  } catch (const std::runtime_error& error) {
    throw CsvError(source_, line_number_, error.what());
  }
  drain();
}

void ContactLineDecoder::finish() {
  if (!header_seen_) throw CsvError(source_, line_number_, "no header row");
  try {
    preprocessor_.finish();
  } catch (const std::runtime_error& error) {
    throw CsvError(source_, line_number_, error.what());
  }
  drain();
}

void ContactLineDecoder::drain() {
  while (const auto s = preprocessor_.pop()) {
    // Passengers of samples the decimation left out are dropped with them.
    while (passenger_base_ < s->index) {
      passengers_.pop_front();
      ++passenger_base_;
    }
    const Passenger& p = passengers_.front();
    ContactRecord r;
    r.seq = next_seq_++;
    r.time_s = s->time_s;
    r.penetration_m = s->penetration_m;
    r.velocity_mps = s->velocity_mps;
    r.force_n = s->force_n;
    r.force_offset_n = s->force_offset_n;
    r.in_contact = s->in_contact;
    r.power_w = p.power_w;
    r.true_stiffness = p.true_stiffness;
    r.true_damping = p.true_damping;
    r.true_exponent = p.true_exponent;
    r.line = p.line;
    ready_.push_back(r);
  }
}

std::optional<ContactRecord> ContactLineDecoder::pop() {
  if (ready_.empty()) return std::nullopt;
  ContactRecord r = ready_.front();
  ready_.pop_front();
  return r;
}

}  // namespace grindid::io
