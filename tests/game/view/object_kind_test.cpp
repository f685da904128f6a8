// A new object kind from one file, as a tool author writes it (object_kind.h,
// object_drawables.h): a "pin" (a point and a size, drawn as a cross, exported
// as its two strokes) with its own command. Nothing else is edited, and the
// document stores it, the database keeps it, undo and the history have it,
// object.move / copy / mirror map it, the exports carry it and the view draws
// it. An unregistered kind is kept whole and refused, by name, where it would
// otherwise be silently left behind.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <glm/gtc/quaternion.hpp>

#include "engine/render/drawables.h"
#include "game/document/command_params.h"
#include "game/document/editor.h"
#include "game/document/iges_export.h"
#include "game/document/object_fields.h"
#include "game/document/object_kind.h"
#include "game/document/obj_export.h"
#include "game/document/store/document_store.h"
#include "game/view/document_drawables.h"
#include "game/view/object_drawables.h"

namespace spatial {
namespace {

using document::ObjectId;
using nlohmann::json;

// --- the kind's file ------------------------------------------------------------
struct Pin {
  static constexpr std::string_view kTypeName = "test.Pin";
  geom::Vec3 at{0.0};
  double size_mm = 10.0;
};

document::ObjectKind pin_kind() {
  using namespace document::fields;
  document::ObjectKind k;
  k.name = "pin";
  k.read = [](json& rest, const std::string& what) -> document::PutComponents {
    Pin p;
    p.at = take<geom::Vec3>(rest, "at", what, vec3);
    if (auto it = rest.find("size_mm"); it != rest.end()) {
      p.size_mm = bounded(*it, what + ".size_mm");
      if (!(p.size_mm > 0.0)) throw ReadError(what + ".size_mm must be above 0");
      rest.erase(it);
    }
    return [p](ecs::Registry& r, ecs::Entity e) { r.emplace<Pin>(e, p); };
  };
  k.write = [](const ecs::Registry& r, ecs::Entity e, json& j) {
    const Pin& p = r.get<Pin>(e);
    j["at"] = {p.at.x, p.at.y, p.at.z};
    j["size_mm"] = p.size_mm;
  };
  k.remove = [](ecs::Registry& r, ecs::Entity e) { r.remove<Pin>(e); };
  k.transform = [](json& o, const document::AffineMap& m) { m.map_point(o["at"]); };
  k.export_shapes = [](const ecs::Registry& r, ecs::Entity e) {
    const Pin& p = r.get<Pin>(e);
    std::vector<geom::Shape> out;
    for (const geom::Vec3 d : {geom::Vec3(1, 0, 0), geom::Vec3(0, 1, 0)}) {
      geom::NurbsCurve c;
      c.degree = 1;
      c.knots = {0, 0, 1, 1};
      c.points = {p.at - 0.5 * p.size_mm * d, p.at + 0.5 * p.size_mm * d};
      out.emplace_back(std::move(c));
    }
    return out;
  };
  k.iges_label = "PIN";
  return k;
}
SPATIAL_REGISTER_OBJECT_KIND(pin, pin_kind());

bool draw_pin(view::DrawableBuilder& b) {
  const Pin& p = b.registry.get<Pin>(b.entity);
  const geom::Vec3 dx(0.5 * p.size_mm, 0, 0), dy(0, 0.5 * p.size_mm, 0);
  b.put(b.line({p.at - dx, p.at + dx, p.at, p.at - dy, p.at + dy}));
  return true;
}
SPATIAL_REGISTER_OBJECT_DRAWABLES(pin, "pin", draw_pin);

struct PinPlace {
  geom::Vec3 at{0.0};
  double size_mm = 10.0;
  static constexpr auto fields() {
    return std::tuple{document::param::point("at", &PinPlace::at, "where, mm").required(),
                      document::param::number("size_mm", &PinPlace::size_mm, "its size, mm", 0.1, 1000.0)};
  }
};
Status pin_place(document::CommandContext& ctx, const PinPlace& p) {
  const ObjectId id = ctx.doc.allocate_id();
  ctx.created.push_back(id);
  return ctx.tx.put({{"id", id}, {"kind", "pin"}, {"at", {p.at.x, p.at.y, p.at.z}}, {"size_mm", p.size_mm}});
}
SPATIAL_REGISTER_TYPED_COMMAND("test_pin.place", "Place a pin", PinPlace, pin_place)
// --- end of the kind's file -----------------------------------------------------

struct World {
  ecs::Registry registry;
  document::Document doc{registry};
  document::Editor editor{doc};
  std::vector<ObjectId> run(std::string_view command, const json& params) {
    auto r = editor.execute(command, params);
    EXPECT_TRUE(r) << command << ": " << (r ? "" : r.error().message);
    return r ? r->created : std::vector<ObjectId>{};
  }
  geom::Vec3 at(ObjectId id) { return registry.get<Pin>(doc.entity(id)).at; }
};

TEST(ObjectKind, ANewKindIsStoredMovedMirroredExportedAndDrawn) {
  World w;
  const ObjectId pin = w.run("test_pin.place", {{"at", {10, 20, 30}}, {"size_mm", 8}})[0];
  ASSERT_TRUE(w.registry.has<Pin>(w.doc.entity(pin)));
  EXPECT_EQ((*w.doc.get(pin))["at"], json({10.0, 20.0, 30.0}));

  // Moved and copied by the kind's transform; undo puts it back.
  w.run("object.move", {{"objects", {pin}}, {"offset", {1, 2, 3}}});
  EXPECT_EQ(w.at(pin), geom::Vec3(11, 22, 33));
  const ObjectId copy = w.run("object.copy", {{"objects", {pin}}, {"offset", {0, 0, 100}}})[0];
  EXPECT_EQ(w.at(copy), geom::Vec3(11, 22, 133));
  ASSERT_TRUE(w.editor.undo());
  ASSERT_TRUE(w.editor.undo());
  EXPECT_EQ(w.at(pin), geom::Vec3(10, 20, 30));
  ASSERT_TRUE(w.editor.redo());
  // Mirrored about x = 0, linked: moving the pin moves its twin (the document's rule).
  const ObjectId twin = w.run("object.mirror", {{"object", pin}, {"plane", {1, 0, 0, 0}}})[0];
  EXPECT_EQ(w.at(twin), geom::Vec3(-11, 22, 33));
  w.run("object.move", {{"objects", {pin}}, {"offset", {5, 0, 0}}});
  EXPECT_EQ(w.at(twin), geom::Vec3(-16, 22, 33));

  // Exported: two strokes of the pin, labelled by its kind.
  auto iges = document::export_iges(w.doc);
  ASSERT_TRUE(iges) << iges.error().message;
  EXPECT_NE(iges->find("PIN" + std::to_string(pin % 10000)), std::string::npos);
  auto obj = document::export_obj(w.doc);
  ASSERT_TRUE(obj) << obj.error().message;
  EXPECT_NE(obj->find("o pin_" + std::to_string(pin) + "_1"), std::string::npos);

  // Drawn by its builder, where it is.
  view::DocumentView view;
  ASSERT_TRUE(view.attach(w.doc, pin));
  const auto& line = w.registry.get<render::LineDrawable>(w.doc.entity(pin));
  ASSERT_EQ(line.points_mm.size(), 5u);
  EXPECT_EQ(line.points_mm[2], glm::vec3(16, 22, 33));

  // Kept by the database and read back the same.
  const auto path = std::filesystem::temp_directory_path() / ("object_kind_" + std::to_string(::getpid()) + ".ssk");
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + s);
  {
    auto store = document::store::DocumentStore::create(path.string(), w.doc, w.editor.history());
    ASSERT_TRUE(store) << store.error().message;
  }
  ecs::Registry reg;
  document::Document back(reg);
  document::History history;
  ASSERT_TRUE(document::store::DocumentStore::open(path.string(), back, history));
  EXPECT_EQ(back.hash(), w.doc.hash());
  ASSERT_TRUE(reg.has<Pin>(back.entity(pin)));
  EXPECT_EQ(reg.get<Pin>(back.entity(pin)).size_mm, 8.0);
  for (const char* s : {"", "-wal", "-shm"}) std::filesystem::remove(path.string() + s);
}

TEST(ObjectKind, AKindsReaderNamesTheField) {
  World w;
  auto r = w.doc.put({{"id", 7}, {"kind", "pin"}, {"at", {1, 2}}});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("pin 7.at"), std::string::npos) << r.error().message;
  r = w.doc.put({{"id", 7}, {"kind", "pin"}, {"at", {1, 2, 3}}, {"size_mm", -1}});
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("size_mm must be above 0"), std::string::npos) << r.error().message;
  EXPECT_FALSE(w.doc.contains(7));  // a damaged object changes nothing
}

