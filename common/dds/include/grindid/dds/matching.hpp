// Waiting for discovery: so a source does not publish before its readers listen, and a test
// does not judge a stream before it is connected.
#pragma once

#include <chrono>
#include <cstddef>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <functional>

namespace grindid::dds {

// Returns true when keep_waiting should continue; an empty function waits for the timeout.
using KeepWaiting = std::function<bool()>;

std::size_t matched_readers(const eprosima::fastdds::dds::DataWriter* writer);
std::size_t matched_writers(const eprosima::fastdds::dds::DataReader* reader);

// True once the writer matched at least count readers; false on timeout or when keep_waiting
// says stop.
bool wait_for_matched_readers(const eprosima::fastdds::dds::DataWriter* writer, std::size_t count,
                              std::chrono::milliseconds timeout,
                              const KeepWaiting& keep_waiting = {});
bool wait_for_matched_writers(const eprosima::fastdds::dds::DataReader* reader, std::size_t count,
                              std::chrono::milliseconds timeout,
                              const KeepWaiting& keep_waiting = {});

}  // namespace grindid::dds
