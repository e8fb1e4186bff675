#include "grindid/dds/typed_writer.hpp"

#include <algorithm>

namespace grindid::dds {
namespace {

// Short enough that a stop requested during the wait is noticed promptly.
constexpr std::chrono::milliseconds kAckWaitSlice{50};

eprosima::fastrtps::Duration_t to_duration(std::chrono::milliseconds timeout) {
  const auto ms = timeout.count();
  return eprosima::fastrtps::Duration_t(static_cast<std::int32_t>(ms / 1000),
                                        static_cast<std::uint32_t>(ms % 1000) * 1000000u);
}

}  // namespace

void throw_write_error(const fdds::DataWriter* writer, const ReturnCode& code) {
  throw DdsError("write on topic '" + writer->get_topic()->get_name() +
                 "' failed with return code " + std::to_string(code()));
}

bool wait_for_acknowledgments_until(fdds::DataWriter* writer, AckDeadline& deadline) {
  for (;;) {
    const auto left = deadline.remaining();
    const auto slice = std::min(left, kAckWaitSlice);
    if (writer->wait_for_acknowledgments(to_duration(slice)) == ReturnCode::RETCODE_OK) {
      return true;
    }
    if (left <= slice) return false;
  }
}

void delete_writer(fdds::Publisher* publisher, fdds::DataWriter* writer) {
  std::size_t removed = 0;
  writer->clear_history(&removed);
  publisher->delete_datawriter(writer);
}

}  // namespace grindid::dds
