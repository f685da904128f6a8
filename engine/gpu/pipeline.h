#pragma once
// Graphics pipelines for dynamic rendering, from a small description: what
// differs between our pipelines (shaders, vertex layout, depth, blending,
// attachment formats, multiview mask) is named; the rest is fixed (filled
// triangles — never polygonMode LINE, see docs/ARCHITECTURE.md — no culling,
// dynamic viewport and scissor).
#include <cstdint>
#include <string>
#include <vector>

#include "engine/gpu/resources.h"

namespace spatial::gpu {

struct GraphicsPipelineDesc {
  VkShaderModule vertex = VK_NULL_HANDLE;
  VkShaderModule fragment = VK_NULL_HANDLE;
  const VkSpecializationInfo* fragment_specialization = nullptr;
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  bool depth_test = false;
  bool depth_write = false;
  bool alpha_blend = false;  // premultiplied-free "over": src alpha, one minus src alpha
  // Anti-aliasing: the attachments' sample count, and whether the fragment's
  // alpha is its coverage (alpha-to-coverage; the target's alpha is then not
  // written, see write_alpha).
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  bool alpha_to_coverage = false;
  bool write_alpha = true;
  VkFormat color_format = VK_FORMAT_R8G8B8A8_UNORM;
  VkFormat depth_format = VK_FORMAT_UNDEFINED;
  std::uint32_t view_mask = 0;  // multiview: one bit per view
  VkPipelineLayout layout = VK_NULL_HANDLE;
  std::string name;
};

Pipeline make_graphics_pipeline(Device& device, const GraphicsPipelineDesc& desc);

}  // namespace spatial::gpu
