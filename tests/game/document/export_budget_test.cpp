// The exports are bounded (issue 19 item 11): a 10 m wave surface and a
// 20,000-span stroke are tessellated within the budget, and the coarsening is
// reported with the chord achieved; a normal document is exported as before.
#include <gtest/gtest.h>
#include <tiny_gltf.h>
#include <unistd.h>

#include <filesystem>
#include <sstream>

#include "game/document/editor.h"
#include "game/document/gltf_export.h"
#include "game/document/obj_export.h"

namespace spatial::document {
namespace {

using nlohmann::json;

struct World {
  ecs::Registry registry;
  Document doc{registry};
  Editor editor{doc};
  ObjectId run(std::string_view command, const json& params) {
    auto r = editor.execute(command, params);
    EXPECT_TRUE(r) << command << ": " << (r ? "" : r.error().message);
    return r && !r->created.empty() ? r->created[0] : 0;
  }
};

// A loft of 12 sections of 12 points over a metre, alternately 10 m up and down.
ObjectId ten_metre_waves(World& w) {
  json sections = json::array();
  for (int i = 0; i < 12; ++i) {
    json pts = json::array();
    for (int j = 0; j < 12; ++j) pts.push_back({100.0 * i, 100.0 * j, (i + j) % 2 == 0 ? 10000.0 : -10000.0});
    sections.push_back(w.run("curve.create", {{"points", pts}}));
  }
  return w.run("surface.create_loft", {{"curves", sections}});
}

// A stroke fitted with about 20,000 knot spans: 20,001 samples zigzagging 50 mm every millimetre.
ObjectId zigzag_stroke(World& w) {
  json samples = json::array();
  for (int k = 0; k <= 20000; ++k) samples.push_back({k / 120.0, double(k), k % 2 == 0 ? 50.0 : -50.0, 0.0});
  return w.run("stroke.draw", {{"samples", samples}, {"tolerance_mm", 1e-3}});
}

struct ObjCounts {
  std::size_t vertices = 0, faces = 0, line_vertices = 0;
};
ObjCounts count(const std::string& obj) {
  ObjCounts c;
  std::istringstream in(obj);
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("v ", 0) == 0) ++c.vertices;
    if (line.rfind("f ", 0) == 0) ++c.faces;
    if (line.rfind("l ", 0) == 0)
      c.line_vertices += static_cast<std::size_t>(std::count(line.begin(), line.end(), ' '));
  }
  return c;
}

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
  for (const std::string& w : warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(ExportBudget, TenMetreWavesExportWithinTheBudgetAndSaySo) {
  World w;
  const ObjectId surface = ten_metre_waves(w);
  ASSERT_NE(surface, 0u);
  std::vector<std::string> warnings;
  auto obj = export_obj(w.doc, 0.1, {}, &warnings);
  ASSERT_TRUE(obj) << obj.error().message;
  const ObjCounts c = count(*obj);
  EXPECT_LE(c.vertices, geom::kObjectVertexBudget + 12 * (9 * 512 + 1));  // the surface, plus its 12 sections
  EXPECT_LT(obj->size(), std::size_t{40} << 20);                          // was 270 MB
  ASSERT_TRUE(mentions(warnings, "surface " + std::to_string(surface) + ": tessellation coarsened"))
      << (warnings.empty() ? "no warnings" : warnings[0]);
  EXPECT_TRUE(mentions(warnings, "instead of 0.1 mm"));
  EXPECT_EQ(warnings.size(), 1u);  // the sections themselves are fine
}

TEST(ExportBudget, ATwentyThousandSpanStrokeExportsWithinTheBudget) {
  World w;
  const ObjectId stroke = zigzag_stroke(w);
  ASSERT_NE(stroke, 0u);
  auto curve = curve_from_json((*w.doc.get(stroke))["curve"], "stroke");
  ASSERT_TRUE(curve);
  EXPECT_GT(curve->count(), 15000);  // the fit kept (nearly) every sample
  std::vector<std::string> warnings;
  auto obj = export_obj(w.doc, 0.1, {}, &warnings);
  ASSERT_TRUE(obj) << obj.error().message;
  EXPECT_LE(count(*obj).line_vertices, geom::kObjectVertexBudget);
  EXPECT_TRUE(mentions(warnings, "stroke " + std::to_string(stroke) + ": tessellation coarsened"))
      << (warnings.empty() ? "no warnings" : warnings[0]);
}

TEST(ExportBudget, TheDocumentBudgetCapsEveryObjectTogether) {
  World w;
  const ObjectId a = ten_metre_waves(w), b = ten_metre_waves(w), stroke = zigzag_stroke(w);
  const geom::TessellationBudget budget{.object_vertices = 100000, .document_vertices = 120000};
  std::vector<std::string> warnings;
  auto obj = export_obj(w.doc, 0.1, budget, &warnings);
  ASSERT_TRUE(obj) << obj.error().message;
  const ObjCounts c = count(*obj);
  EXPECT_LE(c.vertices, budget.document_vertices);
  for (ObjectId id : {a, b}) EXPECT_TRUE(mentions(warnings, "surface " + std::to_string(id)));
  EXPECT_TRUE(mentions(warnings, "stroke " + std::to_string(stroke)));

  // glTF: the same budget, the same warnings.
  const std::string path =
      (std::filesystem::temp_directory_path() / ("budget_" + std::to_string(::getpid()) + ".gltf")).string();
  std::vector<std::string> gltf_warnings;
  ASSERT_TRUE(export_gltf(w.doc, path, 0.1, budget, &gltf_warnings));
  EXPECT_EQ(gltf_warnings.size(), warnings.size());
  tinygltf::Model model;
  tinygltf::TinyGLTF loader;
  std::string err, warn;
  ASSERT_TRUE(loader.LoadASCIIFromFile(&model, &err, &warn, path)) << err;
  std::size_t positions = 0;
  for (const auto& mesh : model.meshes)
    for (const auto& prim : mesh.primitives)
      positions += model.accessors[std::size_t(prim.attributes.at("POSITION"))].count;
  EXPECT_LE(positions, budget.document_vertices);
  std::filesystem::remove(path);
}

TEST(ExportBudget, ANormalDocumentIsExportedUnchangedAndWithoutWarnings) {
  World w;
  const ObjectId a = w.run("curve.create", {{"points", {{0, 0, 0}, {100, 50, 0}, {200, 0, 30}}}});
  const ObjectId b = w.run("curve.create", {{"points", {{0, 0, 100}, {100, 60, 100}, {200, 0, 130}}}});
  w.run("surface.create_ruled", {{"curves", {a, b}}});
  std::vector<std::string> warnings;
  auto bounded = export_obj(w.doc, 0.1, {}, &warnings);
  ASSERT_TRUE(bounded);
  EXPECT_TRUE(warnings.empty());
  // The budget is not what decides a normal document's mesh.
  auto unbounded =
      export_obj(w.doc, 0.1, {.object_vertices = std::size_t{1} << 30, .document_vertices = std::size_t{1} << 30});
  ASSERT_TRUE(unbounded);
  EXPECT_EQ(*bounded, *unbounded);
}

}  // namespace
}  // namespace spatial::document
