#include "grindid/io/epoch_column.hpp"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <stdexcept>

#include "csv_fields.hpp"
#include "grindid/io/csv_error.hpp"

namespace grindid::io {
namespace {

constexpr std::uint64_t kMaxEpoch = (std::uint64_t{1} << 63) - 1;  // SQLite's INTEGER

std::optional<std::uint64_t> parse_epoch(std::string_view field) {
  std::uint64_t value = 0;
  const char* end = field.data() + field.size();
  const auto result = std::from_chars(field.data(), end, value);
  if (result.ec != std::errc() || result.ptr != end || value == 0 || value > kMaxEpoch) {
    return std::nullopt;
  }
  return value;
}

}  // namespace

std::optional<std::uint64_t> read_epoch_column(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot be read to choose its stream epoch");
  std::string line;
  std::size_t line_number = 0;
  std::optional<std::size_t> column;
  std::optional<std::uint64_t> epoch;
  while (std::getline(in, line)) {
    ++line_number;
    if (detail::ignorable(line)) continue;
    const auto fields = detail::split_fields(detail::without_byte_order_mark(line));
    if (!column) {
      const auto at = std::find(fields.begin(), fields.end(), kEpochColumn);
      if (at == fields.end()) return std::nullopt;
      column = static_cast<std::size_t>(at - fields.begin());
      continue;
    }
    if (*column >= fields.size()) continue;
    const auto field = fields[*column];
    const auto value = parse_epoch(field);
    if (!value) {
      throw CsvError(path, line_number,
                     "epoch '" + std::string(field) + "' is not an integer in 1..2^63-1");
    }
    if (epoch && *value != *epoch) {
      throw CsvError(path, line_number,
                     "epoch " + std::to_string(*value) + " differs from the first row's " +
                         std::to_string(*epoch) + ": a replay is one stream");
    }
    epoch = value;
  }
  if (in.bad()) throw std::runtime_error(path + ": read failed while choosing its stream epoch");
  return epoch;
}

}  // namespace grindid::io
