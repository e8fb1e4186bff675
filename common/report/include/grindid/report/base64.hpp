// Base64 (RFC 4648, with padding) for embedding PNGs in the HTML page as data URIs.
#pragma once

#include <string>
#include <string_view>

namespace grindid::report {

std::string base64_encode(std::string_view bytes);

}  // namespace grindid::report
