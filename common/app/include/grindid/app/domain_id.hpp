// The one rule for DDS domain ids, used by the command line, every config reader and the
// participant factory. Fast DDS derives UDP ports from the id; above 232 they overflow and Fast
// DDS 2.9 calls exit(1) inside create_participant, so ids are checked before it is called.
#pragma once

#include <optional>
#include <string>

namespace grindid::app {

inline constexpr int kMinDomainId = 0;
inline constexpr int kMaxDomainId = 232;

// std::nullopt for a valid id, else why not: "must be within 0..232, got 300".
std::optional<std::string> domain_id_problem(long long domain_id);

}  // namespace grindid::app
