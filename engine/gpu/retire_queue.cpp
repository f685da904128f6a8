#include "engine/gpu/retire_queue.h"

#include <vector>

namespace spatial::gpu {

void RetireQueue::set_recording_serial(std::uint64_t serial) {
  std::lock_guard lock(mutex_);
  recording_ = serial;
}

std::uint64_t RetireQueue::recording_serial() const {
  std::lock_guard lock(mutex_);
  return recording_;
}

void RetireQueue::retire(std::function<void()> destroy) {
  std::lock_guard lock(mutex_);
  entries_.push_back({recording_, std::move(destroy)});
}

std::size_t RetireQueue::collect(std::uint64_t completed) {
  std::vector<std::function<void()>> ready;
  {
    std::lock_guard lock(mutex_);
    // Serials are non-decreasing along the deque.
    while (!entries_.empty() && entries_.front().serial <= completed) {
      ready.push_back(std::move(entries_.front().destroy));
      entries_.pop_front();
    }
  }
  for (auto& destroy : ready) destroy();
  return ready.size();
}

std::size_t RetireQueue::collect_all() {
  std::deque<Entry> all;
  {
    std::lock_guard lock(mutex_);
    all.swap(entries_);
  }
  for (Entry& e : all) e.destroy();
  return all.size();
}

std::size_t RetireQueue::pending() const {
  std::lock_guard lock(mutex_);
  return entries_.size();
}

}  // namespace spatial::gpu
