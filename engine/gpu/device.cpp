#include "engine/gpu/device.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "engine/gpu/device_chooser.h"

namespace spatial::gpu {

const char* result_name(VkResult r) {
  switch (r) {
#define SPATIAL_VK_CASE(x) \
  case x: return #x;
    SPATIAL_VK_CASE(VK_SUCCESS)
    SPATIAL_VK_CASE(VK_NOT_READY)
    SPATIAL_VK_CASE(VK_TIMEOUT)
    SPATIAL_VK_CASE(VK_INCOMPLETE)
    SPATIAL_VK_CASE(VK_SUBOPTIMAL_KHR)
    SPATIAL_VK_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    SPATIAL_VK_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    SPATIAL_VK_CASE(VK_ERROR_INITIALIZATION_FAILED)
    SPATIAL_VK_CASE(VK_ERROR_DEVICE_LOST)
    SPATIAL_VK_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    SPATIAL_VK_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    SPATIAL_VK_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    SPATIAL_VK_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    SPATIAL_VK_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    SPATIAL_VK_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    SPATIAL_VK_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    SPATIAL_VK_CASE(VK_ERROR_SURFACE_LOST_KHR)
    SPATIAL_VK_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    SPATIAL_VK_CASE(VK_ERROR_OUT_OF_DATE_KHR)
#undef SPATIAL_VK_CASE
    default: return "VkResult(other)";
  }
}

std::string DeviceInfo::summary() const {
  return name + " [" + kind + "], driver " + driver_name + " (" + driver_info + "), Vulkan " +
         std::to_string(api_version >> 22) + "." + std::to_string((api_version >> 12) & 0x3ff) + "." +
         std::to_string(api_version & 0xfff);
}

void ValidationLog::add(ValidationMessage m) {
  std::lock_guard lock(mutex_);
  messages_.push_back(std::move(m));
}
std::size_t ValidationLog::count() const {
  std::lock_guard lock(mutex_);
  return messages_.size();
}
std::vector<ValidationMessage> ValidationLog::messages() const {
  std::lock_guard lock(mutex_);
  return messages_;
}
void ValidationLog::clear() {
  std::lock_guard lock(mutex_);
  messages_.clear();
}

namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL on_debug_message(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                VkDebugUtilsMessageTypeFlagsEXT type,
                                                const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  const bool relevant = (type & (VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                                 VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT)) != 0;
  const bool bad = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT;
  if (relevant && bad) {
    const bool error = severity >= VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    std::fprintf(stderr, "[vulkan %s] %s\n", error ? "error" : "warning", data->pMessage);
    static_cast<ValidationLog*>(user)->add({error, data->pMessage ? data->pMessage : ""});
  }
  return VK_FALSE;
}

bool has_layer(const char* name) {
  std::uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> layers(n);
  vkEnumerateInstanceLayerProperties(&n, layers.data());
  for (const auto& l : layers)
    if (std::strcmp(l.layerName, name) == 0) return true;
  return false;
}

DeviceKind kind_of(VkPhysicalDeviceType t) {
  switch (t) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return DeviceKind::Discrete;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return DeviceKind::Integrated;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return DeviceKind::Virtual;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return DeviceKind::Cpu;
    default: return DeviceKind::Other;
  }
}

bool software_forced(const DeviceOptions& options) {
  if (options.force_software) return true;
  if (const char* g = std::getenv("SPATIAL_GPU"); g && std::strcmp(g, "software") == 0) return true;
  for (const char* var : {"VK_DRIVER_FILES", "VK_ICD_FILENAMES"})
    if (const char* v = std::getenv(var); v && std::strstr(v, "lvp_icd")) return true;
  return false;
}

}  // namespace

