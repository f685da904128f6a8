#pragma once
// RenderGraph: the GPU passes of one frame, each declaring what it reads and
// writes; image layouts and pipeline barriers are derived from those
// declarations (the Frostbite / Granite frame-graph idea, on Vulkan 1.3's
// synchronization2 and dynamic rendering).
//
//   RenderGraph graph;
//   auto color = graph.import_image("eye_color", color_target, &color_state);
//   auto out = graph.import_image("output", output_image, &output_state);
//   graph.add_pass("scene", [&](PassContext& ctx) { ... ctx.image(color) ... })
//        .use(color, Use::ColorWrite).use(depth, Use::DepthWrite).use(segments, Use::VertexRead);
//   graph.add_pass("composite", ...).use(color, Use::Sampled).use(out, Use::ColorWrite);
//   if (auto ok = graph.compile(); !ok) ...;   // reads of never-written data are refused, naming pass and resource
//   graph.execute(cmd);
//
// Passes run in the order they were added; a pass may only read what an
// earlier pass wrote or what was imported with contents. Imported resources
// carry a ResourceState owned by whoever owns the resource, so their last use
// in one frame orders the first use in the next (write-after-read across
// frames included). A pass's record function reaches resources only through
// PassContext, which refuses (contract violation naming the pass and the
// resource) any resource the pass did not declare.
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "engine/gpu/vk.h"

namespace spatial::render {

enum class Use : std::uint8_t {
  ColorWrite,   // colour attachment (read-modify-write when blending)
  DepthWrite,   // depth attachment, tested and written
  Sampled,      // sampled in a fragment shader
  TransferSrc,  // copy source
  TransferDst,  // copy destination
  VertexRead,   // vertex/instance attributes
  StorageRead,  // storage buffer read by vertex shaders
  IndexRead,
  UniformRead,  // uniform buffer in vertex and fragment shaders
  HostRead,     // read by the CPU after the frame's serial completed
  Present,      // handed to the presentation engine
};
const char* to_string(Use use);

// The last use of a resource, kept by its owner across frames.
struct ResourceState {
  VkImageLayout layout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags2 write_stages = 0;
  VkAccessFlags2 write_access = 0;
  VkPipelineStageFlags2 read_stages = 0;      // reads since the last write
  VkPipelineStageFlags2 visible_stages = 0;   // stages the last write was made visible to
  VkAccessFlags2 visible_access = 0;
  bool has_contents = false;
};

struct GraphImage {
  std::uint32_t id = UINT32_MAX;
};
struct GraphBuffer {
  std::uint32_t id = UINT32_MAX;
};

// One planned barrier (also what tests inspect).
struct PlannedBarrier {
  std::string resource;
  bool image = true;
  VkPipelineStageFlags2 src_stages = 0, dst_stages = 0;
  VkAccessFlags2 src_access = 0, dst_access = 0;
  VkImageLayout old_layout = VK_IMAGE_LAYOUT_UNDEFINED, new_layout = VK_IMAGE_LAYOUT_UNDEFINED;
};

class RenderGraph;

class PassContext {
 public:
  [[nodiscard]] VkCommandBuffer cmd() const { return cmd_; }
  [[nodiscard]] VkImage image(GraphImage handle) const;
  // The 2D-array view over every layer, or one layer's 2D view.
  [[nodiscard]] VkImageView view(GraphImage handle) const;
  [[nodiscard]] VkImageView layer_view(GraphImage handle, std::uint32_t layer) const;
  [[nodiscard]] VkBuffer buffer(GraphBuffer handle) const;
  [[nodiscard]] const std::string& pass_name() const;

 private:
  friend class RenderGraph;
  PassContext(const RenderGraph& graph, std::uint32_t pass, VkCommandBuffer cmd)
      : graph_(&graph), pass_(pass), cmd_(cmd) {}
  void require(bool image, std::uint32_t id) const;
  const RenderGraph* graph_;
  std::uint32_t pass_;
  VkCommandBuffer cmd_;
};

using PassFn = std::function<void(PassContext&)>;

class RenderGraph {
 public:
  struct ImageInfo {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;               // all layers
    std::vector<VkImageView> layer_views;            // one per layer (may be empty)
    VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
    std::uint32_t layers = 1;
  };

  class PassBuilder {
   public:
    PassBuilder& use(GraphImage image, Use use);
    PassBuilder& use(GraphBuffer buffer, Use use);

   private:
    friend class RenderGraph;
    PassBuilder(RenderGraph& graph, std::uint32_t pass) : graph_(&graph), pass_(pass) {}
    RenderGraph* graph_;
    std::uint32_t pass_;
  };

  GraphImage import_image(std::string name, ImageInfo info, ResourceState* state);
  GraphBuffer import_buffer(std::string name, VkBuffer buffer, ResourceState* state);
  PassBuilder add_pass(std::string name, PassFn record);

  // Checks the declarations and plans the barriers, advancing the imported
  // ResourceStates to their state after this frame (so execute() must follow).
  // Errors name the pass and resource.
  Result<void> compile();
  // Records every pass with its barriers. Precondition: compile() succeeded.
  void execute(VkCommandBuffer cmd);

  [[nodiscard]] const std::vector<PlannedBarrier>& barriers_before(std::uint32_t pass) const;
  [[nodiscard]] std::size_t pass_count() const { return passes_.size(); }
  [[nodiscard]] std::vector<std::string> pass_names() const;

 private:
  friend class PassContext;
  struct Resource {
    std::string name;
    bool image = true;
    ImageInfo info;
    VkBuffer buffer = VK_NULL_HANDLE;
    ResourceState* state = nullptr;  // persistent; updated by compile()
  };
  struct Declared {
    bool image = true;
    std::uint32_t id = 0;
    Use use = Use::Sampled;
  };
  struct Pass {
    std::string name;
    PassFn record;
    std::vector<Declared> uses;
    std::vector<PlannedBarrier> barriers;
    std::vector<std::uint32_t> barrier_resources;
  };
  std::vector<Resource> resources_;
  std::vector<Pass> passes_;
  bool compiled_ = false;
};

}  // namespace spatial::render
