#pragma once
// SceneRenderer: draws a GeometryStore in the eye views and composes the
// chosen stereo output, on a gpu::Device.
//
// One frame is a RenderGraph of passes:
//   upload     copies the store's changed ranges from this frame's staging
//              buffer into the persistent GPU pools (only what changed)
//   scene      both eyes in one multiview pass into the 2-layer eye target,
//              or one rendering per eye (StereoPath::PerEye), or the mono view
//   composite  the eye layers into the output layout (side-by-side, ...)
//   readback   (offscreen only) the output into a host buffer
// Barriers and layouts come from the passes' declarations.
//
// Frames in flight: frames_in_flight slots, each with its command buffer,
// staging and uniform buffers; a slot is reused after the GPU finished it.
// Contract: one thread drives a renderer; the device outlives it.
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include <glm/vec4.hpp>

#include "engine/core/result.h"
#include "engine/gpu/device.h"
#include "engine/render/geometry_store.h"
#include "engine/render/image_io.h"
#include "engine/render/render_graph.h"
#include "engine/render/stereo_output.h"
#include "engine/render/stereo_projection.h"

namespace spatial::render {

struct RendererOptions {
  StereoPath path = StereoPath::Auto;
  glm::vec4 clear_color{0.92f, 0.93f, 0.95f, 1.0f};
  float min_radius_px = 0.75f;   // lines and points never get thinner than this
  float zebra_stripes = 14.0f;   // stripes over the half circle of reflected elevations
  // Anti-aliasing: multisampled scene rendering resolved into the eye images
  // (1 = off). The device's largest supported count not above this is used
  // (samples()); opaque tubes add alpha-to-coverage on their outlines.
  std::uint32_t samples = 4;
  std::uint32_t frames_in_flight = 2;
  // Compose stereo layouts by copies/blits where the target allows (false: always the shader pass).
  bool transfer_composite = true;
};

// Where the composite pass writes: an offscreen image or a swapchain image.
struct FrameTarget {
  RenderGraph::ImageInfo image;
  std::uint32_t width = 0, height = 0;
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  ResourceState* state = nullptr;
  bool present = false;                      // end in PRESENT_SRC
  bool transfer_dst = false;                 // made with TRANSFER_DST: composed by copies/blits where possible
  VkSemaphore wait = VK_NULL_HANDLE;         // e.g. image acquired
  VkSemaphore signal = VK_NULL_HANDLE;       // e.g. ready to present
  // Optional: the output is also copied here (every layer, tightly packed
  // RGBA rows), readable by the host once the frame's serial completed.
  VkBuffer readback = VK_NULL_HANDLE;
  ResourceState* readback_state = nullptr;
};

struct FrameStats {
  std::uint64_t uploaded_bytes = 0;
  std::uint64_t segment_instances = 0;  // drawn instances (including empty slots)
  std::uint32_t mesh_draws = 0;
  std::uint32_t scene_renderings = 0;   // 1 with multiview, 2 per eye
  std::uint64_t serial = 0;             // the submission's serial
};

class SceneRenderer {
 public:
  static Result<std::unique_ptr<SceneRenderer>> create(gpu::Device& device, const RendererOptions& options = {});
  ~SceneRenderer();
  SceneRenderer(const SceneRenderer&) = delete;
  SceneRenderer& operator=(const SceneRenderer&) = delete;

  // Renders one frame into `target` and submits it. Eye images are eye_width x eye_height.
  Result<FrameStats> render(GeometryStore& store, const StereoViews& views, StereoOutput output,
                            std::uint32_t eye_width, std::uint32_t eye_height, const FrameTarget& target);

  // Renders offscreen and reads the output back (waits for the GPU). The
  // quad-buffer output comes back as the left layer above the right one.
  // read_back = false renders and waits but returns an empty image (benchmarks).
  Result<RgbaImage> render_image(GeometryStore& store, const StereoViews& views, StereoOutput output,
                                 std::uint32_t eye_width, std::uint32_t eye_height, FrameStats* stats = nullptr,
                                 bool read_back = true);

  // Reflection lines per half circle of reflected elevations (Material::Zebra), from the next frame.
  void set_zebra_stripes(float stripes) { options_.zebra_stripes = stripes; }
  // Auto resolves against the device (see StereoPath).
  void set_path(StereoPath path);
  [[nodiscard]] StereoPath path() const { return options_.path; }
  [[nodiscard]] const RendererOptions& options() const { return options_; }
  // The scene's sample count in use (1: no anti-aliasing).
  [[nodiscard]] std::uint32_t samples() const;
  [[nodiscard]] gpu::Device& device() { return *device_; }
  // The passes of the last frame, in order (for logs and tests).
  [[nodiscard]] const std::vector<std::string>& last_passes() const { return last_passes_; }

 private:
  struct Impl;
  SceneRenderer(gpu::Device& device, const RendererOptions& options);
  gpu::Device* device_;
  RendererOptions options_;
  std::unique_ptr<Impl> impl_;
  std::vector<std::string> last_passes_;
};

}  // namespace spatial::render
