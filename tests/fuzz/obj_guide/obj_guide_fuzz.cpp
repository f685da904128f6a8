// libFuzzer target for the OBJ guide reader (game/document/guide_import.cpp):
// any bytes must give triangles or an error, never a crash, a hang or
// undefined behaviour; what it gives must hold what the reader promises
// (three finite points per triangle). Built with clang 14
// (-fsanitize=fuzzer,address,undefined) and run briefly by ctest from the
// seed corpus in tests/fuzz/obj_guide/corpus (the assets' guides and small
// edge cases).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "game/document/guide_import.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // Limits small enough that one input cannot take long, large enough to reach them.
  spatial::document::ObjLimits limits;
  limits.max_bytes = 1 << 20;
  limits.max_vertices = 100000;
  limits.max_face_vertices = 20000;
  limits.max_triangles = 50000;
  auto r = spatial::document::parse_obj_triangles(std::string_view(reinterpret_cast<const char*>(data), size),
                                                  "fuzz.obj", limits);
  if (r) {
    if (r->empty() || r->size() % 3 != 0 || r->size() / 3 > limits.max_triangles) std::abort();
    for (const auto& p : *r)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) std::abort();
  } else if (r.error().message.find("fuzz.obj") == std::string::npos) {
    std::abort();  // every message names the file
  }
  return 0;
}
