#include "engine/gpu/device_chooser.h"

namespace spatial::gpu {

const char* to_string(DeviceKind kind) {
  switch (kind) {
    case DeviceKind::Discrete: return "discrete GPU";
    case DeviceKind::Integrated: return "integrated GPU";
    case DeviceKind::Virtual: return "virtual GPU";
    case DeviceKind::Cpu: return "CPU (software)";
    case DeviceKind::Other: return "other";
  }
  return "?";
}

namespace {
int rank(DeviceKind kind) {
  switch (kind) {
    case DeviceKind::Discrete: return 0;
    case DeviceKind::Integrated: return 1;
    case DeviceKind::Virtual: return 2;
    case DeviceKind::Other: return 3;
    case DeviceKind::Cpu: return 4;
  }
  return 5;
}
std::string version_string(std::uint32_t v) {
  return std::to_string(v >> 22) + "." + std::to_string((v >> 12) & 0x3ff) + "." + std::to_string(v & 0xfff);
}
}  // namespace

Result<std::size_t> choose_device(std::span<const DeviceCandidate> candidates, const ChooserPolicy& policy) {
  if (candidates.empty())
    return make_error("no Vulkan device found (is mesa-vulkan-drivers installed? VK_DRIVER_FILES set to a missing file?)");
  std::string reasons;
  std::size_t best = candidates.size();
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const DeviceCandidate& c = candidates[i];
    std::string why;
    if (c.api_version < policy.min_api_version)
      why = "Vulkan " + version_string(c.api_version) + " < " + version_string(policy.min_api_version);
    else if (!c.graphics_queue)
      why = "no graphics queue";
    else if (!c.missing_features.empty()) {
      why = "lacks";
      for (const std::string& f : c.missing_features) why += " " + f;
    } else if (policy.need_present && !c.can_present)
      why = "cannot present to the window";
    else if (policy.force_software && c.kind != DeviceKind::Cpu)
      why = "not a software device (software rendering was forced)";
    if (!why.empty()) {
      reasons += "\n  " + c.name + " (" + to_string(c.kind) + "): " + why;
      continue;
    }
    if (best == candidates.size() || rank(c.kind) < rank(candidates[best].kind)) best = i;
  }
  if (best == candidates.size()) return make_error("no usable Vulkan device:" + reasons);
  return best;
}

}  // namespace spatial::gpu
