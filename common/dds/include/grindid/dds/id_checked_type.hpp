// The generated type support with the ids checked on the wire first. Fast DDS 2.9's generated
// code reads a bounded string into a fixed_string, which cuts a longer one short without a word,
// and the reader's history takes a payload up to the type's maximum size: an id of 65 to 67
// characters from a foreign writer still fits (alignment slack) and would arrive cut to 64, so two
// such ids could name one stream. Every id of grindid's types comes first in its type, so the
// leading string lengths are read from the CDR and a sample with a longer id is refused: not
// delivered, counted and logged (rate-limited). Longer payloads are refused by Fast DDS itself
// ("larger than the history payload size").
#pragma once

#include <fastdds/rtps/common/SerializedPayload.h>

#include <cstddef>
#include <cstdint>

#include "grindid/dds/messages.hpp"

namespace grindid::dds {

// Whether the first `ids` strings of a classic-CDR payload each hold at most max_length
// characters (false too for a payload too short to hold them).
bool leading_ids_fit(const eprosima::fastrtps::rtps::SerializedPayload_t& payload, std::size_t ids,
                     std::size_t max_length);

// Samples refused by leading_ids_fit so far, in this process; logs the refusal.
std::uint64_t refused_for_long_ids();
void count_refused_for_long_ids(const char* type_name);

template <class Generated, std::size_t Ids>
class IdCheckedPubSubType : public Generated {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    if (!leading_ids_fit(*payload, Ids, kMaxIdLength)) {
      count_refused_for_long_ids(this->getName());
      return false;
    }
    return Generated::deserialize(payload, data);
  }
};

}  // namespace grindid::dds
