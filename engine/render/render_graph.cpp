#include "engine/render/render_graph.h"

namespace spatial::render {

namespace {

struct UseInfo {
  VkPipelineStageFlags2 stages;
  VkAccessFlags2 access;
  VkImageLayout layout;
  bool write;
};

UseInfo info_of(Use use) {
  switch (use) {
    case Use::ColorWrite:
      return {VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT,
              VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_COLOR_ATTACHMENT_READ_BIT,
              VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, true};
    case Use::DepthWrite:
      return {VK_PIPELINE_STAGE_2_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_2_LATE_FRAGMENT_TESTS_BIT,
              VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_READ_BIT,
              VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, true};
    case Use::Sampled:
      return {VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT, VK_ACCESS_2_SHADER_SAMPLED_READ_BIT,
              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, false};
    case Use::TransferSrc:
      return {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_READ_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, false};
    case Use::TransferDst:
      return {VK_PIPELINE_STAGE_2_ALL_TRANSFER_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, true};
    case Use::VertexRead:
      return {VK_PIPELINE_STAGE_2_VERTEX_ATTRIBUTE_INPUT_BIT, VK_ACCESS_2_VERTEX_ATTRIBUTE_READ_BIT,
              VK_IMAGE_LAYOUT_UNDEFINED, false};
    case Use::StorageRead:
      return {VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
              false};
    case Use::IndexRead:
      return {VK_PIPELINE_STAGE_2_INDEX_INPUT_BIT, VK_ACCESS_2_INDEX_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, false};
    case Use::UniformRead:
      return {VK_PIPELINE_STAGE_2_VERTEX_SHADER_BIT | VK_PIPELINE_STAGE_2_FRAGMENT_SHADER_BIT,
              VK_ACCESS_2_UNIFORM_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, false};
    case Use::HostRead:
      return {VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT, VK_IMAGE_LAYOUT_UNDEFINED, false};
    case Use::Present:
      return {VK_PIPELINE_STAGE_2_NONE, VK_ACCESS_2_NONE, VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, false};
  }
  return {};
}

}  // namespace

const char* to_string(Use use) {
  switch (use) {
    case Use::ColorWrite: return "colour attachment";
    case Use::DepthWrite: return "depth attachment";
    case Use::Sampled: return "sampled";
    case Use::TransferSrc: return "copy source";
    case Use::TransferDst: return "copy destination";
    case Use::VertexRead: return "vertex input";
    case Use::StorageRead: return "storage read";
    case Use::IndexRead: return "index input";
    case Use::UniformRead: return "uniform";
    case Use::HostRead: return "host read";
    case Use::Present: return "present";
  }
  return "?";
}

void PassContext::require(bool image, std::uint32_t id) const {
  const auto& pass = graph_->passes_.at(pass_);
  for (const auto& d : pass.uses)
    if (d.image == image && d.id == id) return;
  const std::string resource =
      id < graph_->resources_.size() ? graph_->resources_[id].name : "#" + std::to_string(id);
  core::contract_violation("declared GPU access",
                           "render pass '" + pass.name + "' touches " + (image ? "image" : "buffer") + " '" +
                               resource + "' without declaring it (add .use(...) when adding the pass)",
                           __FILE__, __LINE__);
}

VkImage PassContext::image(GraphImage h) const {
  require(true, h.id);
  return graph_->resources_[h.id].info.image;
}
VkImageView PassContext::view(GraphImage h) const {
  require(true, h.id);
  return graph_->resources_[h.id].info.view;
}
VkImageView PassContext::layer_view(GraphImage h, std::uint32_t layer) const {
  require(true, h.id);
  const auto& views = graph_->resources_[h.id].info.layer_views;
  SPATIAL_ASSERT(layer < views.size(), "image '" + graph_->resources_[h.id].name + "' has no view of layer " +
                                           std::to_string(layer));
  return views[layer];
}
VkBuffer PassContext::buffer(GraphBuffer h) const {
  require(false, h.id);
  return graph_->resources_[h.id].buffer;
}
const std::string& PassContext::pass_name() const { return graph_->passes_.at(pass_).name; }

RenderGraph::PassBuilder& RenderGraph::PassBuilder::use(GraphImage image, Use use) {
  SPATIAL_ASSERT(image.id < graph_->resources_.size() && graph_->resources_[image.id].image,
                 "pass '" + graph_->passes_[pass_].name + "' declares an image handle not from this graph");
  SPATIAL_ASSERT(use != Use::VertexRead && use != Use::StorageRead && use != Use::IndexRead && use != Use::UniformRead &&
                     use != Use::HostRead,
                 "pass '" + graph_->passes_[pass_].name + "' declares image '" + graph_->resources_[image.id].name +
                     "' as " + to_string(use) + ", a buffer use");
  graph_->passes_[pass_].uses.push_back({true, image.id, use});
  graph_->compiled_ = false;
  return *this;
}

RenderGraph::PassBuilder& RenderGraph::PassBuilder::use(GraphBuffer buffer, Use use) {
  SPATIAL_ASSERT(buffer.id < graph_->resources_.size() && !graph_->resources_[buffer.id].image,
                 "pass '" + graph_->passes_[pass_].name + "' declares a buffer handle not from this graph");
  SPATIAL_ASSERT(use != Use::ColorWrite && use != Use::DepthWrite && use != Use::Sampled && use != Use::Present,
                 "pass '" + graph_->passes_[pass_].name + "' declares buffer '" + graph_->resources_[buffer.id].name +
                     "' as " + to_string(use) + ", an image use");
  graph_->passes_[pass_].uses.push_back({false, buffer.id, use});
  graph_->compiled_ = false;
  return *this;
}

GraphImage RenderGraph::import_image(std::string name, ImageInfo info, ResourceState* state) {
  SPATIAL_ASSERT(state != nullptr, "import_image('" + name + "') without a state");
  resources_.push_back({std::move(name), true, std::move(info), VK_NULL_HANDLE, state});
  return {static_cast<std::uint32_t>(resources_.size() - 1)};
}

GraphBuffer RenderGraph::import_buffer(std::string name, VkBuffer buffer, ResourceState* state) {
  SPATIAL_ASSERT(state != nullptr, "import_buffer('" + name + "') without a state");
  resources_.push_back({std::move(name), false, {}, buffer, state});
  return {static_cast<std::uint32_t>(resources_.size() - 1)};
}

RenderGraph::PassBuilder RenderGraph::add_pass(std::string name, PassFn record) {
  for (const Pass& p : passes_) SPATIAL_ASSERT(p.name != name, "two render passes named '" + name + "'");
  passes_.push_back({std::move(name), std::move(record), {}, {}, {}});
  compiled_ = false;
  return PassBuilder(*this, static_cast<std::uint32_t>(passes_.size() - 1));
}

Result<void> RenderGraph::compile() {
  std::vector<ResourceState> states;
  states.reserve(resources_.size());
  for (const Resource& r : resources_) states.push_back(*r.state);
  for (Pass& pass : passes_) {
    pass.barriers.clear();
    pass.barrier_resources.clear();
    for (std::size_t i = 0; i < pass.uses.size(); ++i)
      for (std::size_t j = 0; j < i; ++j)
        if (pass.uses[i].image == pass.uses[j].image && pass.uses[i].id == pass.uses[j].id)
          return make_error("render pass '" + pass.name + "' declares '" + resources_[pass.uses[i].id].name +
                            "' twice");
    for (const Declared& d : pass.uses) {
      const Resource& r = resources_[d.id];
      ResourceState& s = states[d.id];
      const UseInfo u = info_of(d.use);
      if (!u.write && !s.has_contents)
        return make_error("render pass '" + pass.name + "' reads '" + r.name + "' (" + to_string(d.use) +
                          ") but no earlier pass wrote it and it was imported without contents");
      const bool layout_change = r.image && s.layout != u.layout;
      PlannedBarrier b;
      b.resource = r.name;
      b.image = r.image;
      b.old_layout = s.layout;
      b.new_layout = r.image ? u.layout : VK_IMAGE_LAYOUT_UNDEFINED;
      b.dst_stages = u.stages;
      b.dst_access = u.access;
      bool needed = false;
      if (u.write) {
        needed = layout_change || s.write_stages != 0 || s.read_stages != 0;
        b.src_stages = s.write_stages | s.read_stages;
        b.src_access = s.write_access;
        s.write_stages = u.stages;
        s.write_access = u.access & (VK_ACCESS_2_COLOR_ATTACHMENT_WRITE_BIT |
                                     VK_ACCESS_2_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT | VK_ACCESS_2_TRANSFER_WRITE_BIT);
        s.read_stages = 0;
        s.visible_stages = u.stages;
        s.visible_access = u.access;
        s.has_contents = true;
      } else {
        const bool unseen = s.write_stages != 0 && ((u.stages & ~s.visible_stages) != 0 ||
                                                    (u.access & ~s.visible_access) != 0);
        needed = layout_change || unseen;
        b.src_stages = s.write_stages | (layout_change ? s.read_stages : 0);
        b.src_access = s.write_access;
        if (layout_change) {
          s.visible_stages = u.stages;
          s.visible_access = u.access;
        } else if (needed) {
          s.visible_stages |= u.stages;
          s.visible_access |= u.access;
        }
        s.read_stages |= u.stages;
      }
      if (r.image) s.layout = u.layout;
      if (needed) {
        pass.barriers.push_back(b);
        pass.barrier_resources.push_back(d.id);
      }
    }
  }
  for (std::size_t i = 0; i < resources_.size(); ++i) *resources_[i].state = states[i];
  compiled_ = true;
  return {};
}

void RenderGraph::execute(VkCommandBuffer cmd) {
  SPATIAL_ASSERT(compiled_, "RenderGraph::execute before a successful compile()");
  for (std::uint32_t p = 0; p < passes_.size(); ++p) {
    Pass& pass = passes_[p];
    std::vector<VkImageMemoryBarrier2> images;
    std::vector<VkBufferMemoryBarrier2> buffers;
    for (std::size_t i = 0; i < pass.barriers.size(); ++i) {
      const PlannedBarrier& b = pass.barriers[i];
      const Resource& r = resources_[pass.barrier_resources[i]];
      if (b.image) {
        VkImageMemoryBarrier2 ib{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
        ib.srcStageMask = b.src_stages;
        ib.srcAccessMask = b.src_access;
        ib.dstStageMask = b.dst_stages;
        ib.dstAccessMask = b.dst_access;
        ib.oldLayout = b.old_layout;
        ib.newLayout = b.new_layout;
        ib.srcQueueFamilyIndex = ib.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        ib.image = r.info.image;
        ib.subresourceRange = {r.info.aspect, 0, 1, 0, r.info.layers};
        images.push_back(ib);
      } else {
        VkBufferMemoryBarrier2 bb{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER_2};
        bb.srcStageMask = b.src_stages;
        bb.srcAccessMask = b.src_access;
        bb.dstStageMask = b.dst_stages;
        bb.dstAccessMask = b.dst_access;
        bb.srcQueueFamilyIndex = bb.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
        bb.buffer = r.buffer;
        bb.size = VK_WHOLE_SIZE;
        buffers.push_back(bb);
      }
    }
    if (!images.empty() || !buffers.empty()) {
      VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
      dep.imageMemoryBarrierCount = static_cast<std::uint32_t>(images.size());
      dep.pImageMemoryBarriers = images.data();
      dep.bufferMemoryBarrierCount = static_cast<std::uint32_t>(buffers.size());
      dep.pBufferMemoryBarriers = buffers.data();
      vkCmdPipelineBarrier2(cmd, &dep);
    }
    if (pass.record) {
      PassContext ctx(*this, p, cmd);
      pass.record(ctx);
    }
  }
}

const std::vector<PlannedBarrier>& RenderGraph::barriers_before(std::uint32_t pass) const {
  return passes_.at(pass).barriers;
}

std::vector<std::string> RenderGraph::pass_names() const {
  std::vector<std::string> names;
  for (const Pass& p : passes_) names.push_back(p.name);
  return names;
}

}  // namespace spatial::render
