// Our IGES read back by OpenCASCADE's IGES reader (a test-only reference):
// control points, weights, knots, entity counts, names, colours and levels.
#include "game/document/iges_export.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <IGESControl_Reader.hxx>
#include <IGESData_IGESEntity.hxx>
#include <IGESData_IGESModel.hxx>
#include <IGESGeom_BSplineCurve.hxx>
#include <IGESGeom_BSplineSurface.hxx>
#include <IGESGraph_Color.hxx>
#include <Message.hxx>
#include <Message_Messenger.hxx>
#include <Message_PrinterOStream.hxx>
#include <TCollection_HAsciiString.hxx>
#include <XSControl_WorkSession.hxx>
#include <filesystem>
#include <fstream>
#include <random>

#include "game/document/editor.h"

namespace spatial::document {
namespace {

using nlohmann::json;

double rel(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

TEST(IgesExport, OpenCascadeReadsEverythingBack) {
  Message::DefaultMessenger()->RemovePrinters(STANDARD_TYPE(Message_PrinterOStream));
  ecs::Registry reg;
  Document doc(reg);
  Editor ed(doc);
  const ObjectId l1 = ed.execute("layer.create", {{"name", "body"}})->created[0];
  auto c1 = ed.execute("curve.create", {{"points", {{0, 0, 0}, {100.123456789, 50, 0}, {200, 0, 30.5}, {250, -40, 10}}},
                                        {"colour", {1, 0, 0, 1}}});
  json samples = json::array();
  for (int k = 0; k < 50; ++k) samples.push_back({k / 120.0, 4.0 * k, 20 * std::sin(k * 0.1), 1e-3 * k * k});
  auto st = ed.execute("stroke.draw", {{"samples", samples}, {"colour", {0, 0.5, 1, 1}}});
  const ObjectId l2 = ed.execute("layer.create", {{"name", "glass"}})->created[0];
  auto c2 = ed.execute("curve.create", {{"points", {{0, 0, 100}, {100, 60, 100}, {200, 0, 130}}}});
  auto surf =
      ed.execute("surface.create_ruled", {{"curves", {c1->created[0], c2->created[0]}}, {"colour", {0, 1, 0, 1}}});
  ASSERT_TRUE(c1 && st && c2 && surf) << (surf ? "" : surf.error().message);
  // A rational curve too: a circle put in directly.
  const double s = std::sqrt(0.5);
  ASSERT_TRUE(doc.put({{"id", 90},
                       {"kind", "curve"},
                       {"layer", l2},
                       {"passage", json::array()},
                       {"curve",
                        {{"degree", 2},
                         {"knots", {0, 0, 0, 1, 1, 1}},
                         {"points", {{1, 0, 0}, {1, 1, 0}, {0, 1, 0}}},
                         {"weights", {1, s, 1}}}}}));
  auto iges = export_iges(doc, {.timestamp = "20261216.120000"});
  ASSERT_TRUE(iges) << iges.error().message;
  // Fixed format: every line 80 columns.
  std::size_t start = 0;
  while (start < iges->size()) {
    const std::size_t end = iges->find('\n', start);
    ASSERT_EQ(end - start, 80u) << iges->substr(start, 80);
    start = end + 1;
  }
  const std::string path =
      (std::filesystem::temp_directory_path() / ("export_" + std::to_string(::getpid()) + ".igs")).string();
  std::ofstream(path) << *iges;
  IGESControl_Reader reader;
  ASSERT_EQ(reader.ReadFile(path.c_str()), IFSelect_RetDone);
  Handle(IGESData_IGESModel) model = Handle(IGESData_IGESModel)::DownCast(reader.WS()->Model());
  ASSERT_FALSE(model.IsNull());
  EXPECT_NEAR(model->GlobalSection().UnitValue(), 1.0, 1e-12);  // mm
  int curves = 0, surfaces = 0;
  for (int i = 1; i <= model->NbEntities(); ++i) {
    Handle(IGESData_IGESEntity) e = model->Entity(i);
    if (auto c = Handle(IGESGeom_BSplineCurve)::DownCast(e); !c.IsNull()) {
      ++curves;
      ASSERT_TRUE(e->HasName());
      const std::string name = e->NameValue()->ToCString();
      const ObjectId id = std::stoull(name.substr(name.find(' ') + 1));
      const json o = *doc.get(id);
      auto ours = curve_from_json(o["curve"], "c");
      ASSERT_TRUE(ours);
      ASSERT_EQ(c->NbPoles(), ours->count()) << name;
      EXPECT_EQ(c->Degree(), ours->degree);
      for (int k = 0; k < ours->count(); ++k) {
        const gp_Pnt p = c->Pole(k);
        EXPECT_LE(rel(p.X(), ours->points[static_cast<std::size_t>(k)].x), 1e-9);
        EXPECT_LE(rel(p.Y(), ours->points[static_cast<std::size_t>(k)].y), 1e-9);
        EXPECT_LE(rel(p.Z(), ours->points[static_cast<std::size_t>(k)].z), 1e-9);
        EXPECT_LE(rel(c->Weight(k), ours->weight(k)), 1e-9);
      }
      for (int k = 0; k < static_cast<int>(ours->knots.size()); ++k)
        EXPECT_LE(rel(c->Knot(k - ours->degree), ours->knots[static_cast<std::size_t>(k)]), 1e-9);
      const int want_level = o["layer"] == l1 ? 1 : 2;
      EXPECT_EQ(e->Level(), want_level) << name;
      if (id == c1->created[0]) {
        Handle(IGESGraph_Color) colour = Handle(IGESGraph_Color)::DownCast(e->Color());
        ASSERT_FALSE(colour.IsNull());
        Standard_Real r, g, b;
        colour->RGBIntensity(r, g, b);
        EXPECT_NEAR(r, 100.0, 1e-9);
        EXPECT_NEAR(g, 0.0, 1e-9);
      }
    } else if (auto sf = Handle(IGESGeom_BSplineSurface)::DownCast(e); !sf.IsNull()) {
      ++surfaces;
      auto ours = surface_from_json((*doc.get(surf->created[0]))["surface"], "s");
      ASSERT_EQ(sf->NbPolesU(), ours->count_u);
      ASSERT_EQ(sf->NbPolesV(), ours->count_v);
      for (int i = 0; i < ours->count_u; ++i)
        for (int j = 0; j < ours->count_v; ++j) {
          const gp_Pnt p = sf->Pole(i, j);
          EXPECT_LE(rel(p.X(), ours->point(i, j).x) + rel(p.Y(), ours->point(i, j).y) + rel(p.Z(), ours->point(i, j).z),
                    3e-9);
          EXPECT_LE(rel(sf->Weight(i, j), ours->weight(i, j)), 1e-9);
        }
      EXPECT_EQ(e->Level(), 2);
    }
  }
  EXPECT_EQ(curves, 4);  // 2 curves, 1 stroke, the circle
  EXPECT_EQ(surfaces, 1);
  // And it transfers to shapes without loss.
  reader.TransferRoots();
  EXPECT_EQ(reader.NbShapes(), 5);
  std::filesystem::remove(path);
}

TEST(IgesExport, RefusesInvalidData) {
  ecs::Registry reg;
  Document doc(reg);
  // put() already refuses bad geometry, so damage the stored curve directly.
  ASSERT_TRUE(doc.put({{"id", 3},
                       {"kind", "curve"},
                       {"passage", json::array()},
                       {"curve", {{"degree", 1}, {"knots", {0, 0, 1, 1}}, {"points", {{0, 0, 0}, {1, 1, 1}}}}}}));
  reg.get<Curve>(doc.entity(3)).curve.points[1].y = NAN;
  auto r = export_iges(doc);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("curve 3"), std::string::npos) << r.error().message;
  reg.get<Curve>(doc.entity(3)).curve.points[1].y = 1.0;
  reg.get<Curve>(doc.entity(3)).curve.weights = {1.0, -2.0};
  EXPECT_NE(export_iges(doc).error().message.find("weight 1"), std::string::npos);
}

}  // namespace
}  // namespace spatial::document
