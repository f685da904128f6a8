#include "engine/render/scene_renderer.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <map>

#include <glm/gtc/type_ptr.hpp>

#include "engine/gpu/pipeline.h"
#include "engine/gpu/resources.h"
#include "spatial/shaders/composite_frag.h"
#include "spatial/shaders/fullscreen_vert.h"
#include "spatial/shaders/mesh_frag.h"
#include "spatial/shaders/mesh_vert.h"
#include "spatial/shaders/mesh_vert_mv.h"
#include "spatial/shaders/segment_frag.h"
#include "spatial/shaders/segment_vert.h"
#include "spatial/shaders/segment_vert_mv.h"

namespace spatial::render {

namespace {

constexpr VkFormat kEyeColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
constexpr VkFormat kDepthFormat = VK_FORMAT_D32_SFLOAT;
constexpr std::size_t kMaterialCount = 3;

struct ViewData {
  float view_projection[16];
  float eye_position_mm[4];
  float params[4];
};
static_assert(sizeof(ViewData) == 96);

struct ScenePush {
  std::uint32_t view_index;
  std::uint32_t material;
  float stripe_density;
  std::uint32_t flags;
};
struct CompositePush {
  std::uint32_t mode;
  std::uint32_t layer;
  std::int32_t out_width;
  std::int32_t out_height;
};

template <std::size_t N>
std::span<const std::uint32_t> words(const std::uint32_t (&array)[N]) {
  return {array, N};
}

struct GpuPool {
  gpu::Buffer buffer;
  std::uint64_t capacity = 0;  // elements
  ResourceState state;
};

struct PipelineSet {
  gpu::Pipeline segment[kDrawLayerCount];
  gpu::Pipeline mesh[kDrawLayerCount][kMaterialCount];  // made on first use
  [[nodiscard]] bool ready() const { return static_cast<bool>(segment[0]); }
};

struct Slot {
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  gpu::Buffer staging;
  gpu::Buffer uniforms;
  VkDescriptorSet scene_set = VK_NULL_HANDLE;
  VkDescriptorSet segment_sets[kDrawLayerCount] = {};
  VkDescriptorSet composite_set = VK_NULL_HANDLE;
  std::uint64_t serial = 0;
  ResourceState staging_state, uniform_state;
};

struct EyeTarget {
  gpu::Image color, depth;  // color: single-sampled (resolved); depth: at the scene's sample count
  gpu::Image msaa_color;    // with anti-aliasing: the multisampled colour, resolved into `color`
  std::uint32_t width = 0, height = 0;
  ResourceState color_state, depth_state, msaa_state;
};

struct Offscreen {
  gpu::Image image;
  gpu::Buffer readback;
  OutputLayout layout;
  ResourceState image_state, readback_state;
};

RenderGraph::ImageInfo info_of(const gpu::Image& image) {
  RenderGraph::ImageInfo info;
  info.image = image.handle();
  info.view = image.view();
  for (std::uint32_t l = 0; l < image.desc().layers; ++l) info.layer_views.push_back(image.layer_view(l));
  info.aspect = image.aspect();
  info.layers = image.desc().layers;
  return info;
}

}  // namespace

struct SceneRenderer::Impl {
  gpu::Device* device = nullptr;
  gpu::CommandPool command_pool;
  gpu::DescriptorSetLayout scene_set_layout, segment_set_layout, composite_set_layout;
  gpu::DescriptorPool descriptor_pool;
  gpu::PipelineLayout scene_layout, composite_layout;
  gpu::Sampler sampler;
  gpu::ShaderModule segment_vert, segment_vert_mv, segment_frag, mesh_vert, mesh_vert_mv, mesh_frag, fullscreen_vert,
      composite_frag;
  PipelineSet multiview, single;
  std::map<VkFormat, gpu::Pipeline> composite;
  GpuPool segments[kDrawLayerCount], vertices, indices;
  GpuPool quad_indices;  // 4i + {0, 1, 2, 2, 1, 3} for every segment slot, for the segment draws
  std::vector<Slot> slots;
  std::uint64_t frame = 0;
  EyeTarget eyes;
  Offscreen offscreen;

  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;

