#include "storage_alarm.hpp"

#include <spdlog/spdlog.h>

namespace grindid::logger {

StorageAlarm::StorageAlarm(std::chrono::milliseconds period, int burst) : log_(period, burst) {}

void StorageAlarm::on_fault(const store::StorageFault& fault) {
  using Kind = store::StorageFault::Kind;
  switch (fault.kind) {
    case Kind::kWriteFailed:
      log_.log(spdlog::level::err, "store-failed",
               fmt::format("STORAGE FAULT: {}; {} rows kept in memory, retry in {} ms ({} failed "
                           "writes, {} rows dropped so far)",
                           fault.error, fault.backlog_rows, fault.retry_in.count(),
                           fault.failed_writes, fault.dropped_total));
      break;
    case Kind::kRowDropped:
      log_.log(spdlog::level::err, "store-dropped",
               fault.error.empty()
                   ? fmt::format("STORAGE FAULT: backlog full ({} rows), {} row dropped; {} rows "
                                 "dropped so far",
                                 fault.backlog_rows, fault.table, fault.dropped_total)
                   : fmt::format("STORAGE FAULT: rows {}; {} rows dropped in all", fault.error,
                                 fault.dropped_total));
      break;
    case Kind::kRecovered:
      // Always logged: it ends the alarm.
      spdlog::warn(
          "storage recovered after {:.1f} s: backlog committed ({} failed writes, {} rows "
          "dropped in all)",
          static_cast<double>(fault.outage.count()) / 1000.0, fault.failed_writes,
          fault.dropped_total);
      break;
  }
}

}  // namespace grindid::logger
