// The bounded queue between the logger's two threads: the DDS thread takes from the readers and
// pushes rows, the store thread pops them and writes them into the store. The DDS side never
// waits on the disk; when the store falls behind, the queue fills and the DDS thread stops
// taking (wait_for_room) instead of dropping, so the KEEP_ALL readers hold the rest until the
// store catches up. Nothing pushed is ever dropped, except after abandon() (the store thread
// died: the logger is failing anyway). Not app::BoundedQueue, which queues item by item and
// refuses or blocks a push when full: here a round's rows move in one hand-off (one lock per
// round, not per row) and the room is checked before taking, never after.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <vector>

#include "grindid/store/store_writer.hpp"

namespace grindid::logger {

class RowQueue {
 public:
  using Rows = std::vector<store::StoredRow>;

  // capacity_rows: above this many queued rows wait_for_room() says no. A push is never
  // refused (its rows were taken already), so the queue may hold one round of takes more.
  explicit RowQueue(std::size_t capacity_rows);

  // DDS side: true when there is room to take more, waiting up to `wait` for it.
  bool wait_for_room(std::chrono::milliseconds wait);
  // DDS side: appends rows (and empties `rows`), waking the store thread.
  void push(Rows& rows);
  // DDS side: nothing more will be pushed; pop() hands out what is left, then reports the end.
  void close();

  // Store side: moves every queued row into `out` (cleared first), waiting up to `wait` for
  // some. Returns false once the queue is closed and empty: the store thread is done.
  bool pop(Rows& out, std::chrono::milliseconds wait);
  // Store side: the store thread is gone; from now on pushes are discarded and there is always
  // room, so the DDS thread cannot wait for it forever.
  void abandon();

  std::size_t size() const;
  std::size_t capacity() const { return capacity_; }

 private:
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable rows_arrived_;
  std::condition_variable room_made_;
  Rows rows_;
  bool closed_ = false;
  bool abandoned_ = false;
};

}  // namespace grindid::logger