  Result<void> init(const RendererOptions& options);
  gpu::Pipeline make_scene_pipeline(bool segment, bool multiview_variant, DrawLayer layer,
                                    Material material = Material::Shaded);
  gpu::Pipeline make_composite_pipeline(VkFormat format);
  PipelineSet& pipelines(bool multiview_variant);
  bool can_blit(VkFormat dst, bool linear) const {
    VkFormatProperties src_props, dst_props;
    vkGetPhysicalDeviceFormatProperties(device->physical(), kEyeColorFormat, &src_props);
    vkGetPhysicalDeviceFormatProperties(device->physical(), dst, &dst_props);
    const VkFormatFeatureFlags src_need =
        VK_FORMAT_FEATURE_BLIT_SRC_BIT | (linear ? VkFormatFeatureFlags{VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT} : VkFormatFeatureFlags{0});
    return (src_props.optimalTilingFeatures & src_need) == src_need &&
           (dst_props.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT) != 0;
  }
  Result<void> ensure_eye_target(std::uint32_t w, std::uint32_t h);
  Result<void> ensure_pool(GpuPool& pool, std::uint64_t elements, std::size_t stride, VkBufferUsageFlags usage,
                           const char* name, bool& recreated);
};

Result<void> SceneRenderer::Impl::init(const RendererOptions& options) {
  VkDevice d = device->handle();
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = device->queue_family();
  VkCommandPool pool = VK_NULL_HANDLE;
  SPATIAL_VK_CHECK(vkCreateCommandPool(d, &pci, nullptr, &pool));
  command_pool = gpu::CommandPool(*device, pool);

  auto make_set_layout = [&](VkDescriptorType type, VkShaderStageFlags stages) {
    VkDescriptorSetLayoutBinding b{0, type, 1, stages, nullptr};
    VkDescriptorSetLayoutCreateInfo info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    info.bindingCount = 1;
    info.pBindings = &b;
    VkDescriptorSetLayout layout = VK_NULL_HANDLE;
    SPATIAL_VK_CHECK(vkCreateDescriptorSetLayout(d, &info, nullptr, &layout));
    return gpu::DescriptorSetLayout(*device, layout);
  };
  scene_set_layout = make_set_layout(VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);
  segment_set_layout = make_set_layout(VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, VK_SHADER_STAGE_VERTEX_BIT);
  composite_set_layout = make_set_layout(VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, VK_SHADER_STAGE_FRAGMENT_BIT);

  auto make_layout = [&](std::vector<VkDescriptorSetLayout> sets, std::uint32_t push_size) {
    VkPushConstantRange range{VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, push_size};
    VkPipelineLayoutCreateInfo info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    info.setLayoutCount = static_cast<std::uint32_t>(sets.size());
    info.pSetLayouts = sets.data();
    info.pushConstantRangeCount = 1;
    info.pPushConstantRanges = &range;
    VkPipelineLayout layout = VK_NULL_HANDLE;
    SPATIAL_VK_CHECK(vkCreatePipelineLayout(d, &info, nullptr, &layout));
    return gpu::PipelineLayout(*device, layout);
  };
  // Set 0: the views (every scene pipeline); set 1: a layer's segments (the segment pipelines).
  scene_layout = make_layout({scene_set_layout.get(), segment_set_layout.get()}, sizeof(ScenePush));
  composite_layout = make_layout({composite_set_layout.get()}, sizeof(CompositePush));

  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = si.minFilter = VK_FILTER_LINEAR;
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  si.addressModeU = si.addressModeV = si.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
  si.maxLod = 0.0f;
  VkSampler s = VK_NULL_HANDLE;
  SPATIAL_VK_CHECK(vkCreateSampler(d, &si, nullptr, &s));
  sampler = gpu::Sampler(*device, s);

  segment_vert = gpu::make_shader(*device, words(spv_segment_vert), "segment.vert");
  segment_vert_mv = gpu::make_shader(*device, words(spv_segment_vert_mv), "segment.vert (multiview)");
  segment_frag = gpu::make_shader(*device, words(spv_segment_frag), "segment.frag");
  mesh_vert = gpu::make_shader(*device, words(spv_mesh_vert), "mesh.vert");
  mesh_vert_mv = gpu::make_shader(*device, words(spv_mesh_vert_mv), "mesh.vert (multiview)");
  mesh_frag = gpu::make_shader(*device, words(spv_mesh_frag), "mesh.frag");
  fullscreen_vert = gpu::make_shader(*device, words(spv_fullscreen_vert), "fullscreen.vert");
  composite_frag = gpu::make_shader(*device, words(spv_composite_frag), "composite.frag");

  const std::uint32_t n = std::max<std::uint32_t>(1, options.frames_in_flight);
  VkDescriptorPoolSize sizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, n},
                                  {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, n},
                                  {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, std::uint32_t(kDrawLayerCount) * n}};
  VkDescriptorPoolCreateInfo dpi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  dpi.maxSets = (2 + std::uint32_t(kDrawLayerCount)) * n;
  dpi.poolSizeCount = 3;
  dpi.pPoolSizes = sizes;
  VkDescriptorPool dp = VK_NULL_HANDLE;
  SPATIAL_VK_CHECK(vkCreateDescriptorPool(d, &dpi, nullptr, &dp));
  descriptor_pool = gpu::DescriptorPool(*device, dp);

  slots.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    Slot& slot = slots[i];
    VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    ai.commandPool = command_pool.get();
    ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
    ai.commandBufferCount = 1;
    SPATIAL_VK_CHECK(vkAllocateCommandBuffers(d, &ai, &slot.cmd));
    auto uniforms = gpu::Buffer::create(*device, sizeof(ViewData) * 3, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                        gpu::MemoryUsage::Upload, "views uniforms");
    if (!uniforms) return uniforms.error();
    slot.uniforms = std::move(*uniforms);
    slot.uniform_state.has_contents = true;  // written by the host before each submit
    slot.staging_state.has_contents = true;
    VkDescriptorSetLayout layouts[] = {scene_set_layout.get(), composite_set_layout.get(), segment_set_layout.get(),
                                       segment_set_layout.get(), segment_set_layout.get()};
    VkDescriptorSetAllocateInfo dai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    dai.descriptorPool = descriptor_pool.get();
    dai.descriptorSetCount = 2 + std::uint32_t(kDrawLayerCount);
    dai.pSetLayouts = layouts;
    VkDescriptorSet sets[2 + kDrawLayerCount];
    SPATIAL_VK_CHECK(vkAllocateDescriptorSets(d, &dai, sets));
    slot.scene_set = sets[0];
    slot.composite_set = sets[1];
    for (std::size_t l = 0; l < kDrawLayerCount; ++l) slot.segment_sets[l] = sets[2 + l];
    VkDescriptorBufferInfo bi{slot.uniforms.handle(), 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    w.dstSet = slot.scene_set;
    w.descriptorCount = 1;
    w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
    w.pBufferInfo = &bi;
    vkUpdateDescriptorSets(d, 1, &w, 0, nullptr);
  }
  return {};
}

