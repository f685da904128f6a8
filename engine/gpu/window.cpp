#include "engine/gpu/window.h"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>
#include <cstdlib>

namespace spatial::gpu {

namespace {
int g_glfw_users = 0;
std::string g_glfw_error;

Result<void> init_glfw() {
  if (g_glfw_users++ > 0) return {};
  glfwSetErrorCallback([](int, const char* text) { g_glfw_error = text ? text : "?"; });
  if (!glfwInit()) {
    --g_glfw_users;
    const char* display = std::getenv("DISPLAY");
    return make_error("cannot open a window: GLFW failed to initialise (" + g_glfw_error + ")" +
                      (display ? std::string("; DISPLAY=") + display : std::string("; DISPLAY is not set")));
  }
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    --g_glfw_users;
    return make_error("cannot open a window: GLFW finds no Vulkan loader");
  }
  return {};
}
void release_glfw() {
  if (--g_glfw_users == 0) glfwTerminate();
}
}  // namespace

Result<std::unique_ptr<Window>> Window::create(const WindowOptions& options) {
  if (auto ok = init_glfw(); !ok) return ok.error();
  std::unique_ptr<Window> w(new Window());
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_VISIBLE, options.visible ? GLFW_TRUE : GLFW_FALSE);
  GLFWmonitor* monitor = nullptr;
  int width = static_cast<int>(options.width), height = static_cast<int>(options.height);
  if (options.fullscreen) {
    monitor = glfwGetPrimaryMonitor();
    if (!monitor) {
      release_glfw();
      return make_error("fullscreen requested but the display has no monitor");
    }
    const GLFWvidmode* mode = glfwGetVideoMode(monitor);
    width = mode->width;
    height = mode->height;
  }
  w->window_ = glfwCreateWindow(width, height, options.title.c_str(), monitor, nullptr);
  if (!w->window_) {
    release_glfw();
    return make_error("cannot create a " + std::to_string(width) + "x" + std::to_string(height) +
                      " window: " + g_glfw_error);
  }
  glfwSetWindowUserPointer(w->window_, w.get());
  w->last_poll_s_ = glfwGetTime();
  glfwSetFramebufferSizeCallback(w->window_, [](GLFWwindow* handle, int, int) {
    static_cast<Window*>(glfwGetWindowUserPointer(handle))->resized_ = true;
  });
  glfwSetScrollCallback(w->window_, [](GLFWwindow* handle, double, double dy) {
    static_cast<Window*>(glfwGetWindowUserPointer(handle))->wheel_ += dy;
  });
  glfwSetMouseButtonCallback(w->window_, [](GLFWwindow* handle, int button, int action, int) {
    if (button != GLFW_MOUSE_BUTTON_LEFT && button != GLFW_MOUSE_BUTTON_RIGHT) return;
    auto* self = static_cast<Window*>(glfwGetWindowUserPointer(handle));
    double x = 0.0, y = 0.0;
    glfwGetCursorPos(handle, &x, &y);
    if (self->button_events_.size() < 256) self->button_events_.push_back({button, action == GLFW_PRESS, x, y});
  });
  glfwSetKeyCallback(w->window_, [](GLFWwindow* handle, int key, int, int action, int mods) {
    if (action == GLFW_PRESS || action == GLFW_REPEAT)
      static_cast<Window*>(glfwGetWindowUserPointer(handle))->keys_.push_back({key, mods});
  });
  return w;
}

Window::~Window() {
  if (surface_ != VK_NULL_HANDLE) vkDestroySurfaceKHR(instance_, surface_, nullptr);
  if (window_) {
    glfwDestroyWindow(window_);
    release_glfw();
  }
}

std::vector<std::string> Window::required_instance_extensions() {
  std::vector<std::string> out;
  if (!init_glfw()) return out;
  std::uint32_t n = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&n);
  for (std::uint32_t i = 0; i < n; ++i) out.emplace_back(names[i]);
  release_glfw();
  return out;
}

std::function<bool(VkInstance, VkPhysicalDevice, std::uint32_t)> Window::present_check() {
  return [](VkInstance instance, VkPhysicalDevice physical, std::uint32_t family) {
    return glfwGetPhysicalDevicePresentationSupport(instance, physical, family) == GLFW_TRUE;
  };
}

Result<VkSurfaceKHR> Window::surface(Device& device) {
  if (surface_ != VK_NULL_HANDLE) return surface_;
  if (const VkResult r = glfwCreateWindowSurface(device.instance(), window_, nullptr, &surface_); r != VK_SUCCESS)
    return make_error(std::string("cannot create a Vulkan surface for the window: ") + result_name(r));
  instance_ = device.instance();
  VkBool32 supported = VK_FALSE;
  vkGetPhysicalDeviceSurfaceSupportKHR(device.physical(), device.queue_family(), surface_, &supported);
  if (!supported) return make_error("the chosen Vulkan device cannot present to this window");
  return surface_;
}

void Window::framebuffer_size(std::uint32_t& width, std::uint32_t& height) const {
  int w = 0, h = 0;
  glfwGetFramebufferSize(window_, &w, &h);
  width = static_cast<std::uint32_t>(std::max(w, 0));
  height = static_cast<std::uint32_t>(std::max(h, 0));
}

