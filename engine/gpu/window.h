#pragma once
// A GLFW window with a Vulkan surface and its swapchain.
//
//   auto window = gpu::Window::create({.title = "Spatial Sketch", .width = 1280, .height = 720});
//   gpu::DeviceOptions options;
//   options.instance_extensions = gpu::Window::required_instance_extensions();
//   options.want_swapchain = true;
//   options.present_check = gpu::Window::present_check();
//   auto device = gpu::Device::create(options);
//   auto swapchain = gpu::Swapchain::create(*device, (*window)->surface(*device), size, {...});
//
// Contract: a Window whose surface was made is destroyed before the Device.
// GLFW on Debian 12 is an X11 build: a DISPLAY is needed (Xvfb in tests).
// Expected failures (no display, no surface support, quad-buffer not offered
// by the surface, out-of-date swapchain) come back as values.
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "engine/gpu/device.h"
#include "engine/gpu/resources.h"

struct GLFWwindow;

namespace spatial::gpu {

struct WindowOptions {
  std::string title = "Spatial Sketch";
  std::uint32_t width = 1280, height = 720;
  bool fullscreen = false;  // on the primary monitor, at its mode (the wall)
  bool visible = true;
};

// The mouse over the window, for the desktop pen (engine/input/desktop_pen.h).
struct PointerState {
  double x = 0.0, y = 0.0;  // window pixels, origin top-left
  int width = 1, height = 1;
  bool left = false, right = false, shift = false, space = false;
  double wheel = 0.0;  // notches since the last take_pointer()
  // How long ago the button transition reported here happened (seconds; 0 when
  // none is): under a loaded frame rate the transitions queue up and come one
  // per call, later than they happened (take_pointer()).
  double button_age_s = 0.0;
};

// A key press (GLFW key code and modifier bits), in the order they came.
struct KeyPress {
  int key = 0;
  int mods = 0;
};

class Window {
 public:
  static Result<std::unique_ptr<Window>> create(const WindowOptions& options);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  static std::vector<std::string> required_instance_extensions();
  static std::function<bool(VkInstance, VkPhysicalDevice, std::uint32_t)> present_check();

  // The surface for this window on `device`'s instance (made once).
  Result<VkSurfaceKHR> surface(Device& device);
  [[nodiscard]] GLFWwindow* handle() const { return window_; }
  // The framebuffer size in pixels (0 x 0 while minimised).
  void framebuffer_size(std::uint32_t& width, std::uint32_t& height) const;
  [[nodiscard]] bool should_close() const;
  void request_close();
  void poll_events();
  // True once after the framebuffer was resized.
  bool take_resized();
  // The pointer now (the wheel since the last call). Button presses and
  // releases come one per call, in order, each with the cursor where it
  // happened and its age: a click made between two calls (a loaded frame
  // rate) is reported pressed, then released, so it still counts; none is
  // lost. GLFW gives no event times, so the transitions that one
  // poll_events() receives are spread evenly over the time since the
  // previous poll (the last at the poll): a double-click made within one
  // slow frame keeps its two presses close in time and is still one.
  PointerState take_pointer();
  // The keys pressed since the last call.
  std::vector<KeyPress> take_keys();
  // Whether a key (GLFW_KEY_*) is held now.
  bool key_down(int key) const;

 private:
  Window() = default;
  GLFWwindow* window_ = nullptr;
  struct ButtonEvent {
    int button;  // GLFW_MOUSE_BUTTON_LEFT or _RIGHT
    bool pressed;
    double x, y;
    double at_s = 0.0;  // glfwGetTime() when it happened (estimated: poll_events())
  };
  double last_poll_s_ = 0.0;  // glfwGetTime() at the last poll_events()
  std::deque<ButtonEvent> button_events_;  // since the last take_pointer(), oldest first
  bool left_ = false, right_ = false;      // the buttons as last reported
  VkInstance instance_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  bool resized_ = false;
  double wheel_ = 0.0;
  std::vector<KeyPress> keys_;
};

struct SwapchainOptions {
  bool quad_buffer = false;  // imageArrayLayers = 2 (left, right) for active stereo
  bool vsync = true;         // FIFO; else MAILBOX / IMMEDIATE when offered
};

struct AcquiredImage {
  std::uint32_t index = 0;
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;      // every layer
  std::vector<VkImageView> layer_views;   // one per layer
  VkSemaphore acquired = VK_NULL_HANDLE;  // the submit waits on it
  VkSemaphore rendered = VK_NULL_HANDLE;  // the submit signals it, present waits on it
};

enum class SwapchainStatus : std::uint8_t { Ok, OutOfDate };

class Swapchain {
 public:
  static Result<std::unique_ptr<Swapchain>> create(Device& device, VkSurfaceKHR surface, std::uint32_t width,
                                                   std::uint32_t height, const SwapchainOptions& options);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Recreates for a new size (after a resize or an out-of-date result).
  Result<void> recreate(std::uint32_t width, std::uint32_t height);
  // OutOfDate: recreate and try again. `serial_done` is what the previous use
  // of this frame's acquire semaphore was submitted as (waited for first).
  Result<SwapchainStatus> acquire(AcquiredImage& out);
  // After the frame using `image` was submitted as `serial`.
  Result<SwapchainStatus> present(const AcquiredImage& image, std::uint64_t serial);

  [[nodiscard]] VkFormat format() const { return format_; }
  [[nodiscard]] std::uint32_t width() const { return width_; }
  [[nodiscard]] std::uint32_t height() const { return height_; }
  [[nodiscard]] std::uint32_t layers() const { return options_.quad_buffer ? 2 : 1; }
  [[nodiscard]] std::size_t image_count() const { return images_.size(); }
  [[nodiscard]] bool can_capture() const { return capture_; }             // images allow TRANSFER_SRC
  [[nodiscard]] bool accepts_transfers() const { return transfer_dst_; }  // images allow TRANSFER_DST

 private:
  Swapchain(Device& device, VkSurfaceKHR surface, const SwapchainOptions& options)
      : device_(&device), surface_(surface), options_(options) {}
  Result<void> build(std::uint32_t width, std::uint32_t height);
  void destroy_views();
  struct Image {
    VkImage image = VK_NULL_HANDLE;
    VkImageView view = VK_NULL_HANDLE;
    std::vector<VkImageView> layer_views;
    Semaphore rendered;
  };
  struct Acquire {
    Semaphore semaphore;
    std::uint64_t serial = 0;  // the submission that waited on it
  };
  Device* device_;
  VkSurfaceKHR surface_;
  SwapchainOptions options_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  std::uint32_t width_ = 0, height_ = 0;
  bool capture_ = false;
  bool transfer_dst_ = false;
  std::vector<Image> images_;
  std::vector<Acquire> acquires_;
  std::size_t next_acquire_ = 0;
  std::size_t last_acquire_ = 0;
};

}  // namespace spatial::gpu