gpu::Pipeline SceneRenderer::Impl::make_scene_pipeline(bool segment, bool mv, DrawLayer layer, Material material) {
  const std::uint32_t material_value = static_cast<std::uint32_t>(material);
  const VkSpecializationMapEntry entry{0, 0, sizeof(std::uint32_t)};
  const VkSpecializationInfo specialization{1, &entry, sizeof material_value, &material_value};
  const VkBool32 coverage_aa = samples != VK_SAMPLE_COUNT_1_BIT ? VK_TRUE : VK_FALSE;
  const VkSpecializationMapEntry coverage_entry{0, 0, sizeof(VkBool32)};
  const VkSpecializationInfo coverage_specialization{1, &coverage_entry, sizeof coverage_aa, &coverage_aa};
  gpu::GraphicsPipelineDesc d;
  d.vertex = segment ? (mv ? segment_vert_mv.get() : segment_vert.get()) : (mv ? mesh_vert_mv.get() : mesh_vert.get());
  d.fragment = segment ? segment_frag.get() : mesh_frag.get();
  if (!segment) {  // segments read a storage buffer instead of vertex attributes
    d.fragment_specialization = &specialization;
    d.bindings = {{0, sizeof(MeshVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
    d.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                    {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12},
                    {2, 0, VK_FORMAT_R8G8B8A8_UNORM, 24}};
  }
  d.depth_test = layer != DrawLayer::Overlay;
  d.depth_write = layer == DrawLayer::Opaque;
  d.alpha_blend = layer != DrawLayer::Opaque;
  d.samples = samples;
  // Opaque tubes' edges: the fragment's alpha is its coverage of the outline.
  if (segment) d.fragment_specialization = &coverage_specialization;
  if (segment && layer == DrawLayer::Opaque && coverage_aa) {
    d.alpha_to_coverage = true;
    d.write_alpha = false;
  }
  d.color_format = kEyeColorFormat;
  d.depth_format = kDepthFormat;
  d.view_mask = mv ? 0b11u : 0u;
  d.layout = scene_layout.get();
  d.name = std::string(segment ? "segments" : "mesh") + (mv ? " (multiview)" : "");
  return gpu::make_graphics_pipeline(*device, d);
}

gpu::Pipeline SceneRenderer::Impl::make_composite_pipeline(VkFormat format) {
  gpu::GraphicsPipelineDesc d;
  d.vertex = fullscreen_vert.get();
  d.fragment = composite_frag.get();
  d.color_format = format;
  d.layout = composite_layout.get();
  d.name = "composite";
  return gpu::make_graphics_pipeline(*device, d);
}

PipelineSet& SceneRenderer::Impl::pipelines(bool mv) {
  PipelineSet& set = mv ? multiview : single;
  if (!set.ready())
    for (std::size_t l = 0; l < kDrawLayerCount; ++l) {
      set.segment[l] = make_scene_pipeline(true, mv, static_cast<DrawLayer>(l));
      set.mesh[l][0] = make_scene_pipeline(false, mv, static_cast<DrawLayer>(l), Material::Shaded);
    }
  return set;
}

Result<void> SceneRenderer::Impl::ensure_eye_target(std::uint32_t w, std::uint32_t h) {
  if (eyes.color && eyes.width == w && eyes.height == h) return {};
  gpu::ImageDesc color{w, h, 2, kEyeColorFormat,
                       VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                           (samples != VK_SAMPLE_COUNT_1_BIT ? VkImageUsageFlags{VK_IMAGE_USAGE_TRANSFER_DST_BIT} : VkImageUsageFlags{0}),
                       VK_SAMPLE_COUNT_1_BIT, "eye colour (2 layers)"};
  auto c = gpu::Image::create(*device, color);
  if (!c) return c.error();
  gpu::ImageDesc depth{w, h, 2, kDepthFormat, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, samples,
                       "eye depth (2 layers)"};
  auto z = gpu::Image::create(*device, depth);
  if (!z) return z.error();
  gpu::Image msaa;
  if (samples != VK_SAMPLE_COUNT_1_BIT) {
    gpu::ImageDesc ms{w, h, 2, kEyeColorFormat, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, samples,
                      "eye colour, multisampled (2 layers)"};
    auto mc = gpu::Image::create(*device, ms);
    if (!mc) return mc.error();
    msaa = std::move(*mc);
  }
  eyes.color = std::move(*c);  // the old images are retired until the GPU is done with them
  eyes.depth = std::move(*z);
  eyes.msaa_color = std::move(msaa);
  eyes.msaa_state = {};
  eyes.width = w;
  eyes.height = h;
  eyes.color_state = {};
  eyes.depth_state = {};
  return {};
}

Result<void> SceneRenderer::Impl::ensure_pool(GpuPool& pool, std::uint64_t elements, std::size_t stride,
                                              VkBufferUsageFlags usage, const char* name, bool& recreated) {
  recreated = false;
  if (elements == 0 || (pool.buffer && pool.capacity >= elements)) return {};
  auto b = gpu::Buffer::create(*device, elements * stride, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT,
                               gpu::MemoryUsage::GpuOnly, name);
  if (!b) return b.error();
  pool.buffer = std::move(*b);
  pool.capacity = elements;
  pool.state = {};
  recreated = true;
  return {};
}

SceneRenderer::SceneRenderer(gpu::Device& device, const RendererOptions& options)
    : device_(&device), options_(options), impl_(std::make_unique<Impl>()) {
  impl_->device = &device;
}

SceneRenderer::~SceneRenderer() {
  if (impl_) device_->wait_idle();
}

void SceneRenderer::set_path(StereoPath path) {
  if (path == StereoPath::Auto) path = device_->info().software ? StereoPath::PerEye : StereoPath::Multiview;
  options_.path = path;
}

std::uint32_t SceneRenderer::samples() const { return static_cast<std::uint32_t>(impl_->samples); }

Result<std::unique_ptr<SceneRenderer>> SceneRenderer::create(gpu::Device& device, const RendererOptions& options) {
  std::unique_ptr<SceneRenderer> r(new SceneRenderer(device, options));
  r->set_path(options.path);
  // The largest supported sample count not above the one asked for, for both
  // colour and depth attachments (lavapipe: 1 and 4; GPUs: up to 8 or more).
  VkPhysicalDeviceProperties props;
  vkGetPhysicalDeviceProperties(device.physical(), &props);
  const VkSampleCountFlags supported =
      props.limits.framebufferColorSampleCounts & props.limits.framebufferDepthSampleCounts;
  std::uint32_t want = std::max<std::uint32_t>(1, options.samples);
  while (want > 1 && (supported & want) == 0) want >>= 1;
  r->impl_->samples = static_cast<VkSampleCountFlagBits>(want);
  if (auto ok = r->impl_->init(options); !ok) return ok.error();
  return r;
}

namespace {

void fill_view(ViewData& out, const EyeView& view, float eye_height_px, float min_radius_px, float aa_reach_px) {
  const glm::mat4 m(view.view_projection);
  std::memcpy(out.view_projection, glm::value_ptr(m), sizeof out.view_projection);
  out.eye_position_mm[0] = static_cast<float>(view.eye_mm.x);
  out.eye_position_mm[1] = static_cast<float>(view.eye_mm.y);
  out.eye_position_mm[2] = static_cast<float>(view.eye_mm.z);
  out.eye_position_mm[3] = 1.0f;
  out.params[0] = static_cast<float>(view.pixels_per_mm_at_unit_depth(eye_height_px));
  out.params[1] = min_radius_px;
  out.params[2] = aa_reach_px;  // the coverage ramp ends half a pixel beyond the outline
  out.params[3] = 0.0f;
}

struct PoolUpload {
  GpuPool* pool;
  std::vector<VkBufferCopy> copies;
};

}  // namespace

Result<FrameStats> SceneRenderer::render(GeometryStore& store, const StereoViews& views, StereoOutput output,
                                         std::uint32_t eye_w, std::uint32_t eye_h, const FrameTarget& target) {
  Impl& m = *impl_;
  SPATIAL_ASSERT(eye_w > 0 && eye_h > 0, "SceneRenderer::render: empty eye images");
  SPATIAL_ASSERT(target.state != nullptr && target.width > 0 && target.height > 0, "SceneRenderer::render: bad target");
  Slot& slot = m.slots[m.frame % m.slots.size()];
  ++m.frame;
  if (slot.serial) device_->wait_serial(slot.serial);
  device_->collect_retired();
  if (auto ok = m.ensure_eye_target(eye_w, eye_h); !ok) return ok.error();

  FrameStats stats;
  // Uploads: the changed ranges of every pool go through this slot's staging buffer.
  StoreChanges changes = store.take_changes();
  std::vector<PoolUpload> uploads;
  std::vector<std::pair<const void*, std::uint64_t>> sources;  // (data, bytes), in staging order
  std::uint64_t staging_bytes = 0;
  auto plan = [&](GpuPool& pool, const PoolChanges& c, const void* data, std::uint64_t capacity, std::size_t stride,
                  VkBufferUsageFlags usage, const char* name) -> Result<void> {
    bool recreated = false;
    if (auto ok = m.ensure_pool(pool, capacity, stride, usage, name, recreated); !ok) return ok;
    if (capacity == 0) return {};
    std::vector<ElementRange> ranges = c.ranges;
    if (recreated || c.full) ranges = {{0, capacity}};
    if (ranges.empty()) return {};
    PoolUpload up{&pool, {}};
    for (const ElementRange& r : ranges) {
      staging_bytes = (staging_bytes + 15) & ~std::uint64_t(15);
      up.copies.push_back({staging_bytes, r.first * stride, r.count * stride});
      sources.emplace_back(static_cast<const char*>(data) + r.first * stride, r.count * stride);
      staging_bytes += r.count * stride;
    }
    uploads.push_back(std::move(up));
    return {};
  };
  const char* segment_names[] = {"segments (opaque)", "segments (transparent)", "segments (overlay)"};
  for (std::size_t l = 0; l < kDrawLayerCount; ++l) {
    auto pool = store.segment_pool(static_cast<DrawLayer>(l));
    if (auto ok = plan(m.segments[l], changes.segments[l], pool.data(), pool.size(), sizeof(SegmentInstance),
                       VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, segment_names[l]);
        !ok)
      return ok.error();
  }
  // The segments' quad index pattern, grown with the largest segment pool.
  std::uint64_t max_segments = 0;
  for (std::size_t l = 0; l < kDrawLayerCount; ++l)
    max_segments = std::max<std::uint64_t>(max_segments, store.segment_pool(static_cast<DrawLayer>(l)).size());
  std::vector<std::uint32_t> quad_pattern;
  if (max_segments * 6 > m.quad_indices.capacity) {
    quad_pattern.resize(max_segments * 6);
    for (std::uint64_t i = 0; i < max_segments; ++i) {
      const std::uint32_t b = static_cast<std::uint32_t>(4 * i);
      const std::uint32_t pattern[6] = {b, b + 1, b + 2, b + 2, b + 1, b + 3};
      std::copy(pattern, pattern + 6, quad_pattern.begin() + static_cast<std::ptrdiff_t>(6 * i));
    }
    PoolChanges full;
    full.full = true;
    if (auto ok = plan(m.quad_indices, full, quad_pattern.data(), quad_pattern.size(), sizeof(std::uint32_t),
                       VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "segment quad indices");
        !ok)
      return ok.error();
  }
  if (auto ok = plan(m.vertices, changes.vertices, store.vertex_pool().data(), store.vertex_pool().size(),
                     sizeof(MeshVertex), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, "mesh vertices");
      !ok)
    return ok.error();
  if (auto ok = plan(m.indices, changes.indices, store.index_pool().data(), store.index_pool().size(),
                     sizeof(std::uint32_t), VK_BUFFER_USAGE_INDEX_BUFFER_BIT, "mesh indices");
      !ok)
    return ok.error();
  if (staging_bytes > 0) {
    if (!slot.staging || slot.staging.size() < staging_bytes) {
      auto b = gpu::Buffer::create(*device_, std::max<std::uint64_t>(staging_bytes, 1 << 20) * 3 / 2,
                                   VK_BUFFER_USAGE_TRANSFER_SRC_BIT, gpu::MemoryUsage::Upload, "staging");
      if (!b) return b.error();
      slot.staging = std::move(*b);
    }
    std::uint64_t offset = 0;
    for (const auto& [data, bytes] : sources) {
      offset = (offset + 15) & ~std::uint64_t(15);
      std::memcpy(static_cast<char*>(slot.staging.mapped()) + offset, data, bytes);
      offset += bytes;
    }
  }
  stats.uploaded_bytes = staging_bytes;

  // Views.
  auto* view_data = static_cast<ViewData*>(slot.uniforms.mapped());
  const float aa_reach = m.samples == VK_SAMPLE_COUNT_1_BIT ? 0.0f : 0.75f;
  fill_view(view_data[0], views.left, float(eye_h), options_.min_radius_px, aa_reach);
  fill_view(view_data[1], views.right, float(eye_h), options_.min_radius_px, aa_reach);
  fill_view(view_data[2], views.centre, float(eye_h), options_.min_radius_px, aa_reach);

  // Composite descriptor: this frame's eye target.
  VkDescriptorImageInfo ii{m.sampler.get(), m.eyes.color.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = slot.composite_set;
  w.descriptorCount = 1;
  w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  w.pImageInfo = &ii;
  vkUpdateDescriptorSets(device_->handle(), 1, &w, 0, nullptr);
  for (std::size_t l = 0; l < kDrawLayerCount; ++l) {
    if (!m.segments[l].buffer) continue;
    VkDescriptorBufferInfo bi{m.segments[l].buffer.handle(), 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet sw{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    sw.dstSet = slot.segment_sets[l];
    sw.descriptorCount = 1;
    sw.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    sw.pBufferInfo = &bi;
    vkUpdateDescriptorSets(device_->handle(), 1, &sw, 0, nullptr);
  }

  // The graph.
  RenderGraph graph;
  const GraphImage eye_color = graph.import_image("eye colour", info_of(m.eyes.color), &m.eyes.color_state);
  const GraphImage eye_depth = graph.import_image("eye depth", info_of(m.eyes.depth), &m.eyes.depth_state);
  const bool msaa = static_cast<bool>(m.eyes.msaa_color);
  GraphImage eye_msaa;
  if (msaa) eye_msaa = graph.import_image("eye colour (multisampled)", info_of(m.eyes.msaa_color), &m.eyes.msaa_state);
  const GraphImage out = graph.import_image("output", target.image, target.state);
  const GraphBuffer uniforms = graph.import_buffer("views uniforms", slot.uniforms.handle(), &slot.uniform_state);
  GraphBuffer seg[kDrawLayerCount];
  for (std::size_t l = 0; l < kDrawLayerCount; ++l)
    if (m.segments[l].buffer) seg[l] = graph.import_buffer(segment_names[l], m.segments[l].buffer.handle(), &m.segments[l].state);
  GraphBuffer vtx, idx;
  if (m.vertices.buffer) vtx = graph.import_buffer("mesh vertices", m.vertices.buffer.handle(), &m.vertices.state);
  if (m.indices.buffer) idx = graph.import_buffer("mesh indices", m.indices.buffer.handle(), &m.indices.state);
  GraphBuffer quads;
  if (m.quad_indices.buffer)
    quads = graph.import_buffer("segment quad indices", m.quad_indices.buffer.handle(), &m.quad_indices.state);
  auto handle_of = [&](const GpuPool* pool) -> GraphBuffer {
    for (std::size_t l = 0; l < kDrawLayerCount; ++l)
      if (pool == &m.segments[l]) return seg[l];
    if (pool == &m.quad_indices) return quads;
    return pool == &m.vertices ? vtx : idx;
  };

  if (!uploads.empty()) {
    const GraphBuffer staging = graph.import_buffer("staging", slot.staging.handle(), &slot.staging_state);
    auto pass = graph.add_pass("upload", [&, staging](PassContext& ctx) {
      for (const PoolUpload& up : uploads)
        vkCmdCopyBuffer(ctx.cmd(), ctx.buffer(staging), ctx.buffer(handle_of(up.pool)),
                        static_cast<std::uint32_t>(up.copies.size()), up.copies.data());
    });
    pass.use(staging, Use::TransferSrc);
    for (const PoolUpload& up : uploads) pass.use(handle_of(up.pool), Use::TransferDst);
  }

  // Scene.
  std::vector<MeshDraw> mesh_draws[kDrawLayerCount];
  std::uint32_t segment_counts[kDrawLayerCount] = {};
  for (std::size_t l = 0; l < kDrawLayerCount; ++l) {
    mesh_draws[l] = store.mesh_draws(static_cast<DrawLayer>(l));
    segment_counts[l] = static_cast<std::uint32_t>(store.segments(static_cast<DrawLayer>(l)).size());
    stats.segment_instances += segment_counts[l];
    stats.mesh_draws += static_cast<std::uint32_t>(mesh_draws[l].size());
  }
  const bool both = renders_both_eyes(output);
  const bool use_multiview = both && options_.path == StereoPath::Multiview;
  PipelineSet& pipes = m.pipelines(use_multiview);
  stats.scene_renderings = use_multiview ? 1 : (both ? 2 : 1);
  {
    auto pass = graph.add_pass("scene", [&](PassContext& ctx) {
      VkCommandBuffer cmd = ctx.cmd();
      auto begin = [&](VkImageView color, VkImageView depth, std::uint32_t view_mask) {
        VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        ca.imageView = color;
        ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
        ca.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        ca.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
        const glm::vec4 c = options_.clear_color;
        ca.clearValue.color = {{c.r, c.g, c.b, c.a}};
        VkRenderingAttachmentInfo da{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
        da.imageView = depth;
        da.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
        da.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
        da.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
        da.clearValue.depthStencil = {1.0f, 0};
        VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
        ri.renderArea = {{0, 0}, {eye_w, eye_h}};
        ri.layerCount = 1;
        ri.viewMask = view_mask;
        ri.colorAttachmentCount = 1;
        ri.pColorAttachments = &ca;
        ri.pDepthAttachment = &da;
        vkCmdBeginRendering(cmd, &ri);
        VkViewport viewport{0, 0, float(eye_w), float(eye_h), 0.0f, 1.0f};
        VkRect2D scissor{{0, 0}, {eye_w, eye_h}};
        vkCmdSetViewport(cmd, 0, 1, &viewport);
        vkCmdSetScissor(cmd, 0, 1, &scissor);
      };
      auto draw = [&](std::uint32_t view_index) {
        (void)ctx.buffer(uniforms);
        vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, m.scene_layout.get(), 0, 1, &slot.scene_set, 0,
                                nullptr);
        for (std::size_t l = 0; l < kDrawLayerCount; ++l) {
          if (!mesh_draws[l].empty()) {
            const VkBuffer vb = ctx.buffer(vtx);
            const VkDeviceSize zero = 0;
            vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &zero);
            vkCmdBindIndexBuffer(cmd, ctx.buffer(idx), 0, VK_INDEX_TYPE_UINT32);
            VkPipeline bound = VK_NULL_HANDLE;
            for (const MeshDraw& d : mesh_draws[l]) {
              gpu::Pipeline& p = pipes.mesh[l][static_cast<std::size_t>(d.material)];
              if (!p) p = m.make_scene_pipeline(false, use_multiview, static_cast<DrawLayer>(l), d.material);
              if (p.get() != bound) {
                vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.get());
                bound = p.get();
              }
              const ScenePush push{view_index, static_cast<std::uint32_t>(d.material), options_.zebra_stripes, 0};
              vkCmdPushConstants(cmd, m.scene_layout.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT,
                                 0, sizeof push, &push);
              vkCmdDrawIndexed(cmd, d.index_count, 1, d.first_index, d.vertex_offset, 0);
            }
          }
          if (segment_counts[l] > 0) {
            vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipes.segment[l].get());
            (void)ctx.buffer(seg[l]);  // read through set 1
            vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, m.scene_layout.get(), 1, 1,
                                    &slot.segment_sets[l], 0, nullptr);
            // Blended layers trim capsules at their joints (segment.frag), so no joint is blended twice.
            const ScenePush push{view_index, 0, 0.0f, l == std::size_t(DrawLayer::Opaque) ? 0u : 1u};
            vkCmdPushConstants(cmd, m.scene_layout.get(), VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                               sizeof push, &push);
            vkCmdBindIndexBuffer(cmd, ctx.buffer(quads), 0, VK_INDEX_TYPE_UINT32);
            vkCmdDrawIndexed(cmd, 6 * segment_counts[l], 1, 0, 0, 0);
          }
        }
        vkCmdEndRendering(cmd);
      };
      // Multisampled: drawn into the MSAA image, resolved by the "resolve" pass below.
      const GraphImage target = msaa ? eye_msaa : eye_color;
      if (use_multiview) {
        begin(ctx.view(target), ctx.view(eye_depth), 0b11u);
        draw(0);
      } else if (both) {
        for (std::uint32_t eye = 0; eye < 2; ++eye) {
          begin(ctx.layer_view(target, eye), ctx.layer_view(eye_depth, eye), 0u);
          draw(eye);
        }
      } else {
        begin(ctx.layer_view(target, 0), ctx.layer_view(eye_depth, 0), 0u);
        draw(2);
      }
    });
    pass.use(msaa ? eye_msaa : eye_color, Use::ColorWrite).use(eye_depth, Use::DepthWrite).use(uniforms, Use::UniformRead);
    for (std::size_t l = 0; l < kDrawLayerCount; ++l)
      if (segment_counts[l] > 0) pass.use(seg[l], Use::StorageRead);
    if (stats.segment_instances > 0) pass.use(quads, Use::IndexRead);
    bool meshes = false;
    for (const auto& d : mesh_draws) meshes = meshes || !d.empty();
    if (meshes) pass.use(vtx, Use::VertexRead).use(idx, Use::IndexRead);
  }

  // Resolve: the multisampled eye layers averaged into the eye images, both
  // layers in one command. (A resolve attachment on the rendering would save
  // this pass, but lavapipe 22.3 loses the second layer's resolve on an eye
  // target's first frame when the eyes are drawn one rendering each.)
  if (msaa) {
    graph
        .add_pass("resolve",
                  [&](PassContext& ctx) {
                    VkImageResolve r{};
                    r.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 2};
                    r.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 2};
                    r.extent = {eye_w, eye_h, 1};
                    vkCmdResolveImage(ctx.cmd(), ctx.image(eye_msaa), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                      ctx.image(eye_color), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &r);
                  })
        .use(eye_msaa, Use::TransferSrc)
        .use(eye_color, Use::TransferDst);
  }

  // Composite.
  std::uint32_t mode = 0;
  switch (output) {
    case StereoOutput::SideBySide:
    case StereoOutput::SideBySideHalf: mode = 1; break;
    case StereoOutput::TopBottom:
    case StereoOutput::TopBottomHalf: mode = 2; break;
    case StereoOutput::Anaglyph: mode = 3; break;
    case StereoOutput::QuadBuffer:
    case StereoOutput::Mono: mode = 0; break;
  }
  const std::uint32_t out_layers = output == StereoOutput::QuadBuffer ? 2 : 1;
  SPATIAL_ASSERT(target.image.layers >= out_layers, "the quad-buffer output needs a 2-layer target");
  // Composition: copies and blits where the layout allows it (much cheaper
  // than a full-screen pass on a software rasteriser), the shader otherwise
  // (anaglyph, or a target without TRANSFER_DST / blit support).
  struct EyeRegion {
    std::uint32_t eye, layer;
    std::int32_t x, y;
    std::uint32_t w, h;
  };
  std::vector<EyeRegion> regions;
  const std::uint32_t tw = target.width, th = target.height;
  switch (output) {
    case StereoOutput::Mono: regions = {{0, 0, 0, 0, tw, th}}; break;
    case StereoOutput::QuadBuffer: regions = {{0, 0, 0, 0, tw, th}, {1, 1, 0, 0, tw, th}}; break;
    case StereoOutput::SideBySide:
    case StereoOutput::SideBySideHalf:
      regions = {{0, 0, 0, 0, tw / 2, th}, {1, 0, std::int32_t(tw / 2), 0, tw - tw / 2, th}};
      break;
    case StereoOutput::TopBottom:
    case StereoOutput::TopBottomHalf:
      regions = {{0, 0, 0, 0, tw, th / 2}, {1, 0, 0, std::int32_t(th / 2), tw, th - th / 2}};
      break;
    case StereoOutput::Anaglyph: break;
  }
  bool scaled = false;
  for (const EyeRegion& r : regions) scaled = scaled || r.w != eye_w || r.h != eye_h;
  const bool same_format = target.format == kEyeColorFormat;
  const bool by_transfer = !regions.empty() && target.transfer_dst &&
                           ((same_format && !scaled) || m.can_blit(target.format, scaled));
  if (by_transfer) {
    graph
        .add_pass("composite",
                  [&, regions, scaled, same_format](PassContext& ctx) {
                    for (const EyeRegion& r : regions) {
                      if (same_format && !scaled) {
                        VkImageCopy c{};
                        c.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, r.eye, 1};
                        c.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, r.layer, 1};
                        c.dstOffset = {r.x, r.y, 0};
                        c.extent = {r.w, r.h, 1};
                        vkCmdCopyImage(ctx.cmd(), ctx.image(eye_color), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                       ctx.image(out), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &c);
                      } else {
                        VkImageBlit b{};
                        b.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, r.eye, 1};
                        b.srcOffsets[1] = {std::int32_t(eye_w), std::int32_t(eye_h), 1};
                        b.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, r.layer, 1};
                        b.dstOffsets[0] = {r.x, r.y, 0};
                        b.dstOffsets[1] = {r.x + std::int32_t(r.w), r.y + std::int32_t(r.h), 1};
                        vkCmdBlitImage(ctx.cmd(), ctx.image(eye_color), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                       ctx.image(out), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &b,
                                       scaled ? VK_FILTER_LINEAR : VK_FILTER_NEAREST);
                      }
                    }
                  })
        .use(eye_color, Use::TransferSrc)
        .use(out, Use::TransferDst);
  } else {
    auto& composite = m.composite[target.format];
    if (!composite) composite = m.make_composite_pipeline(target.format);
    graph
        .add_pass("composite",
                  [&](PassContext& ctx) {
                    VkCommandBuffer cmd = ctx.cmd();
                    (void)ctx.image(eye_color);  // sampled through the descriptor set
                    for (std::uint32_t layer = 0; layer < out_layers; ++layer) {
                      VkRenderingAttachmentInfo ca{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
                      ca.imageView = target.image.layer_views.empty() ? ctx.view(out) : ctx.layer_view(out, layer);
                      ca.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
                      ca.loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
                      ca.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
                      VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
                      ri.renderArea = {{0, 0}, {target.width, target.height}};
                      ri.layerCount = 1;
                      ri.colorAttachmentCount = 1;
                      ri.pColorAttachments = &ca;
                      vkCmdBeginRendering(cmd, &ri);
                      VkViewport viewport{0, 0, float(target.width), float(target.height), 0.0f, 1.0f};
                      VkRect2D scissor{{0, 0}, {target.width, target.height}};
                      vkCmdSetViewport(cmd, 0, 1, &viewport);
                      vkCmdSetScissor(cmd, 0, 1, &scissor);
                      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, composite.get());
                      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, m.composite_layout.get(), 0, 1,
                                              &slot.composite_set, 0, nullptr);
                      const CompositePush push{mode, output == StereoOutput::QuadBuffer ? layer : 0u,
                                               static_cast<std::int32_t>(target.width),
                                               static_cast<std::int32_t>(target.height)};
                      vkCmdPushConstants(cmd, m.composite_layout.get(),
                                         VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof push, &push);
                      vkCmdDraw(cmd, 3, 1, 0, 0);
                      vkCmdEndRendering(cmd);
                    }
                  })
        .use(eye_color, Use::Sampled)
        .use(out, Use::ColorWrite);
  }
  // Readback (offscreen images, window captures), before presenting.
  if (target.readback != VK_NULL_HANDLE) {
    SPATIAL_ASSERT(target.readback_state != nullptr, "FrameTarget::readback without a readback_state");
    const GraphBuffer rb = graph.import_buffer("readback", target.readback, target.readback_state);
    const OutputLayout layout{target.width, target.height, out_layers};
    graph
        .add_pass("readback",
                  [&, rb, layout](PassContext& ctx) {
                    std::vector<VkBufferImageCopy> regions;
                    for (std::uint32_t layer = 0; layer < layout.layers; ++layer) {
                      VkBufferImageCopy r{};
                      r.bufferOffset = VkDeviceSize(layer) * layout.width * layout.height * 4;
                      r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, layer, 1};
                      r.imageExtent = {layout.width, layout.height, 1};
                      regions.push_back(r);
                    }
                    vkCmdCopyImageToBuffer(ctx.cmd(), ctx.image(out), VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                                           ctx.buffer(rb), static_cast<std::uint32_t>(regions.size()), regions.data());
                  })
        .use(out, Use::TransferSrc)
        .use(rb, Use::TransferDst);
    graph.add_pass("host", nullptr).use(rb, Use::HostRead);
  }
  if (target.present) graph.add_pass("present", nullptr).use(out, Use::Present);

  if (auto ok = graph.compile(); !ok) return ok.error();
  last_passes_ = graph.pass_names();
  SPATIAL_VK_CHECK(vkResetCommandBuffer(slot.cmd, 0));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  SPATIAL_VK_CHECK(vkBeginCommandBuffer(slot.cmd, &bi));
  graph.execute(slot.cmd);
  SPATIAL_VK_CHECK(vkEndCommandBuffer(slot.cmd));
  gpu::SubmitSync sync;
  sync.wait = target.wait;
  sync.signal = target.signal;
  slot.serial = device_->submit(slot.cmd, sync);
  stats.serial = slot.serial;
  return stats;
}