TEST(ObjectKind, AnObjectPutAsAnotherKindLosesTheOldKindsComponents) {
  World w;
  ASSERT_TRUE(w.doc.put({{"id", 9}, {"kind", "pin"}, {"at", {1, 2, 3}}}));
  const ecs::Entity e = w.doc.entity(9);
  ASSERT_TRUE(w.doc.put({{"id", 9}, {"kind", "guide"}, {"shape", "line"}, {"points", {{0, 0, 0}, {1, 0, 0}}}}));
  EXPECT_EQ(w.doc.entity(9), e);  // the same entity
  EXPECT_FALSE(w.registry.has<Pin>(e));
  EXPECT_TRUE(w.registry.has<document::Guide>(e));
  EXPECT_EQ(w.doc.get(9)->count("at"), 0u);
}

// What the commands keep of a stroke, a curve and a guide is typed, not left in DocObject::extra.
TEST(ObjectKind, TheBuiltInKindsKeepTheirFieldsInTheirComponents) {
  World w;
  json samples = json::array();
  for (int k = 0; k < 20; ++k) samples.push_back({k / 60.0, 3.0 * k, std::sin(0.3 * k), 0.0, 1.0, 0.0, 0.0, 0.0});
  const ObjectId stroke = w.run("stroke.draw", {{"samples", samples}, {"tolerance_mm", 0.25}})[0];
  const ObjectId curve = w.run("curve.create", {{"points", {{0, 0, 0}, {10, 5, 0}, {20, 0, 0}}}, {"degree", 2}})[0];
  const ObjectId guide = w.run("guide.create", {{"points", {{0, 0, 0}, {1, 0, 0}}}, {"shape", "line"}})[0];
  for (ObjectId id : {stroke, curve, guide})
    EXPECT_TRUE(w.registry.get<document::DocObject>(w.doc.entity(id)).extra.empty()) << id;
  EXPECT_EQ(w.registry.get<document::Stroke>(w.doc.entity(stroke)).fit_tolerance_mm, 0.25);
  EXPECT_EQ(w.registry.get<document::Curve>(w.doc.entity(curve)).degree, 2);
  // The curve's drag interpolates again with its own degree (2: three points, no lowering).
  w.run("curve.move_point", {{"curve", curve}, {"index", 1}, {"position", {10, 8, 0}}});
  EXPECT_EQ(w.registry.get<document::Curve>(w.doc.entity(curve)).curve.degree, 2);
  EXPECT_FALSE(w.doc.put({{"id", 5}, {"kind", "curve"}, {"passage", json::array()}, {"degree", 0},
                          {"curve", {{"degree", 1}, {"knots", {0, 0, 1, 1}}, {"points", {{0, 0, 0}, {1, 1, 1}}}}}}));
}

