#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <system_error>

#include "grindid/checkpoint/checkpoint.hpp"
#include "grindid/checkpoint/percent_encoding.hpp"
#include "grindid/estimation/fnv1a.hpp"

namespace grindid::checkpoint {
namespace {

constexpr std::string_view kMagic = "grindid-estimator-checkpoint";

std::string hex64(std::uint64_t value) {
  static const char* kDigits = "0123456789abcdef";
  std::string out(16, '0');
  for (int i = 15; i >= 0; --i, value >>= 4) out[static_cast<std::size_t>(i)] = kDigits[value & 15];
  return out;
}

// Exact: every double, nan and inf included, reads back to the same bits (from_chars hex).
std::string hex_float(double value) {
  char number[64];
  const auto [end, error] =
      std::to_chars(number, number + sizeof number, value, std::chars_format::hex);
  return std::string(number, error == std::errc() ? end : number);
}

std::uint64_t checksum_of(std::string_view text) {
  estimation::Fnv1a hash;
  hash.add(text);
  return hash.value();
}

// Reads the text line by line, each "key value".
class Lines {
 public:
  explicit Lines(std::string_view text) : text_(text) {}

  std::size_t number() const { return number_; }
  std::size_t offset() const { return offset_; }

  [[noreturn]] void fail(const std::string& why) const {
    throw CheckpointError("line " + std::to_string(number_) + ": " + why);
  }

  // The next line, without its '\n'; a missing final '\n' means the file was cut short.
  std::string_view next() {
    if (offset_ >= text_.size()) {
      ++number_;
      fail("the file ends early (truncated?)");
    }
    const std::size_t end = text_.find('\n', offset_);
    ++number_;
    if (end == std::string_view::npos) fail("the last line has no end (truncated?)");
    const std::string_view line = text_.substr(offset_, end - offset_);
    offset_ = end + 1;
    return line;
  }

  // The value of a "key value" line with this key.
  std::string_view value_of(std::string_view key) {
    const std::string_view line = next();
    if (line.size() <= key.size() || line.substr(0, key.size()) != key || line[key.size()] != ' ') {
      fail("expected '" + std::string(key) + " <value>'");
    }
    return line.substr(key.size() + 1);
  }

  std::uint64_t unsigned_of(std::string_view key, int base = 10) {
    const std::string_view text = value_of(key);
    std::uint64_t value = 0;
    const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value, base);
    if (error != std::errc() || end != text.data() + text.size() || text.empty() ||
        (base == 16 && text.size() != 16)) {
      fail("'" + std::string(key) + "' is not " +
           (base == 16 ? "16 hexadecimal digits" : "an unsigned integer"));
    }
    return value;
  }

  double double_of(std::string_view key) { return parse_hex_float(key, value_of(key)); }

  double parse_hex_float(std::string_view name, std::string_view text) const {
    double value = 0.0;
    const auto [end, error] =
        std::from_chars(text.data(), text.data() + text.size(), value, std::chars_format::hex);
    if (error != std::errc() || end != text.data() + text.size() || text.empty()) {
      fail("the value of '" + std::string(name) + "' is not a hexadecimal float");
    }
    // The C library's "nan" is not the quiet NaN everything else produces: read it as that.
    if (std::isnan(value)) return std::copysign(std::numeric_limits<double>::quiet_NaN(), value);
    return value;
  }

  std::string string_of(std::string_view key) {
    const std::string_view text = value_of(key);
    if (text.size() > 3 * kMaxStringBytes) fail("'" + std::string(key) + "' is too long");
    std::string decoded;
    if (!percent_decode(text, decoded)) {
      fail("'" + std::string(key) + "' is not a percent-encoded string");
    }
    return decoded;
  }

 private:
  std::string_view text_;
  std::size_t offset_ = 0;
  std::size_t number_ = 0;
};

bool valid_name(std::string_view name) {
  if (name.empty() || name.size() > 128) return false;
  for (const char c : name) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == ',' || c == '[' || c == ']' || c == '-';
    if (!ok) return false;
  }
  return true;
}

