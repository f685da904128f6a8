#pragma once
// The stereo outputs and their image layouts. Pure: no Vulkan.
//
// Eye images are eye_width x eye_height each (the wall's aspect). The output:
//   quad-buffer        eye size, 2 layers (left, right): a stereo swapchain
//                      (imageArrayLayers = 2) for active shutter glasses
//   side-by-side       2 * width x height, left eye on the left
//   side-by-side-half  width x height, each eye squeezed to half width (frame-compatible)
//   top-bottom         width x 2 * height, left eye on top
//   top-bottom-half    width x height, each eye squeezed to half height
//   anaglyph           eye size: red = left eye's luminance, green/blue = right eye
//   mono               eye size, one view from the midpoint between the eyes
#include <cstdint>
#include <string_view>

#include "engine/core/result.h"

namespace spatial::render {

enum class StereoOutput : std::uint8_t { QuadBuffer, SideBySide, SideBySideHalf, TopBottom, TopBottomHalf, Anaglyph, Mono };
inline constexpr StereoOutput kAllStereoOutputs[] = {StereoOutput::QuadBuffer,    StereoOutput::SideBySide,
                                                     StereoOutput::SideBySideHalf, StereoOutput::TopBottom,
                                                     StereoOutput::TopBottomHalf, StereoOutput::Anaglyph,
                                                     StereoOutput::Mono};

// How both eyes are drawn: in one pass with VK_KHR_multiview into a 2-layer
// target, or one rendering per eye into each layer. Auto takes multiview on
// GPUs and per-eye on software rasterisers, where it measured faster
// (lavapipe runs multiview's views one after the other inside each draw;
// docs/PERFORMANCE.md).
enum class StereoPath : std::uint8_t { Auto, Multiview, PerEye };

struct OutputLayout {
  std::uint32_t width = 0, height = 0, layers = 1;
};

const char* to_string(StereoOutput output);
const char* to_string(StereoPath path);
Result<StereoOutput> parse_stereo_output(std::string_view text);
Result<StereoPath> parse_stereo_path(std::string_view text);
// `--aa off|2|4|8`: the scene's samples per pixel (off = 1).
Result<std::uint32_t> parse_antialiasing(std::string_view text);
OutputLayout output_layout(StereoOutput output, std::uint32_t eye_width, std::uint32_t eye_height);
// The eye images for an output image of width x height: the inverse of
// output_layout. With `layers_stacked` (an offscreen quad-buffer read back as
// the left layer above the right) the height holds both layers.
struct EyeSize {
  std::uint32_t width = 1, height = 1;
};
EyeSize eye_size_for(StereoOutput output, std::uint32_t width, std::uint32_t height, bool layers_stacked = false);
// Mono renders one view; every other output renders both eyes.
inline bool renders_both_eyes(StereoOutput output) { return output != StereoOutput::Mono; }

}  // namespace spatial::render
