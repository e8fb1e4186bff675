// The ids a service publishes (source_id, estimator_id, ...) are string<64> on the wire. The
// generated code would cut a longer one short without a word (two long ids could then name one
// stream), so a service refuses it at start-up instead.
#pragma once

#include <string>

namespace grindid::dds {

// Throws std::invalid_argument "KEY: 'ID' is N characters, longer than the 64 an id has on the
// wire" when id does not fit; key names where it was set (e.g. "service.source_id / --source-id").
void check_wire_id(const std::string& key, const std::string& id);

}  // namespace grindid::dds
