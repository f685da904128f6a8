#pragma once
// 8-bit RGBA images: PNG files (stb) and comparison for golden-image tests.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/core/result.h"

namespace spatial::render {

struct RgbaImage {
  std::uint32_t width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // row-major, top row first, 4 bytes per pixel
  [[nodiscard]] std::uint8_t* at(std::uint32_t x, std::uint32_t y) { return &pixels[(std::size_t(y) * width + x) * 4]; }
  [[nodiscard]] const std::uint8_t* at(std::uint32_t x, std::uint32_t y) const {
    return &pixels[(std::size_t(y) * width + x) * 4];
  }
};

Result<void> write_png(const std::string& path, const RgbaImage& image);
Result<RgbaImage> read_png(const std::string& path);

// FNV-1a of size and pixels: the "exact match" check.
std::uint64_t image_hash(const RgbaImage& image);

struct ImageDiff {
  bool same_size = false;
  std::uint64_t differing_pixels = 0;   // any channel differs by more than the tolerance
  std::uint32_t max_channel_delta = 0;  // over all pixels
  double differing_fraction = 0.0;
  RgbaImage diff;                       // black where equal, red scaled by the delta elsewhere
};
ImageDiff compare_images(const RgbaImage& actual, const RgbaImage& expected, std::uint32_t channel_tolerance);

}  // namespace spatial::render