bool Window::should_close() const { return glfwWindowShouldClose(window_) == GLFW_TRUE; }
void Window::request_close() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::poll_events() {
  const std::size_t before = button_events_.size();
  glfwPollEvents();
  const double now = glfwGetTime();
  // The transitions of this poll happened since the last one: spread them over that time.
  const std::size_t n = button_events_.size() - before;
  const double since = std::max(last_poll_s_, now - 1.0);  // never further back than a second
  for (std::size_t k = 0; k < n; ++k)
    button_events_[before + k].at_s = since + (now - since) * double(k + 1) / double(n);
  last_poll_s_ = now;
}
bool Window::take_resized() { return std::exchange(resized_, false); }

PointerState Window::take_pointer() {
  PointerState p;
  glfwGetCursorPos(window_, &p.x, &p.y);
  glfwGetWindowSize(window_, &p.width, &p.height);
  if (!button_events_.empty()) {  // one transition per call, where it happened
    const ButtonEvent e = button_events_.front();
    button_events_.pop_front();
    (e.button == GLFW_MOUSE_BUTTON_LEFT ? left_ : right_) = e.pressed;
    p.x = e.x;
    p.y = e.y;
    p.button_age_s = std::max(0.0, glfwGetTime() - e.at_s);
  } else {
    left_ = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
    right_ = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT) == GLFW_PRESS;
  }
  p.left = left_;
  p.right = right_;
  p.shift =
      glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(window_, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS;
  p.space = glfwGetKey(window_, GLFW_KEY_SPACE) == GLFW_PRESS;
  p.wheel = std::exchange(wheel_, 0.0);
  return p;
}

std::vector<KeyPress> Window::take_keys() { return std::exchange(keys_, {}); }

bool Window::key_down(int key) const { return glfwGetKey(window_, key) == GLFW_PRESS; }

Result<std::unique_ptr<Swapchain>> Swapchain::create(Device& device, VkSurfaceKHR surface, std::uint32_t width,
                                                     std::uint32_t height, const SwapchainOptions& options) {
  std::unique_ptr<Swapchain> s(new Swapchain(device, surface, options));
  if (auto ok = s->build(width, height); !ok) return ok.error();
  return s;
}

Swapchain::~Swapchain() {
  device_->wait_idle();
  destroy_views();
  images_.clear();
  acquires_.clear();
  device_->wait_idle();  // the semaphores above were retired
  if (swapchain_ != VK_NULL_HANDLE) vkDestroySwapchainKHR(device_->handle(), swapchain_, nullptr);
}

void Swapchain::destroy_views() {
  for (Image& im : images_) {
    for (VkImageView v : im.layer_views) vkDestroyImageView(device_->handle(), v, nullptr);
    if (im.view != VK_NULL_HANDLE) vkDestroyImageView(device_->handle(), im.view, nullptr);
    im.layer_views.clear();
    im.view = VK_NULL_HANDLE;
  }
}

