#include "grindid/app/domain_id.hpp"

namespace grindid::app {

std::optional<std::string> domain_id_problem(long long domain_id) {
  if (domain_id >= kMinDomainId && domain_id <= kMaxDomainId) return std::nullopt;
  return "must be within " + std::to_string(kMinDomainId) + ".." + std::to_string(kMaxDomainId) +
         ", got " + std::to_string(domain_id);
}

}  // namespace grindid::app
