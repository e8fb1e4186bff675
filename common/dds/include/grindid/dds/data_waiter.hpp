// Blocks a thread until one of several readers has data (a WaitSet on their StatusConditions),
// so a service processes samples on its own thread and may block there (e.g. KEEP_ALL writes).
#pragma once

#include <chrono>
#include <fastdds/dds/core/condition/GuardCondition.hpp>
#include <fastdds/dds/core/condition/WaitSet.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>

namespace grindid::dds {

class DataWaiter {
 public:
  DataWaiter();
  ~DataWaiter();
  DataWaiter(const DataWaiter&) = delete;
  DataWaiter& operator=(const DataWaiter&) = delete;

  // Wakes wait() when reader has unread data. The reader must outlive the waiter.
  void watch(eprosima::fastdds::dds::DataReader* reader);
  // True when some watched reader has data or wake() was called; false on timeout.
  bool wait(std::chrono::milliseconds timeout);
  // Wakes a wait() from another thread (e.g. a stop request); cleared by the next wait().
  void wake();

 private:
  eprosima::fastdds::dds::WaitSet wait_set_;
  eprosima::fastdds::dds::GuardCondition guard_;
};

}  // namespace grindid::dds
