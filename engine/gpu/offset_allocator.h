#pragma once
// OffsetAllocator: first-fit sub-allocation of a linear range (a memory
// block, a buffer's slots) with alignment and coalescing of freed neighbours.
// Pure bookkeeping: no Vulkan, unit-tested on its own.
//
// Contract: free() takes an offset returned by allocate() and not yet freed.
#include <cstdint>
#include <map>
#include <optional>
#include <unordered_map>

namespace spatial::gpu {

class OffsetAllocator {
 public:
  explicit OffsetAllocator(std::uint64_t capacity);

  // The offset of `size` bytes aligned to `alignment` (a power of two), or
  // nothing if no free range is large enough. size 0 is a contract violation.
  [[nodiscard]] std::optional<std::uint64_t> allocate(std::uint64_t size, std::uint64_t alignment = 1);
  void free(std::uint64_t offset);
  // Grows the range at its end (the new space is free and coalesces).
  void grow(std::uint64_t new_capacity);

  [[nodiscard]] std::uint64_t capacity() const { return capacity_; }
  [[nodiscard]] std::uint64_t used() const { return used_; }
  [[nodiscard]] std::size_t allocation_count() const { return allocations_.size(); }
  [[nodiscard]] std::size_t free_range_count() const { return free_.size(); }
  // One past the end of the highest allocation (0 when empty).
  [[nodiscard]] std::uint64_t high_water() const;

 private:
  void insert_free(std::uint64_t offset, std::uint64_t size);
  std::uint64_t capacity_;
  std::uint64_t used_ = 0;
  std::map<std::uint64_t, std::uint64_t> free_;                     // offset -> size
  std::unordered_map<std::uint64_t, std::pair<std::uint64_t, std::uint64_t>> allocations_;  // offset -> (start, size) incl. padding
};

}  // namespace spatial::gpu
