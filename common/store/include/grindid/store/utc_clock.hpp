// Wall-clock time stamps as stored in the database.
#pragma once

#include <string>

namespace grindid::store {

// "2024-05-01T12:34:56.789Z"
std::string utc_now_iso8601();

// The machine's host name, or "unknown".
std::string host_name();

}  // namespace grindid::store
