// Field splitting and number parsing for the CSV readers.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace grindid::io::detail {

// Splits on ',' and trims blanks around each field.
std::vector<std::string_view> split_fields(std::string_view line);

std::string_view trim(std::string_view text);

// Blank lines and '#' comments, which the reader skips wherever they are.
bool ignorable(std::string_view line);

// The line without a leading UTF-8 byte order mark.
std::string_view without_byte_order_mark(std::string_view line);

enum class NumberStatus { kOk, kNotANumber, kNotFinite };
// Whole-field decimal/scientific number; a leading '+' is accepted.
NumberStatus parse_number(std::string_view text, double& value);

}  // namespace grindid::io::detail
