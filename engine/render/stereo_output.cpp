#include "engine/render/stereo_output.h"

#include <string>

namespace spatial::render {

const char* to_string(StereoOutput o) {
  switch (o) {
    case StereoOutput::QuadBuffer: return "quad-buffer";
    case StereoOutput::SideBySide: return "side-by-side";
    case StereoOutput::SideBySideHalf: return "side-by-side-half";
    case StereoOutput::TopBottom: return "top-bottom";
    case StereoOutput::TopBottomHalf: return "top-bottom-half";
    case StereoOutput::Anaglyph: return "anaglyph";
    case StereoOutput::Mono: return "mono";
  }
  return "?";
}

const char* to_string(StereoPath p) {
  switch (p) {
    case StereoPath::Auto: return "auto";
    case StereoPath::Multiview: return "multiview";
    case StereoPath::PerEye: return "per-eye";
  }
  return "?";
}

Result<StereoOutput> parse_stereo_output(std::string_view text) {
  for (StereoOutput o : kAllStereoOutputs)
    if (text == to_string(o)) return o;
  std::string known;
  for (StereoOutput o : kAllStereoOutputs) known += std::string(known.empty() ? "" : ", ") + to_string(o);
  return make_error("unknown stereo output '" + std::string(text) + "' (one of: " + known + ")");
}

Result<StereoPath> parse_stereo_path(std::string_view text) {
  if (text == "auto") return StereoPath::Auto;
  if (text == "multiview") return StereoPath::Multiview;
  if (text == "per-eye") return StereoPath::PerEye;
  return make_error("unknown stereo path '" + std::string(text) + "' (auto, multiview or per-eye)");
}

Result<std::uint32_t> parse_antialiasing(std::string_view text) {
  if (text == "off" || text == "1") return 1u;
  if (text == "2") return 2u;
  if (text == "4") return 4u;
  if (text == "8") return 8u;
  return make_error("--aa '" + std::string(text) + "' is not off, 2, 4 or 8 (samples per pixel)");
}

EyeSize eye_size_for(StereoOutput o, std::uint32_t w, std::uint32_t h, bool layers_stacked) {
  EyeSize e{w, h};
  if (o == StereoOutput::SideBySide) e.width = w / 2;
  if (o == StereoOutput::TopBottom || (o == StereoOutput::QuadBuffer && layers_stacked)) e.height = h / 2;
  e.width = e.width > 0 ? e.width : 1;
  e.height = e.height > 0 ? e.height : 1;
  return e;
}

OutputLayout output_layout(StereoOutput o, std::uint32_t w, std::uint32_t h) {
  switch (o) {
    case StereoOutput::QuadBuffer: return {w, h, 2};
    case StereoOutput::SideBySide: return {2 * w, h, 1};
    case StereoOutput::TopBottom: return {w, 2 * h, 1};
    case StereoOutput::SideBySideHalf:
    case StereoOutput::TopBottomHalf:
    case StereoOutput::Anaglyph:
    case StereoOutput::Mono: return {w, h, 1};
  }
  return {w, h, 1};
}

}  // namespace spatial::render
