#pragma once
// WindowPresenter: SceneRenderer frames in a GLFW window's swapchain, with
// resize and out-of-date handling, and the quad-buffer fallback.
//
// Eye images take the window's size in the chosen layout (side-by-side: half
// the width each, ...). Quad-buffer needs a surface offering 2 image layers;
// where it has only one (X11 without a stereo visual, Xvfb) the presenter
// says so in `notice` and shows side-by-side instead.
#include <memory>
#include <string>

#include "engine/gpu/window.h"
#include "engine/render/scene_renderer.h"

namespace spatial::render {

struct PresenterOptions {
  StereoOutput output = StereoOutput::SideBySide;
  bool vsync = true;
  bool capture = false;  // keep a copy of every frame readable by last_capture() (tests, screenshots)
};

class WindowPresenter {
 public:
  static Result<std::unique_ptr<WindowPresenter>> create(gpu::Device& device, gpu::Window& window,
                                                         SceneRenderer& renderer, const PresenterOptions& options,
                                                         std::string* notice = nullptr);
  ~WindowPresenter();

  // Draws and presents one frame (skips while the window has no area).
  Result<FrameStats> draw(GeometryStore& store, const StereoViews& views);
  [[nodiscard]] StereoOutput output() const { return output_; }
  [[nodiscard]] const gpu::Swapchain& swapchain() const { return *swapchain_; }
  [[nodiscard]] SceneRenderer& renderer() { return *renderer_; }
  // The last frame drawn, as RGBA (capture must be on); waits for it.
  Result<RgbaImage> last_capture();

 private:
  WindowPresenter() = default;
  Result<void> ensure_capture_buffer();
  gpu::Device* device_ = nullptr;
  gpu::Window* window_ = nullptr;
  SceneRenderer* renderer_ = nullptr;
  PresenterOptions options_;
  StereoOutput output_ = StereoOutput::SideBySide;
  std::unique_ptr<gpu::Swapchain> swapchain_;
  std::vector<ResourceState> image_states_;
  gpu::Buffer capture_;
  ResourceState capture_state_;
  std::uint64_t last_serial_ = 0;
};

}  // namespace spatial::render