// Equal but for rounding (1e-9 mm): the same keys, arrays and strings.
bool near(const json& a, const json& b) {
  if (a.is_number() && b.is_number()) return std::abs(a.get<double>() - b.get<double>()) <= 1e-9;
  if (a.type() != b.type() || a.size() != b.size()) return false;
  if (a.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it)
      if (!b.contains(it.key()) || !near(it.value(), b[it.key()])) return false;
    return true;
  }
  if (a.is_array()) {
    for (std::size_t k = 0; k < a.size(); ++k)
      if (!near(a[k], b[k])) return false;
    return true;
  }
  return a == b;
}

// object.mirror makes the twin through the kinds' JSON transform, a later
// update through their typed map_onto: from the same object both give the
// same twin, for every built-in kind, about a slanted plane (but for the
// rounding of the plane, which object.mirror takes as given and the link
// keeps as a unit normal).
TEST(ObjectKind, TheTypedMirrorUpdateGivesTheTwinTheJsonTransformGives) {
  World w;
  json samples = json::array();
  json widths = json::array();
  for (int k = 0; k < 24; ++k) {
    const glm::dquat q = glm::normalize(glm::dquat(1.0, 0.1 * k, 0.05, -0.02 * k));
    samples.push_back({k / 60.0, 40.0 + 3.0 * k, 10.0 * std::sin(0.3 * k), 5.0 + k, q.w, q.x, q.y, q.z});
    widths.push_back(4.0 + 0.2 * k);
  }
  std::vector<ObjectId> objects;
  objects.push_back(w.run("stroke.draw", {{"samples", samples}})[0]);
  objects.push_back(w.run("ribbon.draw", {{"samples", samples}, {"widths_mm", widths}})[0]);
  json a = json::array(), b = json::array();
  for (int i = 0; i < 5; ++i) a.push_back({50.0 + 20 * i, 1.5, 10.0 * std::sin(i)}), b.push_back({50.0 + 20 * i, 60.0, 5.0 * i});
  const ObjectId ca = w.run("curve.create", {{"points", a}})[0], cb = w.run("curve.create", {{"points", b}})[0];
  objects.push_back(ca);
  objects.push_back(w.run("surface.create_ruled", {{"curves", {ca, cb}}})[0]);
  objects.push_back(w.run("guide.create", {{"points", {{60, 0, 0}, {90, 30, 10}}}, {"shape", "line"}})[0]);
  const json plane = {1.0, 0.3, 0.1, 5.0};
  for (ObjectId id : objects) {
    const ObjectId twin = w.run("object.mirror", {{"object", id}, {"plane", plane}}).at(0);
    const json by_json = *w.doc.get(twin);
    w.run("object.mirror_update", {{"object", id}});  // the typed path
    EXPECT_TRUE(near(*w.doc.get(twin), by_json)) << by_json["kind"];
    EXPECT_NE(*w.doc.get(twin), json(nullptr));
  }
}