Result<std::unique_ptr<Device>> Device::create(const DeviceOptions& options) {
  std::unique_ptr<Device> d(new Device());
  const char* kValidation = "VK_LAYER_KHRONOS_validation";
  if (options.validation && !has_layer(kValidation))
    return make_error("the Vulkan validation layer " + std::string(kValidation) +
                      " is not installed (Debian: vulkan-validationlayers)");

  std::vector<const char*> extensions;
  for (const std::string& e : options.instance_extensions) extensions.push_back(e.c_str());
  if (options.validation) extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  std::vector<const char*> layers;
  if (options.validation) layers.push_back(kValidation);

  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "Spatial Sketch";
  app.pEngineName = "spatial";
  app.apiVersion = VK_API_VERSION_1_3;

  VkDebugUtilsMessengerCreateInfoEXT messenger_info{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
  messenger_info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  messenger_info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                               VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  messenger_info.pfnUserCallback = on_debug_message;
  messenger_info.pUserData = &d->validation_log_;
  // Synchronization validation, in the instance's chain (not the messenger's).
  const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;
  features.pNext = &messenger_info;

  VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  ici.pApplicationInfo = &app;
  ici.enabledExtensionCount = static_cast<std::uint32_t>(extensions.size());
  ici.ppEnabledExtensionNames = extensions.data();
  ici.enabledLayerCount = static_cast<std::uint32_t>(layers.size());
  ici.ppEnabledLayerNames = layers.data();
  if (options.validation) ici.pNext = &features;
  if (const VkResult r = vkCreateInstance(&ici, nullptr, &d->instance_); r != VK_SUCCESS)
    return make_error(std::string("cannot create a Vulkan instance: ") + result_name(r) +
                      (r == VK_ERROR_INCOMPATIBLE_DRIVER ? " (no Vulkan driver: install mesa-vulkan-drivers)" : ""));
  if (options.validation) {
    auto create_messenger = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(d->instance_, "vkCreateDebugUtilsMessengerEXT"));
    SPATIAL_VK_CHECK(create_messenger(d->instance_, &messenger_info, nullptr, &d->messenger_));
  }
  if (options.validation)
    d->set_object_name_ = reinterpret_cast<PFN_vkSetDebugUtilsObjectNameEXT>(
      vkGetInstanceProcAddr(d->instance_, "vkSetDebugUtilsObjectNameEXT"));

  // Candidates.
  std::uint32_t count = 0;
  vkEnumeratePhysicalDevices(d->instance_, &count, nullptr);
  std::vector<VkPhysicalDevice> physicals(count);
  vkEnumeratePhysicalDevices(d->instance_, &count, physicals.data());
  std::vector<DeviceCandidate> candidates;
  std::vector<std::uint32_t> families;
  for (VkPhysicalDevice p : physicals) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(p, &props);
    DeviceCandidate c;
    c.name = props.deviceName;
    c.kind = kind_of(props.deviceType);
    c.api_version = props.apiVersion;
    VkPhysicalDeviceVulkan13Features f13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
    VkPhysicalDeviceVulkan12Features f12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
    VkPhysicalDeviceVulkan11Features f11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
    f13.pNext = &f12;
    f12.pNext = &f11;
    VkPhysicalDeviceFeatures2 f2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
    f2.pNext = &f13;
    if (props.apiVersion >= VK_API_VERSION_1_3) {
      vkGetPhysicalDeviceFeatures2(p, &f2);
      if (!f13.dynamicRendering) c.missing_features.push_back("dynamicRendering");
      if (!f13.synchronization2) c.missing_features.push_back("synchronization2");
      if (!f12.timelineSemaphore) c.missing_features.push_back("timelineSemaphore");
      if (!f11.multiview) c.missing_features.push_back("multiview");
    }
    std::uint32_t qn = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(p, &qn, nullptr);
    std::vector<VkQueueFamilyProperties> qs(qn);
    vkGetPhysicalDeviceQueueFamilyProperties(p, &qn, qs.data());
    std::uint32_t family = UINT32_MAX;
    for (std::uint32_t i = 0; i < qn; ++i)
      if (qs[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
        const bool present = !options.want_swapchain || !options.present_check ||
                             options.present_check(d->instance_, p, i);
        if (family == UINT32_MAX || present) family = i;
        if (present) {
          c.can_present = true;
          break;
        }
        c.can_present = false;
      }
    c.graphics_queue = family != UINT32_MAX;
    candidates.push_back(std::move(c));
    families.push_back(family);
  }
  ChooserPolicy policy;
  policy.force_software = software_forced(options);
  policy.need_present = options.want_swapchain;
  auto chosen = choose_device(candidates, policy);
  if (!chosen) return chosen.error();
  d->physical_ = physicals[*chosen];
  d->queue_family_ = families[*chosen];

  VkPhysicalDeviceProperties2 props2{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
  VkPhysicalDeviceDriverProperties driver{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES};
  VkPhysicalDeviceMultiviewProperties multiview{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_MULTIVIEW_PROPERTIES};
  props2.pNext = &driver;
  driver.pNext = &multiview;
  vkGetPhysicalDeviceProperties2(d->physical_, &props2);
  d->info_.name = props2.properties.deviceName;
  d->info_.kind = to_string(candidates[*chosen].kind);
  d->info_.driver_name = driver.driverName;
  d->info_.driver_info = driver.driverInfo;
  d->info_.api_version = props2.properties.apiVersion;
  d->info_.max_multiview_views = multiview.maxMultiviewViewCount;
  d->info_.max_line_width = props2.properties.limits.lineWidthRange[1];
  d->info_.software = candidates[*chosen].kind == DeviceKind::Cpu;

  // Logical device.
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = d->queue_family_;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  VkPhysicalDeviceVulkan13Features e13{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features e12{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan11Features e11{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  e13.dynamicRendering = VK_TRUE;
  e13.synchronization2 = VK_TRUE;
  e12.timelineSemaphore = VK_TRUE;
  e11.multiview = VK_TRUE;
  e13.pNext = &e12;
  e12.pNext = &e11;
  VkPhysicalDeviceFeatures2 enabled{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  enabled.pNext = &e13;
  std::vector<const char*> device_extensions;
  if (options.want_swapchain) device_extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.pNext = &enabled;
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.enabledExtensionCount = static_cast<std::uint32_t>(device_extensions.size());
  dci.ppEnabledExtensionNames = device_extensions.data();
  if (const VkResult r = vkCreateDevice(d->physical_, &dci, nullptr, &d->device_); r != VK_SUCCESS)
    return make_error("cannot create a Vulkan device on " + d->info_.name + ": " + result_name(r));
  vkGetDeviceQueue(d->device_, d->queue_family_, 0, &d->queue_);

  VkSemaphoreTypeCreateInfo type{VK_STRUCTURE_TYPE_SEMAPHORE_TYPE_CREATE_INFO};
  type.semaphoreType = VK_SEMAPHORE_TYPE_TIMELINE;
  VkSemaphoreCreateInfo sci{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  sci.pNext = &type;
  SPATIAL_VK_CHECK(vkCreateSemaphore(d->device_, &sci, nullptr, &d->timeline_));
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_TRANSIENT_BIT;
  pci.queueFamilyIndex = d->queue_family_;
  SPATIAL_VK_CHECK(vkCreateCommandPool(d->device_, &pci, nullptr, &d->one_off_pool_));
  d->memory_ = std::make_unique<MemoryAllocator>(d->physical_, d->device_);
  d->retire_.set_recording_serial(1);
  return d;
}

Device::~Device() {
  if (device_ != VK_NULL_HANDLE) {
    wait_idle();
    memory_.reset();
    vkDestroyCommandPool(device_, one_off_pool_, nullptr);
    vkDestroySemaphore(device_, timeline_, nullptr);
    vkDestroyDevice(device_, nullptr);
  }
  if (messenger_ != VK_NULL_HANDLE) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance_, messenger_, nullptr);
  }
  if (instance_ != VK_NULL_HANDLE) vkDestroyInstance(instance_, nullptr);
}

std::uint64_t Device::submit(VkCommandBuffer commands, const SubmitSync& sync) {
  std::lock_guard lock(queue_mutex_);
  const std::uint64_t serial = ++submitted_;
  VkCommandBufferSubmitInfo cb{VK_STRUCTURE_TYPE_COMMAND_BUFFER_SUBMIT_INFO};
  cb.commandBuffer = commands;
  VkSemaphoreSubmitInfo wait{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO};
  wait.semaphore = sync.wait;
  wait.stageMask = sync.wait_stage;
  VkSemaphoreSubmitInfo signals[2] = {{VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO}, {VK_STRUCTURE_TYPE_SEMAPHORE_SUBMIT_INFO}};
  signals[0].semaphore = timeline_;
  signals[0].value = serial;
  signals[0].stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  signals[1].semaphore = sync.signal;
  signals[1].stageMask = VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT;
  VkSubmitInfo2 info{VK_STRUCTURE_TYPE_SUBMIT_INFO_2};
  info.commandBufferInfoCount = 1;
  info.pCommandBufferInfos = &cb;
  info.waitSemaphoreInfoCount = sync.wait != VK_NULL_HANDLE ? 1 : 0;
  info.pWaitSemaphoreInfos = &wait;
  info.signalSemaphoreInfoCount = sync.signal != VK_NULL_HANDLE ? 2 : 1;
  info.pSignalSemaphoreInfos = signals;
  SPATIAL_VK_CHECK(vkQueueSubmit2(queue_, 1, &info, VK_NULL_HANDLE));
  retire_.set_recording_serial(serial + 1);
  return serial;
}

std::uint64_t Device::completed_serial() const {
  std::uint64_t value = 0;
  SPATIAL_VK_CHECK(vkGetSemaphoreCounterValue(device_, timeline_, &value));
  return value;
}

void Device::wait_serial(std::uint64_t serial) {
  VkSemaphoreWaitInfo info{VK_STRUCTURE_TYPE_SEMAPHORE_WAIT_INFO};
  info.semaphoreCount = 1;
  info.pSemaphores = &timeline_;
  info.pValues = &serial;
  SPATIAL_VK_CHECK(vkWaitSemaphores(device_, &info, UINT64_MAX));
  collect_retired();
}

void Device::wait_idle() {
  {
    std::lock_guard lock(queue_mutex_);
    SPATIAL_VK_CHECK(vkQueueWaitIdle(queue_));
  }
  retire_.collect_all();
}

void Device::collect_retired() { retire_.collect(completed_serial()); }

void Device::run_now(const std::function<void(VkCommandBuffer)>& record) {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = one_off_pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  VkCommandBuffer cmd = VK_NULL_HANDLE;
  SPATIAL_VK_CHECK(vkAllocateCommandBuffers(device_, &ai, &cmd));
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  SPATIAL_VK_CHECK(vkBeginCommandBuffer(cmd, &bi));
  record(cmd);
  SPATIAL_VK_CHECK(vkEndCommandBuffer(cmd));
  wait_serial(submit(cmd));
  vkFreeCommandBuffers(device_, one_off_pool_, 1, &cmd);
}

void Device::set_name(VkObjectType type, std::uint64_t handle, const std::string& name) {
  if (!set_object_name_ || name.empty()) return;
  VkDebugUtilsObjectNameInfoEXT info{VK_STRUCTURE_TYPE_DEBUG_UTILS_OBJECT_NAME_INFO_EXT};
  info.objectType = type;
  info.objectHandle = handle;
  info.pObjectName = name.c_str();
  set_object_name_(device_, &info);
}

}  // namespace spatial::gpu
