#include "engine/render/image_io.h"

#include <stb/stb_image.h>
#include <stb/stb_image_write.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>

namespace spatial::render {

Result<void> write_png(const std::string& path, const RgbaImage& image) {
  if (image.width == 0 || image.height == 0 || image.pixels.size() != std::size_t(image.width) * image.height * 4)
    return make_error("write_png " + path + ": the image is empty or malformed");
  std::error_code ec;
  const auto parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) std::filesystem::create_directories(parent, ec);
  const std::string tmp = path + ".tmp";
  if (!stbi_write_png(tmp.c_str(), static_cast<int>(image.width), static_cast<int>(image.height), 4,
                      image.pixels.data(), static_cast<int>(image.width * 4)))
    return make_error("cannot write " + path);
  std::filesystem::rename(tmp, path, ec);
  if (ec) return make_error("cannot write " + path + ": " + ec.message());
  return {};
}

Result<RgbaImage> read_png(const std::string& path) {
  int w = 0, h = 0, channels = 0;
  unsigned char* data = stbi_load(path.c_str(), &w, &h, &channels, 4);
  if (!data) return make_error("cannot read " + path + ": " + (stbi_failure_reason() ? stbi_failure_reason() : "?"));
  RgbaImage image;
  image.width = static_cast<std::uint32_t>(w);
  image.height = static_cast<std::uint32_t>(h);
  image.pixels.assign(data, data + std::size_t(w) * h * 4);
  stbi_image_free(data);
  return image;
}

std::uint64_t image_hash(const RgbaImage& image) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&h](std::uint8_t byte) {
    h ^= byte;
    h *= 1099511628211ull;
  };
  for (int s = 0; s < 32; s += 8) mix(static_cast<std::uint8_t>(image.width >> s));
  for (int s = 0; s < 32; s += 8) mix(static_cast<std::uint8_t>(image.height >> s));
  for (std::uint8_t b : image.pixels) mix(b);
  return h;
}

ImageDiff compare_images(const RgbaImage& a, const RgbaImage& e, std::uint32_t tolerance) {
  ImageDiff d;
  d.same_size = a.width == e.width && a.height == e.height;
  if (!d.same_size) return d;
  d.diff.width = a.width;
  d.diff.height = a.height;
  d.diff.pixels.assign(a.pixels.size(), 0);
  for (std::size_t p = 0; p < std::size_t(a.width) * a.height; ++p) {
    std::uint32_t delta = 0;
    for (int c = 0; c < 4; ++c)
      delta = std::max<std::uint32_t>(delta, static_cast<std::uint32_t>(std::abs(int(a.pixels[p * 4 + c]) - int(e.pixels[p * 4 + c]))));
    d.max_channel_delta = std::max(d.max_channel_delta, delta);
    if (delta > tolerance) ++d.differing_pixels;
    d.diff.pixels[p * 4 + 0] = static_cast<std::uint8_t>(delta == 0 ? 0 : std::min(255u, 64u + delta * 4));
    d.diff.pixels[p * 4 + 3] = 255;
  }
  d.differing_fraction = double(d.differing_pixels) / double(std::size_t(a.width) * a.height);
  return d;
}

}  // namespace spatial::render
