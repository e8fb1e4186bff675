// Field splitting and number parsing for the CSV reader.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace grindid::io::detail {

// Splits on ',' and trims blanks around each field.
std::vector<std::string_view> split_fields(std::string_view line);

std::string_view trim(std::string_view text);

enum class NumberStatus { kOk, kNotANumber, kNotFinite };
// Whole-field decimal/scientific number; a leading '+' is accepted.
NumberStatus parse_number(std::string_view text, double& value);

}  // namespace grindid::io::detail
