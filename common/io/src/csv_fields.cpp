#include "csv_fields.hpp"

#include <charconv>
#include <cmath>

namespace grindid::io::detail {

std::string_view trim(std::string_view text) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\n'; };
  while (!text.empty() && blank(text.front())) text.remove_prefix(1);
  while (!text.empty() && blank(text.back())) text.remove_suffix(1);
  return text;
}

bool ignorable(std::string_view line) {
  const std::string_view t = trim(line);
  return t.empty() || t.front() == '#';
}

std::string_view without_byte_order_mark(std::string_view line) {
  constexpr std::string_view kBom = "\xEF\xBB\xBF";
  return line.substr(0, kBom.size()) == kBom ? line.substr(kBom.size()) : line;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    if (comma == std::string_view::npos) {
      fields.push_back(trim(line.substr(start)));
      return fields;
    }
    fields.push_back(trim(line.substr(start, comma - start)));
    start = comma + 1;
  }
}

NumberStatus parse_number(std::string_view text, double& value) {
  if (!text.empty() && text.front() == '+') text.remove_prefix(1);
  if (text.empty()) return NumberStatus::kNotANumber;
  const char* end = text.data() + text.size();
  const auto result = std::from_chars(text.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end) return NumberStatus::kNotANumber;
  return std::isfinite(value) ? NumberStatus::kOk : NumberStatus::kNotFinite;
}

}  // namespace grindid::io::detail
