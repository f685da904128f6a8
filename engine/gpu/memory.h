#pragma once
// MemoryAllocator: sub-allocation of device memory (Debian 12 has no VMA).
//
// Memory is taken from the driver in blocks (64 MiB by default, or one
// dedicated block for anything larger) per memory type and per kind of
// resource (linear buffers and optimally tiled images never share a block, so
// bufferImageGranularity cannot bite). Host-visible blocks stay mapped. Blocks
// are returned to the driver when their last allocation is freed.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "engine/gpu/offset_allocator.h"
#include "engine/gpu/vk.h"

namespace spatial::gpu {

enum class MemoryUsage : std::uint8_t {
  GpuOnly,   // device-local
  Upload,    // host-visible, coherent; device-local if such memory exists (ReBAR, UMA, lavapipe)
  Readback,  // host-visible, cached if available
};

struct Allocation {
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkDeviceSize offset = 0;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // host pointer at offset, for host-visible memory
  std::uint32_t block = 0;
  [[nodiscard]] explicit operator bool() const { return memory != VK_NULL_HANDLE; }
};

struct MemoryStats {
  std::size_t blocks = 0;
  std::size_t allocations = 0;
  VkDeviceSize block_bytes = 0;
  VkDeviceSize used_bytes = 0;
};

class MemoryAllocator {
 public:
  MemoryAllocator(VkPhysicalDevice physical, VkDevice device, VkDeviceSize block_size = 64ull << 20);
  ~MemoryAllocator();
  MemoryAllocator(const MemoryAllocator&) = delete;
  MemoryAllocator& operator=(const MemoryAllocator&) = delete;

  // Fails (as a value) when no memory type fits or the driver is out of memory.
  Result<Allocation> allocate(const VkMemoryRequirements& requirements, MemoryUsage usage, bool linear,
                              std::string_view what);
  void free(const Allocation& allocation);
  [[nodiscard]] MemoryStats stats() const;

 private:
  struct Block {
    VkDeviceMemory memory = VK_NULL_HANDLE;
    std::uint32_t type = 0;
    bool linear = true;
    bool dedicated = false;
    void* mapped = nullptr;
    std::unique_ptr<OffsetAllocator> ranges;
  };
  Result<std::uint32_t> find_type(std::uint32_t type_bits, MemoryUsage usage) const;
  VkDevice device_;
  VkPhysicalDeviceMemoryProperties properties_{};
  VkDeviceSize block_size_;
  std::vector<Block> blocks_;  // freed blocks leave an empty slot (memory == null) for reuse
};

}  // namespace spatial::gpu
