// The view's tessellation is bounded (issue 19 item 11): a surface with 10 m
// waves is drawn within the object budget, the whole document within its
// budget, and the view says which objects it drew coarser.
#include "game/view/document_drawables.h"

#include <gtest/gtest.h>

#include "engine/render/drawables.h"
#include "game/document/editor.h"

namespace spatial::view {
namespace {

using document::ObjectId;
using nlohmann::json;

struct World {
  ecs::Registry registry;
  document::Document doc{registry};
  document::Editor editor{doc};
  ObjectId run(std::string_view command, const json& params) {
    auto r = editor.execute(command, params);
    EXPECT_TRUE(r) << command << ": " << (r ? "" : r.error().message);
    return r && !r->created.empty() ? r->created[0] : 0;
  }
  ObjectId waves() {
    json sections = json::array();
    for (int i = 0; i < 12; ++i) {
      json pts = json::array();
      for (int j = 0; j < 12; ++j) pts.push_back({100.0 * i, 100.0 * j, (i + j) % 2 == 0 ? 10000.0 : -10000.0});
      sections.push_back(run("curve.create", {{"points", pts}}));
    }
    return run("surface.create_loft", {{"curves", sections}});
  }
  std::size_t mesh_vertices(ObjectId id) {
    return registry.get<render::MeshDrawable>(doc.entity(id)).positions_mm.size();
  }
};

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
  for (const std::string& w : warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

TEST(DocumentViewBudget, TenMetreWavesAreDrawnWithinTheObjectBudget) {
  World w;
  const ObjectId small = w.run("curve.create", {{"points", {{0, 0, 0}, {100, 50, 0}, {200, 0, 30}}}});
  const ObjectId surface = w.waves();
  ViewStyle style;
  style.log_warnings = false;
  DocumentView view(style);
  view.attach_all(w.doc);
  EXPECT_LE(w.mesh_vertices(surface), style.object_vertices);
  EXPECT_GT(w.mesh_vertices(surface), style.object_vertices / 2);
  EXPECT_LE(view.tessellated_vertices(), style.document_vertices);
  const std::vector<std::string> warnings = view.warnings();
  EXPECT_TRUE(mentions(warnings, "surface " + std::to_string(surface) + ": tessellation coarsened"));
  EXPECT_FALSE(mentions(warnings, "curve " + std::to_string(small) + ":"));
  // Editing one control point keeps it within the budget (and the warning).
  ASSERT_TRUE(
      w.editor.execute("surface.move_point", {{"surface", surface}, {"i", 4}, {"j", 5}, {"position", {400, 500, 0}}}));
  view.attach(w.doc, surface);
  EXPECT_LE(w.mesh_vertices(surface), style.object_vertices);
  EXPECT_TRUE(mentions(view.warnings(), "surface " + std::to_string(surface)));
  // Deleted, it is no longer counted or warned about.
  ASSERT_TRUE(w.editor.execute("object.delete", {{"objects", {surface}}}));
  view.attach(w.doc, surface);
  EXPECT_FALSE(mentions(view.warnings(), "surface " + std::to_string(surface)));
}

TEST(DocumentViewBudget, TheDocumentBudgetCapsTheLargestObjects) {
  World w;
  const ObjectId a = w.waves(), b = w.waves();
  ViewStyle style;
  style.log_warnings = false;
  style.document_vertices = 60000;
  DocumentView view(style);
  view.attach_all(w.doc);
  EXPECT_LE(view.tessellated_vertices(), style.document_vertices);
  EXPECT_LE(w.mesh_vertices(a) + w.mesh_vertices(b), style.document_vertices);
  EXPECT_TRUE(mentions(view.warnings(), "surface " + std::to_string(a)));
  EXPECT_TRUE(mentions(view.warnings(), "surface " + std::to_string(b)));
  // A new object after attach_all gets what the document's budget has left (at least a floor).
  const ObjectId c = w.waves();
  for (ObjectId id : w.doc.ids()) view.attach(w.doc, id);
  EXPECT_LE(w.mesh_vertices(c), style.object_vertices);
  EXPECT_TRUE(mentions(view.warnings(), "surface " + std::to_string(c)));
}

TEST(DocumentViewBudget, ANormalDocumentIsDrawnAsBefore) {
  World w;
  const ObjectId a = w.run("curve.create", {{"points", {{0, 0, 0}, {100, 50, 0}, {200, 0, 30}}}});
  const ObjectId b = w.run("curve.create", {{"points", {{0, 0, 100}, {100, 60, 100}, {200, 0, 130}}}});
  const ObjectId s = w.run("surface.create_ruled", {{"curves", {a, b}}});
  DocumentView view;
  view.attach_all(w.doc);
  EXPECT_TRUE(view.warnings().empty());
  ViewStyle unbounded;
  unbounded.object_vertices = unbounded.document_vertices = std::size_t{1} << 30;
  const std::size_t bounded_vertices = w.mesh_vertices(s);
  DocumentView(unbounded).attach_all(w.doc);
  EXPECT_EQ(w.mesh_vertices(s), bounded_vertices);
}

}  // namespace
}  // namespace spatial::view
