#pragma once
// Which physical device to use: a pure function of what the devices offer,
// unit-tested without Vulkan.
//
// Rules: devices lacking what we need (Vulkan 1.3, a graphics queue, the
// required features, presentation when a window is wanted) are dropped, each
// with its reason; of the rest a discrete GPU is preferred, then integrated,
// virtual, other, and a CPU (software) device last. With force_software only
// CPU devices are considered (lavapipe: set by SPATIAL_GPU=software, or
// implied when VK_DRIVER_FILES names lavapipe). Failing, the error lists every
// device and why it was not taken.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "engine/core/result.h"

namespace spatial::gpu {

enum class DeviceKind : std::uint8_t { Discrete, Integrated, Virtual, Cpu, Other };

struct DeviceCandidate {
  std::string name;
  DeviceKind kind = DeviceKind::Other;
  std::uint32_t api_version = 0;
  bool graphics_queue = false;
  bool can_present = true;                   // only checked when a window is wanted
  std::vector<std::string> missing_features; // required features it lacks
};

struct ChooserPolicy {
  bool force_software = false;
  bool need_present = false;
  std::uint32_t min_api_version = (1u << 22) | (3u << 12);  // VK_MAKE_API_VERSION(0, 1, 3, 0)
};

Result<std::size_t> choose_device(std::span<const DeviceCandidate> candidates, const ChooserPolicy& policy);

const char* to_string(DeviceKind kind);

}  // namespace spatial::gpu
