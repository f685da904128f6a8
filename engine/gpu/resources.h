#pragma once
// Move-only owners of Vulkan objects. Their destruction is deferred: the
// destructor hands the destroy call to the device's RetireQueue, which runs it
// once the GPU has finished the submission that was being recorded (so a
// buffer replaced mid-frame lives until that frame is done).
//
// Contract: the Device outlives every owner made from it.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "engine/gpu/device.h"

namespace spatial::gpu {

class Buffer {
 public:
  Buffer() = default;
  static Result<Buffer> create(Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memory,
                               const std::string& name);
  Buffer(Buffer&& other) noexcept { *this = std::move(other); }
  Buffer& operator=(Buffer&& other) noexcept;
  ~Buffer() { reset(); }
  void reset();

  [[nodiscard]] VkBuffer handle() const { return buffer_; }
  [[nodiscard]] VkDeviceSize size() const { return size_; }
  // Host pointer (host-visible memory only, else null).
  [[nodiscard]] void* mapped() const { return allocation_.mapped; }
  [[nodiscard]] explicit operator bool() const { return buffer_ != VK_NULL_HANDLE; }
  [[nodiscard]] const std::string& name() const { return name_; }

 private:
  Device* device_ = nullptr;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  Allocation allocation_;
  VkDeviceSize size_ = 0;
  std::string name_;
};

struct ImageDesc {
  std::uint32_t width = 1, height = 1, layers = 1;
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  VkImageUsageFlags usage = 0;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  std::string name;
};

class Image {
 public:
  Image() = default;
  static Result<Image> create(Device& device, const ImageDesc& desc);
  Image(Image&& other) noexcept { *this = std::move(other); }
  Image& operator=(Image&& other) noexcept;
  ~Image() { reset(); }
  void reset();

  [[nodiscard]] VkImage handle() const { return image_; }
  // A 2D-array view of every layer, and a 2D view of each layer.
  [[nodiscard]] VkImageView view() const { return view_; }
  [[nodiscard]] VkImageView layer_view(std::uint32_t layer) const { return layer_views_.at(layer); }
  [[nodiscard]] const ImageDesc& desc() const { return desc_; }
  [[nodiscard]] VkImageAspectFlags aspect() const;
  [[nodiscard]] explicit operator bool() const { return image_ != VK_NULL_HANDLE; }

 private:
  Device* device_ = nullptr;
  VkImage image_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  std::vector<VkImageView> layer_views_;
  Allocation allocation_;
  ImageDesc desc_;
};

bool is_depth_format(VkFormat format);

// Any handle with a vkDestroy* function taking (device, handle, allocator).
template <class Handle, void (*Destroy)(VkDevice, Handle, const VkAllocationCallbacks*)>
class Owned {
 public:
  Owned() = default;
  Owned(Device& device, Handle handle) : device_(&device), handle_(handle) {}
  Owned(Owned&& o) noexcept : device_(o.device_), handle_(o.handle_) { o.handle_ = VK_NULL_HANDLE; }
  Owned& operator=(Owned&& o) noexcept {
    if (this != &o) {
      reset();
      device_ = o.device_;
      handle_ = o.handle_;
      o.handle_ = VK_NULL_HANDLE;
    }
    return *this;
  }
  ~Owned() { reset(); }
  void reset() {
    if (handle_ != VK_NULL_HANDLE) {
      VkDevice d = device_->handle();
      Handle h = handle_;
      device_->retire_queue().retire([d, h] { Destroy(d, h, nullptr); });
      handle_ = VK_NULL_HANDLE;
    }
  }
  [[nodiscard]] Handle get() const { return handle_; }
  [[nodiscard]] explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

 private:
  Device* device_ = nullptr;
  Handle handle_ = VK_NULL_HANDLE;
};

using ShaderModule = Owned<VkShaderModule, vkDestroyShaderModule>;
using PipelineLayout = Owned<VkPipelineLayout, vkDestroyPipelineLayout>;
using Pipeline = Owned<VkPipeline, vkDestroyPipeline>;
using DescriptorSetLayout = Owned<VkDescriptorSetLayout, vkDestroyDescriptorSetLayout>;
using DescriptorPool = Owned<VkDescriptorPool, vkDestroyDescriptorPool>;
using Sampler = Owned<VkSampler, vkDestroySampler>;
using CommandPool = Owned<VkCommandPool, vkDestroyCommandPool>;
using Semaphore = Owned<VkSemaphore, vkDestroySemaphore>;

// A shader module from SPIR-V words (the headers generated from shaders/).
ShaderModule make_shader(Device& device, std::span<const std::uint32_t> spirv, const std::string& name);

}  // namespace spatial::gpu
