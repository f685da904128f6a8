#include "engine/gpu/offset_allocator.h"

#include <string>

#include "engine/core/assert.h"

namespace spatial::gpu {

OffsetAllocator::OffsetAllocator(std::uint64_t capacity) : capacity_(capacity) {
  if (capacity > 0) free_.emplace(0, capacity);
}

std::optional<std::uint64_t> OffsetAllocator::allocate(std::uint64_t size, std::uint64_t alignment) {
  SPATIAL_ASSERT(size > 0, "OffsetAllocator::allocate of 0 bytes");
  SPATIAL_ASSERT(alignment > 0 && (alignment & (alignment - 1)) == 0, "OffsetAllocator: alignment is not a power of two");
  for (auto it = free_.begin(); it != free_.end(); ++it) {
    const std::uint64_t start = it->first, length = it->second;
    const std::uint64_t aligned = (start + alignment - 1) & ~(alignment - 1);
    if (aligned + size > start + length) continue;
    free_.erase(it);
    // The alignment padding stays with the allocation (freed with it); the tail stays free.
    const std::uint64_t end = aligned + size;
    if (end < start + length) free_.emplace(end, start + length - end);
    allocations_.emplace(aligned, std::make_pair(start, end - start));
    used_ += end - start;
    return aligned;
  }
  return std::nullopt;
}

void OffsetAllocator::free(std::uint64_t offset) {
  auto it = allocations_.find(offset);
  SPATIAL_ASSERT(it != allocations_.end(), "OffsetAllocator::free of offset " + std::to_string(offset) +
                                               ", which is not an allocation");
  const auto [start, size] = it->second;
  allocations_.erase(it);
  used_ -= size;
  insert_free(start, size);
}

void OffsetAllocator::grow(std::uint64_t new_capacity) {
  SPATIAL_ASSERT(new_capacity >= capacity_, "OffsetAllocator::grow cannot shrink");
  if (new_capacity == capacity_) return;
  const std::uint64_t old = capacity_;
  capacity_ = new_capacity;
  insert_free(old, new_capacity - old);
}

std::uint64_t OffsetAllocator::high_water() const {
  if (allocations_.empty()) return 0;
  // The free range reaching the end (if any) starts at the high-water mark.
  if (!free_.empty()) {
    const auto last = std::prev(free_.end());
    if (last->first + last->second == capacity_) return last->first;
  }
  return capacity_;
}

void OffsetAllocator::insert_free(std::uint64_t offset, std::uint64_t size) {
  auto next = free_.lower_bound(offset);
  if (next != free_.begin()) {
    auto prev = std::prev(next);
    if (prev->first + prev->second == offset) {
      offset = prev->first;
      size += prev->second;
      free_.erase(prev);
    }
  }
  if (next != free_.end() && offset + size == next->first) {
    size += next->second;
    free_.erase(next);
  }
  free_.emplace(offset, size);
}

}  // namespace spatial::gpu
