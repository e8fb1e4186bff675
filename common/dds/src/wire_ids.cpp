#include "grindid/dds/wire_ids.hpp"

#include <stdexcept>

#include "grindid/dds/messages.hpp"

namespace grindid::dds {

void check_wire_id(const std::string& key, const std::string& id) {
  if (id.size() <= kMaxIdLength) return;
  throw std::invalid_argument(key + ": '" + id + "' is " + std::to_string(id.size()) +
                              " characters, longer than the " + std::to_string(kMaxIdLength) +
                              " an id has on the wire");
}

}  // namespace grindid::dds
