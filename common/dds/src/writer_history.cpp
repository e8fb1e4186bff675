#include "grindid/dds/writer_history.hpp"

#include <algorithm>
#include <cstdint>
#include <limits>

namespace grindid::dds {

WriterQosAdjustment whole_history(std::size_t samples) {
  const auto count = static_cast<std::int32_t>(
      std::min<std::size_t>(samples, std::numeric_limits<std::int32_t>::max()));
  return [count](fdds::DataWriterQos& qos) {
    qos.history().depth = count;
    qos.resource_limits().max_samples = count;
    qos.resource_limits().max_samples_per_instance = count;  // keyless topics: one instance
    qos.resource_limits().allocated_samples = count;
  };
}

}  // namespace grindid::dds
