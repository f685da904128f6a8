// Our glTF, loaded back with tinygltf: nodes, primitives, metres, +Y up.
#include "game/document/gltf_export.h"

#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include <filesystem>

#include "game/document/editor.h"

namespace spatial::document {
namespace {

using nlohmann::json;

TEST(GltfExport, LoadsBackWithMetresAndYUp) {
  ecs::Registry reg;
  Document doc(reg);
  Editor ed(doc);
  auto a = ed.execute("curve.create", {{"points", {{0, 0, 0}, {100, 50, 0}, {200, 0, 30}}}, {"colour", {1, 0, 0, 1}}});
  auto b = ed.execute("curve.create", {{"points", {{0, 0, 100}, {100, 60, 100}, {200, 0, 130}}}});
  auto s = ed.execute("surface.create_ruled", {{"curves", {a->created[0], b->created[0]}}, {"colour", {0, 1, 0, 1}}});
  ASSERT_TRUE(s);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("g_" + std::to_string(::getpid()) + ".gltf")).string();
  ASSERT_TRUE(export_gltf(doc, path));
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadASCIIFromFile(&model, &err, &warn, path)) << err;
  EXPECT_TRUE(err.empty()) << err;
  ASSERT_EQ(model.nodes.size(), 3u);
  EXPECT_EQ(model.nodes[0].name, "curve " + std::to_string(a->created[0]));
  int lines = 0, triangles = 0;
  for (const auto& mesh : model.meshes)
    for (const auto& prim : mesh.primitives) {
      if (prim.mode == TINYGLTF_MODE_LINE_STRIP) ++lines;
      if (prim.mode == TINYGLTF_MODE_TRIANGLES) {
        ++triangles;
        EXPECT_TRUE(prim.attributes.count("NORMAL"));
        EXPECT_GE(prim.indices, 0);
      }
    }
  EXPECT_EQ(lines, 2);
  EXPECT_EQ(triangles, 1);
  // The first curve starts at the origin and ends at (200, 0, 30) mm: in glTF
  // (y, z, x) / 1000 = (0, 0.03, 0.2).
  const auto& acc = model.accessors[static_cast<std::size_t>(model.meshes[0].primitives[0].attributes.at("POSITION"))];
  const auto& view = model.bufferViews[static_cast<std::size_t>(acc.bufferView)];
  const float* p = reinterpret_cast<const float*>(model.buffers[0].data.data() + view.byteOffset);
  const std::size_t last = 3 * (acc.count - 1);
  EXPECT_NEAR(p[last + 0], 0.0, 1e-6);
  EXPECT_NEAR(p[last + 1], 0.030, 1e-6);
  EXPECT_NEAR(p[last + 2], 0.200, 1e-6);
  EXPECT_EQ(model.materials.size(), 3u);  // red, the default grey, green
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace spatial::document