Result<void> Swapchain::build(std::uint32_t width, std::uint32_t height) {
  VkPhysicalDevice physical = device_->physical();
  VkSurfaceCapabilitiesKHR caps;
  SPATIAL_VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(physical, surface_, &caps));
  if (options_.quad_buffer && caps.maxImageArrayLayers < 2)
    return make_error(
        "quad-buffer stereo needs a window surface with 2 image layers, and this display's surface "
        "offers " +
        std::to_string(caps.maxImageArrayLayers) +
        " (use --stereo side-by-side, top-bottom or anaglyph, or a driver and display with stereo)");
  std::uint32_t n = 0;
  vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface_, &n, nullptr);
  std::vector<VkSurfaceFormatKHR> formats(n);
  vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface_, &n, formats.data());
  if (formats.empty()) return make_error("the window surface offers no formats (Xvfb must run at 24-bit depth)");
  VkSurfaceFormatKHR format = formats[0];
  for (const VkSurfaceFormatKHR& f : formats)
    if ((f.format == VK_FORMAT_B8G8R8A8_UNORM || f.format == VK_FORMAT_R8G8B8A8_UNORM) &&
        f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
      format = f;
      break;
    }
  VkPresentModeKHR mode = VK_PRESENT_MODE_FIFO_KHR;
  if (!options_.vsync) {
    vkGetPhysicalDeviceSurfacePresentModesKHR(physical, surface_, &n, nullptr);
    std::vector<VkPresentModeKHR> modes(n);
    vkGetPhysicalDeviceSurfacePresentModesKHR(physical, surface_, &n, modes.data());
    for (VkPresentModeKHR m : modes)
      if (m == VK_PRESENT_MODE_MAILBOX_KHR || (m == VK_PRESENT_MODE_IMMEDIATE_KHR && mode == VK_PRESENT_MODE_FIFO_KHR))
        mode = m;
  }
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {
    extent.width = std::clamp(width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (extent.width == 0 || extent.height == 0) return make_error("the window has no area (minimised)");
  capture_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT) != 0;
  transfer_dst_ = (caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT) != 0;
  VkSwapchainCreateInfoKHR info{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  info.surface = surface_;
  info.minImageCount = std::max(caps.minImageCount, 2u);
  if (caps.maxImageCount > 0) info.minImageCount = std::min(info.minImageCount + 1, caps.maxImageCount);
  info.imageFormat = format.format;
  info.imageColorSpace = format.colorSpace;
  info.imageExtent = extent;
  info.imageArrayLayers = options_.quad_buffer ? 2 : 1;
  info.imageUsage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
                    (capture_ ? VkImageUsageFlags{VK_IMAGE_USAGE_TRANSFER_SRC_BIT} : VkImageUsageFlags{0}) |
                    (transfer_dst_ ? VkImageUsageFlags{VK_IMAGE_USAGE_TRANSFER_DST_BIT} : VkImageUsageFlags{0});
  info.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.preTransform = caps.currentTransform;
  info.compositeAlpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  info.presentMode = mode;
  info.clipped = VK_TRUE;
  info.oldSwapchain = swapchain_;
  VkSwapchainKHR created = VK_NULL_HANDLE;
  if (const VkResult r = vkCreateSwapchainKHR(device_->handle(), &info, nullptr, &created); r != VK_SUCCESS)
    return make_error(std::string("cannot create the swapchain: ") + result_name(r));
  if (swapchain_ != VK_NULL_HANDLE) {
    device_->wait_idle();
    destroy_views();
    vkDestroySwapchainKHR(device_->handle(), swapchain_, nullptr);
  }
  swapchain_ = created;
  format_ = format.format;
  width_ = extent.width;
  height_ = extent.height;
  vkGetSwapchainImagesKHR(device_->handle(), swapchain_, &n, nullptr);
  std::vector<VkImage> images(n);
  vkGetSwapchainImagesKHR(device_->handle(), swapchain_, &n, images.data());
  images_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    Image& im = images_[i];
    im.image = images[i];
    VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vi.image = im.image;
    vi.viewType = VK_IMAGE_VIEW_TYPE_2D_ARRAY;
    vi.format = format_;
    vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, layers()};
    SPATIAL_VK_CHECK(vkCreateImageView(device_->handle(), &vi, nullptr, &im.view));
    for (std::uint32_t l = 0; l < layers(); ++l) {
      vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
      vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, l, 1};
      VkImageView v = VK_NULL_HANDLE;
      SPATIAL_VK_CHECK(vkCreateImageView(device_->handle(), &vi, nullptr, &v));
      im.layer_views.push_back(v);
    }
    if (!im.rendered) {
      VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
      VkSemaphore sem = VK_NULL_HANDLE;
      SPATIAL_VK_CHECK(vkCreateSemaphore(device_->handle(), &si, nullptr, &sem));
      im.rendered = Semaphore(*device_, sem);
    }
  }
  while (acquires_.size() < n + 1) {
    VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    VkSemaphore sem = VK_NULL_HANDLE;
    SPATIAL_VK_CHECK(vkCreateSemaphore(device_->handle(), &si, nullptr, &sem));
    acquires_.push_back({Semaphore(*device_, sem), 0});
  }
  return {};
}

Result<void> Swapchain::recreate(std::uint32_t width, std::uint32_t height) {
  device_->wait_idle();
  return build(width, height);
}

Result<SwapchainStatus> Swapchain::acquire(AcquiredImage& out) {
  Acquire& a = acquires_[next_acquire_];
  if (a.serial) device_->wait_serial(a.serial);  // the submission that waited on it has run
  std::uint32_t index = 0;
  const VkResult r =
      vkAcquireNextImageKHR(device_->handle(), swapchain_, UINT64_MAX, a.semaphore.get(), VK_NULL_HANDLE, &index);
  if (r == VK_ERROR_OUT_OF_DATE_KHR) return SwapchainStatus::OutOfDate;
  if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR)
    return make_error(std::string("cannot acquire a swapchain image: ") + result_name(r));
  last_acquire_ = next_acquire_;
  next_acquire_ = (next_acquire_ + 1) % acquires_.size();
  const Image& im = images_[index];
  out.index = index;
  out.image = im.image;
  out.view = im.view;
  out.layer_views = im.layer_views;
  out.acquired = a.semaphore.get();
  out.rendered = im.rendered.get();
  return SwapchainStatus::Ok;
}

Result<SwapchainStatus> Swapchain::present(const AcquiredImage& image, std::uint64_t serial) {
  acquires_[last_acquire_].serial = serial;
  VkPresentInfoKHR info{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  info.waitSemaphoreCount = 1;
  info.pWaitSemaphores = &image.rendered;
  info.swapchainCount = 1;
  info.pSwapchains = &swapchain_;
  info.pImageIndices = &image.index;
  const VkResult r = vkQueuePresentKHR(device_->queue(), &info);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) return SwapchainStatus::OutOfDate;
  if (r != VK_SUCCESS) return make_error(std::string("cannot present: ") + result_name(r));
  return SwapchainStatus::Ok;
}

}  // namespace spatial::gpu
