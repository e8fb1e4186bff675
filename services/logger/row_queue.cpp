#include "row_queue.hpp"

#include <utility>

namespace grindid::logger {

RowQueue::RowQueue(std::size_t capacity_rows) : capacity_(capacity_rows > 0 ? capacity_rows : 1) {}

bool RowQueue::wait_for_room(std::chrono::milliseconds wait) {
  std::unique_lock lock(mutex_);
  return room_made_.wait_for(lock, wait, [&] { return abandoned_ || queued_rows_ < capacity_; });
}

void RowQueue::push(Rows& rows) {
  if (rows.empty()) return;
  {
    std::lock_guard lock(mutex_);
    if (!abandoned_) {
      queued_rows_ += rows.size();
      chunks_.push_back(std::move(rows));
    }
    rows.clear();  // moved from: empty already, unless abandoned
    if (!spare_.empty()) {
      rows.swap(spare_.back());
      spare_.pop_back();
    }
  }
  rows_arrived_.notify_one();
}

void RowQueue::close() {
  {
    std::lock_guard lock(mutex_);
    closed_ = true;
  }
  rows_arrived_.notify_one();
}

bool RowQueue::pop(Chunks& out, std::chrono::milliseconds wait) {
  std::unique_lock lock(mutex_);
  for (auto& chunk : out) {
    if (spare_.size() >= kSpareChunks) break;
    chunk.clear();
    spare_.push_back(std::move(chunk));
  }
  out.clear();
  rows_arrived_.wait_for(lock, wait, [&] { return closed_ || !chunks_.empty(); });
  if (chunks_.empty()) return !closed_;
  out.swap(chunks_);
  queued_rows_ = 0;
  lock.unlock();
  room_made_.notify_one();
  return true;
}

void RowQueue::abandon() {
  {
    std::lock_guard lock(mutex_);
    abandoned_ = true;
    chunks_.clear();
    queued_rows_ = 0;
  }
  room_made_.notify_all();
}

std::size_t RowQueue::size() const {
  std::lock_guard lock(mutex_);
  return queued_rows_;
}

}  // namespace grindid::logger
