// Strings in checkpoint files (ids from the wire may hold anything): bytes outside '!'..'~' and
// '%' itself as %XX, so that every string is one word on its line.
#pragma once

#include <string>
#include <string_view>

namespace grindid::checkpoint {

std::string percent_encode(std::string_view bytes);
// False (and `out` unspecified) for a '%' not followed by two hex digits or a byte that should
// have been encoded.
bool percent_decode(std::string_view text, std::string& out);

}  // namespace grindid::checkpoint
