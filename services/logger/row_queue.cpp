#include "row_queue.hpp"

#include <iterator>

namespace grindid::logger {

RowQueue::RowQueue(std::size_t capacity_rows) : capacity_(capacity_rows > 0 ? capacity_rows : 1) {}

bool RowQueue::wait_for_room(std::chrono::milliseconds wait) {
  std::unique_lock lock(mutex_);
  return room_made_.wait_for(lock, wait, [&] { return abandoned_ || rows_.size() < capacity_; });
}

void RowQueue::push(Rows& rows) {
  if (rows.empty()) return;
  {
    std::lock_guard lock(mutex_);
    if (!abandoned_) {
      if (rows_.empty()) {
        rows_.swap(rows);
      } else {
        rows_.insert(rows_.end(), std::make_move_iterator(rows.begin()),
                     std::make_move_iterator(rows.end()));
      }
    }
  }
  rows.clear();
  rows_arrived_.notify_one();
}

void RowQueue::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  rows_arrived_.notify_one();
}

bool RowQueue::pop(Rows& out, std::chrono::milliseconds wait) {
  out.clear();
  std::unique_lock lock(mutex_);
  rows_arrived_.wait_for(lock, wait, [&] { return closed_ || !rows_.empty(); });
  if (rows_.empty()) return !closed_;
  out.swap(rows_);
  lock.unlock();
  room_made_.notify_one();
  return true;
}

void RowQueue::abandon() {
  {
    std::lock_guard lock(mutex_);
    abandoned_ = true;
    rows_.clear();
  }
  room_made_.notify_all();
}

std::size_t RowQueue::size() const {
  std::lock_guard lock(mutex_);
  return rows_.size();
}

}  // namespace grindid::logger
