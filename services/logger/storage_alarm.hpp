// The logger's alarm for a failing store (disk full, I/O error): a few log lines per period for
// the failed writes and the dropped rows, which repeat on every retry and every row, and always
// the line that ends the alarm.
#pragma once

#include <chrono>

#include "grindid/app/rate_limited_log.hpp"
#include "grindid/store/record_writer.hpp"

namespace grindid::logger {

class StorageAlarm {
 public:
  explicit StorageAlarm(std::chrono::milliseconds period = std::chrono::seconds(5), int burst = 2);

  // The RecordWriter's StorageFaultSink.
  void on_fault(const store::StorageFault& fault);

 private:
  app::RateLimitedLog log_;
};

}  // namespace grindid::logger