// Document::state copies a kind's components (ObjectKind::capture) and makes
// the JSON only when it is read; a drag's frames compare by fingerprint
// without making it, and what is read is what Document::get says.
TEST(ObjectKind, StatesAreMadeWhenReadAndComparedByFingerprintUntilThen) {
  World w;
  json a = json::array();
  for (int i = 0; i < 6; ++i) a.push_back({20.0 * i, 3.0 * i, 1.0});
  const ObjectId curve = w.run("curve.create", {{"points", a}})[0];
  const document::ObjectState before = w.doc.state(curve);
  EXPECT_TRUE(before.unread());
  w.run("curve.move_point", {{"curve", curve}, {"index", 2}, {"position", {40, 9, 2}}});
  const document::ObjectState moved = w.doc.state(curve);
  EXPECT_FALSE(before == moved);  // different, and neither made
  EXPECT_TRUE(before.unread());
  EXPECT_TRUE(moved.unread());
  EXPECT_EQ(moved.json(), *w.doc.get(curve));  // made now: the object as it is
  w.run("curve.move_point", {{"curve", curve}, {"index", 2}, {"position", {40, 6, 1}}});  // back where it was
  const document::ObjectState back = w.doc.state(curve);
  EXPECT_TRUE(before == back);  // equal fingerprints: compared as JSON, equal
  EXPECT_EQ(before.json(), *w.doc.get(curve));
  EXPECT_FALSE(moved == back);  // one read, one not: still told apart
  // Undo and redo go through them (each reads the state it puts).
  ASSERT_TRUE(w.editor.undo());
  EXPECT_EQ(*w.doc.get(curve), moved.json());
  ASSERT_TRUE(w.editor.redo());
  EXPECT_EQ(*w.doc.get(curve), before.json());
}

TEST(ObjectKind, AnUnknownKindIsKeptWholeAndRefusedByMovesNotLeftBehind) {
  World w;
  const json future = {{"id", 11}, {"kind", "hologram"}, {"at", {1, 2, 3}}, {"glow", 0.5}};
  ASSERT_TRUE(w.doc.put(future));
  EXPECT_EQ(*w.doc.get(11), future);  // as it came
  view::DocumentView view;
  EXPECT_FALSE(view.attach(w.doc, 11));  // no builder: not drawn
  auto moved = w.editor.execute("object.move", {{"objects", {11}}, {"offset", {1, 0, 0}}});
  ASSERT_FALSE(moved);
  EXPECT_NE(moved.error().message.find("'hologram'"), std::string::npos) << moved.error().message;
  EXPECT_NE(moved.error().message.find("cannot be moved"), std::string::npos) << moved.error().message;
  EXPECT_EQ(*w.doc.get(11), future);
  // Every kind this version knows, the pin among them.
  std::vector<std::string> names;
  for (const document::ObjectKind* k : document::ObjectKinds::all()) names.push_back(k->name);
  for (const char* k : {"layer", "stroke", "ribbon", "curve", "surface", "guide", "pin"})
    EXPECT_NE(std::find(names.begin(), names.end(), k), names.end()) << k;
}

}  // namespace
}  // namespace spatial
