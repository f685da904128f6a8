#pragma once
// The one place Vulkan's C header is included from. engine/gpu and
// engine/render's GPU-side files include this; nothing in game/ does.
#include <vulkan/vulkan.h>

#include <string>
#include <string_view>

#include "engine/core/assert.h"

namespace spatial::gpu {

const char* result_name(VkResult result);

}  // namespace spatial::gpu

// A Vulkan call whose failure is a programmer error or an unrecoverable device
// state (lost device, out of device memory mid-frame): asserts, naming the call.
#define SPATIAL_VK_CHECK(expr)                                                                  \
  do {                                                                                          \
    const VkResult spatial_vk_result_ = (expr);                                                 \
    SPATIAL_ASSERT(spatial_vk_result_ == VK_SUCCESS,                                            \
                   std::string(#expr) + " failed: " + ::spatial::gpu::result_name(spatial_vk_result_)); \
  } while (false)
