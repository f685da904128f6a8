#include "engine/gpu/resources.h"

namespace spatial::gpu {

Result<Buffer> Buffer::create(Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUsage memory,
                              const std::string& name) {
  SPATIAL_ASSERT(size > 0, "Buffer::create of 0 bytes (" + name + ")");
  Buffer b;
  b.device_ = &device;
  b.size_ = size;
  b.name_ = name;
  VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  if (const VkResult r = vkCreateBuffer(device.handle(), &info, nullptr, &b.buffer_); r != VK_SUCCESS)
    return make_error("cannot create buffer '" + name + "': " + result_name(r));
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device.handle(), b.buffer_, &req);
  auto allocation = device.memory().allocate(req, memory, true, name);
  if (!allocation) return allocation.error();
  b.allocation_ = *allocation;
  SPATIAL_VK_CHECK(vkBindBufferMemory(device.handle(), b.buffer_, b.allocation_.memory, b.allocation_.offset));
  device.set_name(VK_OBJECT_TYPE_BUFFER, reinterpret_cast<std::uint64_t>(b.buffer_), name);
  return b;
}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
  if (this != &o) {
    reset();
    device_ = o.device_;
    buffer_ = std::exchange(o.buffer_, VK_NULL_HANDLE);
    allocation_ = std::exchange(o.allocation_, Allocation{});
    size_ = o.size_;
    name_ = std::move(o.name_);
  }
  return *this;
}

void Buffer::reset() {
  if (buffer_ == VK_NULL_HANDLE) return;
  Device* d = device_;
  VkBuffer b = buffer_;
  Allocation a = allocation_;
  d->retire_queue().retire([d, b, a] {
    vkDestroyBuffer(d->handle(), b, nullptr);
    d->memory().free(a);
  });
  buffer_ = VK_NULL_HANDLE;
  allocation_ = {};
}

bool is_depth_format(VkFormat f) {
  return f == VK_FORMAT_D32_SFLOAT || f == VK_FORMAT_D24_UNORM_S8_UINT || f == VK_FORMAT_D16_UNORM ||
         f == VK_FORMAT_D32_SFLOAT_S8_UINT;
}

VkImageAspectFlags Image::aspect() const {
  return is_depth_format(desc_.format) ? VK_IMAGE_ASPECT_DEPTH_BIT : VK_IMAGE_ASPECT_COLOR_BIT;
}

Result<Image> Image::create(Device& device, const ImageDesc& desc) {
  SPATIAL_ASSERT(desc.width > 0 && desc.height > 0 && desc.layers > 0, "Image::create: empty image " + desc.name);
  Image im;
  im.device_ = &device;
  im.desc_ = desc;
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = desc.format;
  info.extent = {desc.width, desc.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = desc.layers;
  info.samples = desc.samples;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = desc.usage;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  if (const VkResult r = vkCreateImage(device.handle(), &info, nullptr, &im.image_); r != VK_SUCCESS)
    return make_error("cannot create image '" + desc.name + "' (" + std::to_string(desc.width) + "x" +
                      std::to_string(desc.height) + "): " + result_name(r));
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device.handle(), im.image_, &req);
  auto allocation = device.memory().allocate(req, MemoryUsage::GpuOnly, false, desc.name);
  if (!allocation) return allocation.error();
  im.allocation_ = *allocation;
  SPATIAL_VK_CHECK(vkBindImageMemory(device.handle(), im.image_, im.allocation_.memory, im.allocation_.offset));
  device.set_name(VK_OBJECT_TYPE_IMAGE, reinterpret_cast<std::uint64_t>(im.image_), desc.name);
  VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vi.image = im.image_;
  vi.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
  vi.format = desc.format;
  vi.subresourceRange = {im.aspect(), 0, 1, 0, desc.layers};
  SPATIAL_VK_CHECK(vkCreateImageView(device.handle(), &vi, nullptr, &im.view_));
  for (std::uint32_t layer = 0; layer < desc.layers; ++layer) {
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vi.subresourceRange = {im.aspect(), 0, 1, layer, 1};
    VkImageView v = VK_NULL_HANDLE;
    SPATIAL_VK_CHECK(vkCreateImageView(device.handle(), &vi, nullptr, &v));
    im.layer_views_.push_back(v);
  }
  return im;
}

Image& Image::operator=(Image&& o) noexcept {
  if (this != &o) {
    reset();
    device_ = o.device_;
    image_ = std::exchange(o.image_, VK_NULL_HANDLE);
    view_ = std::exchange(o.view_, VK_NULL_HANDLE);
    layer_views_ = std::move(o.layer_views_);
    o.layer_views_.clear();
    allocation_ = std::exchange(o.allocation_, Allocation{});
    desc_ = std::move(o.desc_);
  }
  return *this;
}

void Image::reset() {
  if (image_ == VK_NULL_HANDLE) return;
  Device* d = device_;
  VkImage image = image_;
  VkImageView view = view_;
  std::vector<VkImageView> layers = std::move(layer_views_);
  Allocation a = allocation_;
  d->retire_queue().retire([d, image, view, layers, a] {
    for (VkImageView v : layers) vkDestroyImageView(d->handle(), v, nullptr);
    vkDestroyImageView(d->handle(), view, nullptr);
    vkDestroyImage(d->handle(), image, nullptr);
    d->memory().free(a);
  });
  image_ = VK_NULL_HANDLE;
  view_ = VK_NULL_HANDLE;
  layer_views_.clear();
  allocation_ = {};
}

ShaderModule make_shader(Device& device, std::span<const std::uint32_t> spirv, const std::string& name) {
  SPATIAL_ASSERT(!spirv.empty() && spirv[0] == 0x07230203u, "shader '" + name + "' is not SPIR-V");
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = spirv.size_bytes();
  info.pCode = spirv.data();
  VkShaderModule module = VK_NULL_HANDLE;
  SPATIAL_VK_CHECK(vkCreateShaderModule(device.handle(), &info, nullptr, &module));
  device.set_name(VK_OBJECT_TYPE_SHADER_MODULE, reinterpret_cast<std::uint64_t>(module), name);
  return ShaderModule(device, module);
}

}  // namespace spatial::gpu
