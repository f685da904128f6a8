#include "engine/render/window_presenter.h"

namespace spatial::render {

Result<std::unique_ptr<WindowPresenter>> WindowPresenter::create(gpu::Device& device, gpu::Window& window,
                                                                 SceneRenderer& renderer,
                                                                 const PresenterOptions& options, std::string* notice) {
  std::unique_ptr<WindowPresenter> p(new WindowPresenter());
  p->device_ = &device;
  p->window_ = &window;
  p->renderer_ = &renderer;
  p->options_ = options;
  p->output_ = options.output;
  auto surface = window.surface(device);
  if (!surface) return surface.error();
  std::uint32_t w = 0, h = 0;
  window.framebuffer_size(w, h);
  gpu::SwapchainOptions so;
  so.vsync = options.vsync;
  so.quad_buffer = options.output == StereoOutput::QuadBuffer;
  auto swapchain = gpu::Swapchain::create(device, *surface, w, h, so);
  if (!swapchain && so.quad_buffer) {
    if (notice) *notice = swapchain.error().message + "; showing side-by-side instead";
    p->output_ = StereoOutput::SideBySide;
    so.quad_buffer = false;
    swapchain = gpu::Swapchain::create(device, *surface, w, h, so);
  }
  if (!swapchain) return swapchain.error();
  p->swapchain_ = std::move(*swapchain);
  if (options.capture && !p->swapchain_->can_capture())
    return make_error("window capture asked for, but the surface's images cannot be copied (no TRANSFER_SRC usage)");
  return p;
}

WindowPresenter::~WindowPresenter() {
  if (device_) device_->wait_idle();
}

Result<void> WindowPresenter::ensure_capture_buffer() {
  const VkDeviceSize bytes = VkDeviceSize(swapchain_->width()) * swapchain_->height() * 4 * swapchain_->layers();
  if (capture_ && capture_.size() >= bytes) return {};
  auto b = gpu::Buffer::create(*device_, bytes, VK_BUFFER_USAGE_TRANSFER_DST_BIT, gpu::MemoryUsage::Readback,
                               "window capture");
  if (!b) return b.error();
  capture_ = std::move(*b);
  capture_state_ = {};
  return {};
}

Result<FrameStats> WindowPresenter::draw(GeometryStore& store, const StereoViews& views) {
  std::uint32_t w = 0, h = 0;
  window_->framebuffer_size(w, h);
  if (w == 0 || h == 0) return FrameStats{};
  if (window_->take_resized() || w != swapchain_->width() || h != swapchain_->height())
    if (auto ok = swapchain_->recreate(w, h); !ok) return ok.error();
  gpu::AcquiredImage image;
  for (int attempt = 0;; ++attempt) {
    auto status = swapchain_->acquire(image);
    if (!status) return status.error();
    if (*status == gpu::SwapchainStatus::Ok) break;
    if (attempt == 3) return make_error("the swapchain stays out of date after 3 rebuilds");
    if (auto ok = swapchain_->recreate(w, h); !ok) return ok.error();
  }
  if (image_states_.size() != swapchain_->image_count()) image_states_.assign(swapchain_->image_count(), {});
  ResourceState& state = image_states_[image.index];
  // Whatever the image held is discarded; the acquire semaphore is waited at
  // colour-attachment output, which the first barrier's source stage names.
  state = {};
  state.write_stages = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;

  const std::uint32_t sw = swapchain_->width(), sh = swapchain_->height();
  const EyeSize eye = eye_size_for(output_, sw, sh);
  const std::uint32_t eye_w = eye.width, eye_h = eye.height;
  const OutputLayout layout = output_layout(output_, eye_w, eye_h);

  FrameTarget target;
  target.image.image = image.image;
  target.image.view = image.view;
  target.image.layer_views = image.layer_views;
  target.image.layers = swapchain_->layers();
  target.width = layout.width;
  target.height = layout.height;
  target.format = swapchain_->format();
  target.state = &state;
  target.present = true;
  target.transfer_dst = swapchain_->accepts_transfers() && renderer_->options().transfer_composite;
  target.wait = image.acquired;
  target.signal = image.rendered;
  if (options_.capture) {
    if (auto ok = ensure_capture_buffer(); !ok) return ok.error();
    target.readback = capture_.handle();
    target.readback_state = &capture_state_;
  }
  auto stats = renderer_->render(store, views, output_, eye_w, eye_h, target);
  if (!stats) return stats.error();
  last_serial_ = stats->serial;
  auto presented = swapchain_->present(image, stats->serial);
  if (!presented) return presented.error();
  if (*presented == gpu::SwapchainStatus::OutOfDate) window_->take_resized(), (void)swapchain_->recreate(w, h);
  return *stats;
}

Result<RgbaImage> WindowPresenter::last_capture() {
  if (!options_.capture || !capture_) return make_error("no capture: the presenter was made without capture, or drew nothing");
  device_->wait_serial(last_serial_);
  RgbaImage image;
  image.width = swapchain_->width();
  image.height = swapchain_->height() * swapchain_->layers();
  const auto* src = static_cast<const std::uint8_t*>(capture_.mapped());
  image.pixels.assign(src, src + std::size_t(image.width) * image.height * 4);
  if (swapchain_->format() == VK_FORMAT_B8G8R8A8_UNORM || swapchain_->format() == VK_FORMAT_B8G8R8A8_SRGB)
    for (std::size_t p = 0; p < image.pixels.size(); p += 4) std::swap(image.pixels[p], image.pixels[p + 2]);
  return image;
}

}  // namespace spatial::render
