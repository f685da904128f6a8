#pragma once
// gpu::Device: the Vulkan instance, the chosen physical device, the logical
// device with one graphics queue, memory, deferred destruction and
// validation, owned together.
//
//   auto device = gpu::Device::create({.validation = true});
//   if (!device) { print(device.error().message); return 1; }   // no device, missing feature: a value
//
// Submission: every submit() signals the device's timeline semaphore with the
// next serial. Objects destroyed while serial S is being recorded are retired
// to the RetireQueue and destroyed once the GPU has completed S (begin_frame()
// and wait_idle() collect them). Requires Vulkan 1.3 (dynamic rendering,
// synchronization2, timeline semaphores, multiview).
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "engine/gpu/memory.h"
#include "engine/gpu/retire_queue.h"
#include "engine/gpu/vk.h"

namespace spatial::gpu {

struct DeviceOptions {
  // The Khronos validation layer, with synchronization validation. When
  // requested and missing, create() fails (tests must not run unvalidated).
  bool validation = false;
  // Only software (CPU) devices; also set by SPATIAL_GPU=software.
  bool force_software = false;
  // Instance extensions a window system needs (from glfwGetRequiredInstanceExtensions).
  std::vector<std::string> instance_extensions;
  // Adds VK_KHR_swapchain and requires a queue that can present to `present_check`.
  bool want_swapchain = false;
  std::function<bool(VkInstance, VkPhysicalDevice, std::uint32_t queue_family)> present_check;
};

struct DeviceInfo {
  std::string name;
  std::string kind;         // "discrete GPU", "CPU (software)", ...
  std::string driver_name;  // e.g. "llvmpipe"
  std::string driver_info;  // e.g. "Mesa 22.3.6 (LLVM 15.0.6)"
  std::uint32_t api_version = 0;
  std::uint32_t max_multiview_views = 0;
  float max_line_width = 1.0f;
  bool software = false;
  [[nodiscard]] std::string summary() const;  // one line for logs
};

struct ValidationMessage {
  bool error = false;  // else a warning
  std::string text;
};

// Validation messages of type VALIDATION (or PERFORMANCE) with severity
// warning or error; thread-safe. (Loader GENERAL messages are ignored.)
class ValidationLog {
 public:
  void add(ValidationMessage m);
  [[nodiscard]] std::size_t count() const;
  [[nodiscard]] std::vector<ValidationMessage> messages() const;
  void clear();

 private:
  mutable std::mutex mutex_;
  std::vector<ValidationMessage> messages_;
};

// Semaphores a submission waits on and signals besides the device's timeline.
struct SubmitSync {
  VkSemaphore wait = VK_NULL_HANDLE;  // binary, e.g. swapchain image acquired
  VkPipelineStageFlags2 wait_stage = VK_PIPELINE_STAGE_2_COLOR_ATTACHMENT_OUTPUT_BIT;
  VkSemaphore signal = VK_NULL_HANDLE;  // binary, e.g. ready to present
};

class Device {
 public:
  static Result<std::unique_ptr<Device>> create(const DeviceOptions& options);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  [[nodiscard]] VkInstance instance() const { return instance_; }
  [[nodiscard]] VkPhysicalDevice physical() const { return physical_; }
  [[nodiscard]] VkDevice handle() const { return device_; }
  [[nodiscard]] VkQueue queue() const { return queue_; }
  [[nodiscard]] std::uint32_t queue_family() const { return queue_family_; }
  [[nodiscard]] const DeviceInfo& info() const { return info_; }
  [[nodiscard]] MemoryAllocator& memory() { return *memory_; }
  [[nodiscard]] RetireQueue& retire_queue() { return retire_; }
  [[nodiscard]] ValidationLog& validation() { return validation_log_; }
  [[nodiscard]] bool validation_enabled() const { return messenger_ != VK_NULL_HANDLE; }

  // Submits and returns the serial the timeline reaches when it completes.
  std::uint64_t submit(VkCommandBuffer commands, const SubmitSync& sync = {});
  [[nodiscard]] std::uint64_t completed_serial() const;
  void wait_serial(std::uint64_t serial);
  // Waits for the queue, then destroys everything retired.
  void wait_idle();
  // Destroys what the GPU is done with.
  void collect_retired();

  // Records commands into a one-off command buffer, submits and waits (set-up, tests).
  void run_now(const std::function<void(VkCommandBuffer)>& record);

  // A name for RenderDoc / validation messages.
  void set_name(VkObjectType type, std::uint64_t handle, const std::string& name);

 private:
  Device() = default;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  std::uint32_t queue_family_ = 0;
  VkSemaphore timeline_ = VK_NULL_HANDLE;
  VkCommandPool one_off_pool_ = VK_NULL_HANDLE;
  std::uint64_t submitted_ = 0;
  DeviceInfo info_;
  std::unique_ptr<MemoryAllocator> memory_;
  RetireQueue retire_;
  ValidationLog validation_log_;
  PFN_vkSetDebugUtilsObjectNameEXT set_object_name_ = nullptr;
  std::mutex queue_mutex_;
};

}  // namespace spatial::gpu