Result<RgbaImage> SceneRenderer::render_image(GeometryStore& store, const StereoViews& views, StereoOutput output,
                                              std::uint32_t eye_w, std::uint32_t eye_h, FrameStats* stats_out,
                                              bool read_back) {
  Impl& m = *impl_;
  const OutputLayout layout = output_layout(output, eye_w, eye_h);
  if (!m.offscreen.image || m.offscreen.layout.width != layout.width || m.offscreen.layout.height != layout.height ||
      m.offscreen.layout.layers != layout.layers) {
    gpu::ImageDesc desc{layout.width, layout.height, layout.layers, VK_FORMAT_R8G8B8A8_UNORM,
                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                            VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                        VK_SAMPLE_COUNT_1_BIT, "offscreen output"};
    auto image = gpu::Image::create(*device_, desc);
    if (!image) return image.error();
    auto rb = gpu::Buffer::create(*device_, VkDeviceSize(layout.width) * layout.height * 4 * layout.layers,
                                  VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUsage::Readback, "readback");
    if (!rb) return rb.error();
    m.offscreen.image = std::move(*image);
    m.offscreen.readback = std::move(*rb);
    m.offscreen.layout = layout;
    m.offscreen.image_state = {};
    m.offscreen.readback_state = {};
  }
  FrameTarget target;
  target.image = info_of(m.offscreen.image);
  target.width = layout.width;
  target.height = layout.height;
  target.format = VK_FORMAT_R8G8B8A8_UNORM;
  target.state = &m.offscreen.image_state;
  target.transfer_dst = options_.transfer_composite;
  if (read_back) {
    target.readback = m.offscreen.readback.handle();
    target.readback_state = &m.offscreen.readback_state;
  }
  auto stats = render(store, views, output, eye_w, eye_h, target);
  if (!stats) return stats.error();
  device_->wait_serial(stats->serial);
  if (stats_out) *stats_out = *stats;
  RgbaImage image;
  if (!read_back) return image;
  image.width = layout.width;
  image.height = layout.height * layout.layers;
  const auto* src = static_cast<const std::uint8_t*>(m.offscreen.readback.mapped());
  image.pixels.assign(src, src + std::size_t(image.width) * image.height * 4);
  return image;
}

}  // namespace spatial::render