estimation::EstimatorState::Entry parse_entry(Lines& lines) {
  const std::string_view line = lines.next();
  const std::size_t space = line.find(' ');
  if (space == std::string_view::npos) lines.fail("expected '<name> <value>'");
  const std::string_view name = line.substr(0, space);
  const std::string_view text = line.substr(space + 1);
  if (!valid_name(name)) lines.fail("not a state entry name");
  return {std::string(name), lines.parse_hex_float(name, text)};
}

}  // namespace

std::string format_checkpoint(const Checkpoint& c) {
  std::string out;
  out += std::string(kMagic) + " " + std::to_string(kFormatVersion) + "\n";
  out += "estimator_id " + percent_encode(c.estimator_id) + "\n";
  out += "source_id " + percent_encode(c.stream.source_id) + "\n";
  out += "epoch " + std::to_string(c.stream.epoch) + "\n";
  out += "first_seq " + std::to_string(c.stream.first_seq) + "\n";
  out += "last_seq " + std::to_string(c.stream.last_seq) + "\n";
  out += "last_utc_s " + hex_float(c.stream.last_utc_s) + "\n";
  out += "received " + std::to_string(c.stream.received) + "\n";
  out += "missed " + std::to_string(c.stream.missed) + "\n";
  out += "algorithm " + percent_encode(c.state.algorithm) + "\n";
  out += "config_fingerprint " + hex64(c.state.config_fingerprint) + "\n";
  out += "layout_version " + std::to_string(c.state.layout_version) + "\n";
  out += "entries " + std::to_string(c.state.entries.size()) + "\n";
  for (const auto& entry : c.state.entries) out += entry.name + " " + hex_float(entry.value) + "\n";
  out += "checksum " + hex64(checksum_of(out)) + "\n";
  return out;
}

Checkpoint parse_checkpoint(std::string_view text) {
  Lines lines(text);
  if (text.size() > kMaxFileBytes) {
    throw CheckpointError("larger than " + std::to_string(kMaxFileBytes) + " bytes");
  }
  if (lines.unsigned_of(kMagic) != static_cast<std::uint64_t>(kFormatVersion)) {
    lines.fail("format version not supported (this build reads " + std::to_string(kFormatVersion) +
               ")");
  }
  Checkpoint c;
  c.estimator_id = lines.string_of("estimator_id");
  c.stream.source_id = lines.string_of("source_id");
  c.stream.epoch = lines.unsigned_of("epoch");
  c.stream.first_seq = lines.unsigned_of("first_seq");
  c.stream.last_seq = lines.unsigned_of("last_seq");
  c.stream.last_utc_s = lines.double_of("last_utc_s");
  c.stream.received = lines.unsigned_of("received");
  c.stream.missed = lines.unsigned_of("missed");
  c.state.algorithm = lines.string_of("algorithm");
  c.state.config_fingerprint = lines.unsigned_of("config_fingerprint", 16);
  const std::uint64_t layout = lines.unsigned_of("layout_version");
  if (layout > UINT32_MAX) lines.fail("layout_version out of range");
  c.state.layout_version = static_cast<std::uint32_t>(layout);
  const std::uint64_t entries = lines.unsigned_of("entries");
  if (entries > kMaxEntries) {
    lines.fail("more than " + std::to_string(kMaxEntries) + " entries");
  }
  c.state.entries.reserve(entries);
  for (std::uint64_t i = 0; i < entries; ++i) c.state.entries.push_back(parse_entry(lines));
  const std::size_t checked = lines.offset();
  const std::uint64_t checksum = lines.unsigned_of("checksum", 16);
  if (checksum != checksum_of(text.substr(0, checked))) {
    lines.fail("checksum does not match the contents (damaged file)");
  }
  if (lines.offset() != text.size()) lines.fail("unexpected data after the checksum");
  return c;
}

}  // namespace grindid::checkpoint
