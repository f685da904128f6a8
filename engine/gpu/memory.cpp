#include "engine/gpu/memory.h"

namespace spatial::gpu {

MemoryAllocator::MemoryAllocator(VkPhysicalDevice physical, VkDevice device, VkDeviceSize block_size)
    : device_(device), block_size_(block_size) {
  vkGetPhysicalDeviceMemoryProperties(physical, &properties_);
}

MemoryAllocator::~MemoryAllocator() {
  for (Block& b : blocks_)
    if (b.memory != VK_NULL_HANDLE) vkFreeMemory(device_, b.memory, nullptr);
}

Result<std::uint32_t> MemoryAllocator::find_type(std::uint32_t bits, MemoryUsage usage) const {
  auto pick = [&](VkMemoryPropertyFlags want) -> int {
    for (std::uint32_t i = 0; i < properties_.memoryTypeCount; ++i)
      if ((bits & (1u << i)) && (properties_.memoryTypes[i].propertyFlags & want) == want) return static_cast<int>(i);
    return -1;
  };
  const VkMemoryPropertyFlags host = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  int type = -1;
  switch (usage) {
    case MemoryUsage::GpuOnly: type = pick(VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT); if (type < 0) type = pick(0); break;
    case MemoryUsage::Upload: type = pick(host | VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT); if (type < 0) type = pick(host); break;
    case MemoryUsage::Readback: type = pick(host | VK_MEMORY_PROPERTY_HOST_CACHED_BIT); if (type < 0) type = pick(host); break;
  }
  if (type < 0) return make_error("no Vulkan memory type fits (type bits " + std::to_string(bits) + ")");
  return static_cast<std::uint32_t>(type);
}

Result<Allocation> MemoryAllocator::allocate(const VkMemoryRequirements& req, MemoryUsage usage, bool linear,
                                             std::string_view what) {
  auto type = find_type(req.memoryTypeBits, usage);
  if (!type) return make_error(std::string(what) + ": " + type.error().message);
  const bool host_visible = (properties_.memoryTypes[*type].propertyFlags & VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT) != 0;
  auto from_block = [&](std::uint32_t index) -> std::optional<Allocation> {
    Block& b = blocks_[index];
    auto offset = b.ranges->allocate(req.size, req.alignment);
    if (!offset) return std::nullopt;
    Allocation a;
    a.memory = b.memory;
    a.offset = *offset;
    a.size = req.size;
    a.block = index;
    if (b.mapped) a.mapped = static_cast<char*>(b.mapped) + *offset;
    return a;
  };
  const bool dedicated = req.size > block_size_ / 2;
  if (!dedicated)
    for (std::uint32_t i = 0; i < blocks_.size(); ++i)
      if (blocks_[i].memory != VK_NULL_HANDLE && !blocks_[i].dedicated && blocks_[i].type == *type &&
          blocks_[i].linear == linear)
        if (auto a = from_block(i)) return *a;
  // A new block.
  VkMemoryAllocateInfo info{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  info.allocationSize = dedicated ? req.size : block_size_;
  info.memoryTypeIndex = *type;
  Block block;
  block.type = *type;
  block.linear = linear;
  block.dedicated = dedicated;
  if (const VkResult r = vkAllocateMemory(device_, &info, nullptr, &block.memory); r != VK_SUCCESS)
    return make_error(std::string(what) + ": vkAllocateMemory of " + std::to_string(info.allocationSize) +
                      " bytes failed: " + result_name(r));
  if (host_visible) SPATIAL_VK_CHECK(vkMapMemory(device_, block.memory, 0, VK_WHOLE_SIZE, 0, &block.mapped));
  block.ranges = std::make_unique<OffsetAllocator>(info.allocationSize);
  std::uint32_t index = 0;
  while (index < blocks_.size() && blocks_[index].memory != VK_NULL_HANDLE) ++index;
  if (index == blocks_.size()) blocks_.emplace_back();
  blocks_[index] = std::move(block);
  auto a = from_block(index);
  SPATIAL_ASSERT(a.has_value(), "a fresh memory block could not hold its first allocation");
  return *a;
}

void MemoryAllocator::free(const Allocation& a) {
  if (!a) return;
  SPATIAL_ASSERT(a.block < blocks_.size() && blocks_[a.block].memory == a.memory, "free of an unknown allocation");
  Block& b = blocks_[a.block];
  b.ranges->free(a.offset);
  if (b.ranges->allocation_count() == 0) {
    vkFreeMemory(device_, b.memory, nullptr);
    b = Block{};
  }
}

MemoryStats MemoryAllocator::stats() const {
  MemoryStats s;
  for (const Block& b : blocks_) {
    if (b.memory == VK_NULL_HANDLE) continue;
    ++s.blocks;
    s.allocations += b.ranges->allocation_count();
    s.block_bytes += b.ranges->capacity();
    s.used_bytes += b.ranges->used();
  }
  return s;
}

}  // namespace spatial::gpu
