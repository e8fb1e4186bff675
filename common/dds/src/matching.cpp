#include "grindid/dds/matching.hpp"

#include <thread>

namespace grindid::dds {
namespace {

const auto kPollPeriod = std::chrono::milliseconds(20);

template <class CountNow>
bool wait_until_count(CountNow count_now, std::size_t count, std::chrono::milliseconds timeout,
                      const KeepWaiting& keep_waiting) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  while (count_now() < count) {
    if (std::chrono::steady_clock::now() >= deadline) return false;
    if (keep_waiting && !keep_waiting()) return false;
    std::this_thread::sleep_for(kPollPeriod);
  }
  return true;
}

}  // namespace

std::size_t matched_readers(const eprosima::fastdds::dds::DataWriter* writer) {
  eprosima::fastdds::dds::PublicationMatchedStatus status;
  writer->get_publication_matched_status(status);
  return static_cast<std::size_t>(status.current_count);
}

std::size_t matched_writers(const eprosima::fastdds::dds::DataReader* reader) {
  eprosima::fastdds::dds::SubscriptionMatchedStatus status;
  reader->get_subscription_matched_status(status);
  return static_cast<std::size_t>(status.current_count);
}

bool wait_for_matched_readers(const eprosima::fastdds::dds::DataWriter* writer, std::size_t count,
                              std::chrono::milliseconds timeout, const KeepWaiting& keep_waiting) {
  return wait_until_count([writer] { return matched_readers(writer); }, count, timeout,
                          keep_waiting);
}

bool wait_for_matched_writers(const eprosima::fastdds::dds::DataReader* reader, std::size_t count,
                              std::chrono::milliseconds timeout, const KeepWaiting& keep_waiting) {
  return wait_until_count([reader] { return matched_writers(reader); }, count, timeout,
                          keep_waiting);
}

}  // namespace grindid::dds
