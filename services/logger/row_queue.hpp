// The bounded queue between the logger's two threads: the DDS thread takes from the readers and
// pushes rows, the store thread pops them and writes them into the store. The DDS side never
// waits on the disk; when the store falls behind, the queue fills and the DDS thread stops
// taking (wait_for_room) instead of dropping, so the KEEP_ALL readers hold the rest until the
// store catches up. Nothing pushed is ever dropped, except after abandon() (the store thread
// died: the logger is failing anyway). Not app::BoundedQueue, which queues item by item and
// refuses or blocks a push when full: here a round's rows move in one hand-off (one lock per
// round, not per row) and the room is checked before taking, never after.
//
// A round's rows travel as one chunk (its vector, moved, never copied), and the store side
// hands its emptied chunks back for the next rounds: at hundreds of thousands of rows a second
// the rows are neither copied nor reallocated (appending one round to another was 15 % of the
// logger's CPU, most of it page faults of the regrown vector).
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
  using Chunks = std::vector<Rows>;  // rounds of rows, in the order they were pushed

  // capacity_rows: above this many queued rows wait_for_room() says no. A push is never
  // refused (its rows were taken already), so the queue may hold one round of takes more.
  explicit RowQueue(std::size_t capacity_rows);

  // DDS side: true when there is room to take more, waiting up to `wait` for it.
  bool wait_for_room(std::chrono::milliseconds wait);
  // DDS side: queues rows as one chunk, waking the store thread; `rows` comes back empty (with
  // the capacity of a chunk the store side handed back, when there is one).
  void push(Rows& rows);
  // DDS side: nothing more will be pushed; pop() hands out what is left, then reports the end.
  void close();

  // Store side: hands back the chunks of `out` (the previous pop's, written by now) for reuse,
  // then moves every queued chunk into it, waiting up to `wait` for some. Returns false once
  // the queue is closed and empty: the store thread is done.
  bool pop(Chunks& out, std::chrono::milliseconds wait);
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
  // Emptied chunks kept for reuse: two hold a round each way (one filling, one being written).
  static constexpr std::size_t kSpareChunks = 2;

  Chunks chunks_;
  std::size_t queued_rows_ = 0;
  Chunks spare_;
  bool closed_ = false;
  bool abandoned_ = false;
};

}  // namespace grindid::logger
