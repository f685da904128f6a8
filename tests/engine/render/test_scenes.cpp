#include "tests/engine/render/test_scenes.h"

#include <cmath>

#include "engine/geom/fit.h"
#include "engine/geom/surface_construct.h"
#include "engine/render/geom_drawables.h"

namespace spatial::render::test {

namespace {

constexpr float kPi = 3.14159265f;

geom::NurbsSurface bump_patch(glm::dvec3 centre, double size, double height) {
  geom::NurbsSurface s;
  s.degree_u = s.degree_v = 3;
  s.count_u = s.count_v = 5;
  s.knots_u = s.knots_v = {0, 0, 0, 0, 0.5, 1, 1, 1, 1};
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 5; ++j) {
      const double u = (i - 2) / 2.0, v = (j - 2) / 2.0;
      const double bump = height * std::exp(-2.0 * (u * u + v * v)) - 0.3 * height * u * v;
      // The patch stands facing the viewer (X is depth), turned 35 degrees about the vertical.
      const glm::dvec3 local(bump, v * size / 2, u * size / 2);
      const double c = std::cos(0.6), sn = std::sin(0.6);
      s.points.push_back(centre + glm::dvec3(c * local.x - sn * local.y, sn * local.x + c * local.y, local.z));
    }
  return s;
}

void add(ecs::Registry& r, auto drawable) {
  const ecs::Entity e = r.create();
  r.emplace<decltype(drawable)>(e, std::move(drawable));
}

void strokes(ecs::Registry& r) {
  const glm::vec4 colors[] = {{0.85f, 0.15f, 0.1f, 1}, {0.1f, 0.35f, 0.85f, 1}, {0.1f, 0.6f, 0.2f, 1}, {0.1f, 0.1f, 0.1f, 1}};
  for (int k = 0; k < 4; ++k) {
    LineDrawable line;
    for (int i = 0; i <= 60; ++i) {
      const float t = float(i) / 60.0f;
      const float y = -160.0f + 320.0f * t;
      line.points_mm.emplace_back(80.0f * std::sin(2 * kPi * t + k) - 40.0f * k + 40.0f, y,
                                  -90.0f + 60.0f * k + 25.0f * std::sin(3 * kPi * t + 0.5f * k));
    }
    line.color = colors[k];
    line.width_mm = 3.0f + 3.0f * k;
    add(r, line);
  }
  PointsDrawable dots;
  dots.points_mm = {{0, -150, 120}, {50, 0, 120}, {-100, 150, 120}};
  dots.diameter_mm = 14.0f;
  add(r, dots);
}

// Tubes from 0.5 to 40 mm wide along smooth curves tessellated as the
// document's are (a few degrees per joint) with one sharp corner each (no
// seam may show at any joint; round caps only at the ends), and a
// semi-transparent one over them (no darker dot at its joints).
void thick_strokes(ecs::Registry& r) {
  const float widths[] = {0.5f, 2.0f, 6.0f, 14.0f, 40.0f};
  for (int k = 0; k < 5; ++k) {
    LineDrawable line;
    const float z = 130.0f - 62.0f * float(k);
    for (int i = 0; i <= 48; ++i) {
      const float t = float(i) / 48.0f;
      line.points_mm.emplace_back(10.0f * float(k), -150.0f + 250.0f * t, z + 14.0f * std::sin(2.0f * kPi * t));
    }
    line.points_mm.emplace_back(10.0f * float(k), 100.0f, z - 25.0f);  // a sharp corner, then a straight run
    line.points_mm.emplace_back(10.0f * float(k), 150.0f, z - 25.0f);
    line.width_mm = widths[k];
    line.color = k % 2 == 0 ? glm::vec4(0.12f, 0.12f, 0.12f, 1.0f) : glm::vec4(0.8f, 0.25f, 0.1f, 1.0f);
    add(r, line);
  }
  LineDrawable veil;  // semi-transparent, across the others
  for (int i = 0; i <= 30; ++i) {
    const float t = float(i) / 30.0f;
    veil.points_mm.emplace_back(60.0f, -120.0f + 30.0f * std::sin(6.0f * kPi * t), -140.0f + 280.0f * t);
  }
  veil.width_mm = 10.0f;
  veil.color = {0.1f, 0.4f, 0.9f, 0.45f};
  veil.layer = DrawLayer::Transparent;
  add(r, veil);
}

// Surfaces between coplanar curves (the desktop's common case), drawn where
// their exact evaluation is: a loft between two arcs, a ruled patch, a Coons
// patch and a T-type surface, all in the plane X = 0, each with its source
// curves drawn over it (the curves must lie on the patch's edges).
geom::NurbsCurve planar_arc(double y0, double y1, double z, double bulge) {
  std::vector<geom::Vec3> pts;
  for (int i = 0; i <= 4; ++i) {
    const double t = i / 4.0;
    pts.emplace_back(0.0, y0 + (y1 - y0) * t, z + bulge * 4.0 * t * (1.0 - t));
  }
  return *geom::interpolate(pts);
}
void planar_surfaces(ecs::Registry& r) {
  const glm::vec4 clay{0.62f, 0.66f, 0.72f, 1.0f}, ink{0.1f, 0.1f, 0.1f, 1.0f};
  auto show = [&](const geom::NurbsSurface& s, std::initializer_list<const geom::NurbsCurve*> curves) {
    add(r, surface_drawable(geom::tessellate(s, {.chord = 0.5, .angle = 0.35}), clay));
    for (const geom::NurbsCurve* c : curves) add(r, curve_drawable(*c, ink, 1.5f));
  };
  // Loft: two arcs bulging the same way, one above the other.
  const geom::NurbsCurve l0 = planar_arc(-150, -20, 20, 40), l1 = planar_arc(-150, -20, 110, 40);
  const geom::NurbsCurve sections[] = {l0, l1};
  show(geom::loft(sections)->surface, {&l0, &l1});
  // Ruled: an arc and a straight line.
  const geom::NurbsCurve r0 = planar_arc(20, 150, 20, -35), r1 = planar_arc(20, 150, 110, 0.0);
  show(*geom::ruled_surface(r0, r1), {&r0, &r1});
  // Coons: four curved boundaries meeting at the corners.
  auto line = [](geom::Vec3 a, geom::Vec3 m, geom::Vec3 b) {
    const geom::Vec3 pts[] = {a, m, b};
    return *geom::interpolate(pts);
  };
  const geom::NurbsCurve c0 = line({0, -150, -130}, {0, -85, -110}, {0, -20, -130});
  const geom::NurbsCurve c1 = line({0, -20, -130}, {0, -5, -85}, {0, -20, -40});
  const geom::NurbsCurve c2 = line({0, -20, -40}, {0, -85, -60}, {0, -150, -40});
  const geom::NurbsCurve c3 = line({0, -150, -40}, {0, -165, -85}, {0, -150, -130});
  const geom::NurbsCurve loop[] = {c0, c1, c2, c3};
  show(*geom::coons_surface(loop), {&c0, &c1, &c2, &c3});
  // T-type: an arc profile slid along a crossing arc rail.
  const geom::NurbsCurve profile = line({0, 30, -130}, {0, 55, -80}, {0, 30, -30});
  const geom::NurbsCurve rail = line({0, 55, -80}, {0, 100, -95}, {0, 150, -80});
  if (auto t = geom::t_type_surface(profile, rail)) show(*t, {&profile, &rail});
}

void ribbons(ecs::Registry& r) {
  for (int k = 0; k < 2; ++k) {
    MeshDrawable ribbon;
    const int n = 40;
    for (int i = 0; i <= n; ++i) {
      const float t = float(i) / n;
      const glm::vec3 c(60.0f * std::sin(kPi * t) - 60.0f * k, -170.0f + 340.0f * t, 60.0f - 120.0f * k + 30.0f * std::cos(2 * kPi * t));
      // Width from "speed": wider in the middle of the stroke; the direction turns along it.
      const float width = 10.0f + 40.0f * std::sin(kPi * t);
      const float angle = 1.2f * t + 0.3f * k;
      const glm::vec3 across(std::sin(angle), 0.0f, std::cos(angle));
      ribbon.positions_mm.push_back(c - 0.5f * width * across);
      ribbon.positions_mm.push_back(c + 0.5f * width * across);
    }
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t a = 2 * i;
      for (std::uint32_t idx : {a, a + 1, a + 2, a + 1, a + 3, a + 2}) ribbon.indices.push_back(idx);
    }
    ribbon.smooth = true;
    ribbon.color = k == 0 ? glm::vec4(0.95f, 0.6f, 0.15f, 1.0f) : glm::vec4(0.3f, 0.7f, 0.9f, 1.0f);
    add(r, ribbon);
  }
}

void patch(ecs::Registry& r, Material material, bool net) {
  const geom::NurbsSurface s = bump_patch({0, 0, 0}, 240.0, 60.0);
  add(r, surface_drawable(geom::tessellate(s, {.chord = 0.2}), {0.55f, 0.62f, 0.75f, 1.0f}, material));
  if (!net) return;
  for (LineDrawable l : control_net_lines(s, {0.15f, 0.15f, 0.15f, 1.0f}, 1.5f)) add(r, l);
  add(r, control_points(s, {0.9f, 0.2f, 0.1f, 1.0f}, 7.0f));
}

void handles_menu(ecs::Registry& r, HudText& hud) {
  // A selected curve with its passage points, and a rotate/resize handle around it.
  geom::NurbsCurve c;
  c.degree = 3;
  c.knots = {0, 0, 0, 0, 0.5, 1, 1, 1, 1};
  c.points = {{0, -120, -60}, {40, -60, 40}, {0, 0, -20}, {-40, 60, 60}, {0, 120, 0}};
  add(r, curve_drawable(c, {0.1f, 0.1f, 0.1f, 1.0f}, 4.0f));
  PointsDrawable passage;
  passage.points_mm = {{0, -120, -60}, {0, 0, -5}, {0, 120, 0}};
  passage.color = {0.1f, 0.5f, 0.95f, 1.0f};
  passage.diameter_mm = 9.0f;
  add(r, passage);
  LineDrawable ring;
  for (int i = 0; i < 64; ++i) {
    const float a = 2 * kPi * float(i) / 64;
    ring.points_mm.emplace_back(0.0f, 150.0f * std::cos(a), 100.0f * std::sin(a));
  }
  ring.closed = true;
  ring.width_mm = 2.5f;
  ring.color = {0.95f, 0.75f, 0.1f, 1.0f};
  add(r, ring);
  PointsDrawable knobs;
  knobs.points_mm = {{0, 150, 0}, {0, -150, 0}, {0, 0, 100}, {0, 0, -100}};
  knobs.color = {0.95f, 0.75f, 0.1f, 1.0f};
  knobs.diameter_mm = 12.0f;
  add(r, knobs);
  // The floating menu: icon panels with labels, in front of the screen on the right.
  const char* labels[] = {"LINE", "RIBBON", "ERASE"};
  const glm::vec4 icon_colors[] = {{0.2f, 0.4f, 0.8f, 1}, {0.8f, 0.5f, 0.1f, 1}, {0.7f, 0.2f, 0.2f, 1}};
  for (int k = 0; k < 3; ++k) {
    const glm::vec3 corner(80.0f, 30.0f, 70.0f - 50.0f * k);
    MeshDrawable icon;
    icon.positions_mm = {corner, corner + glm::vec3(0, 40, 0), corner + glm::vec3(0, 40, -40), corner + glm::vec3(0, 0, -40)};
    icon.indices = {0, 1, 2, 0, 2, 3};
    icon.color = icon_colors[k];
    icon.material = Material::Unlit;
    add(r, icon);
    LabelDrawable label;
    label.text = labels[k];
    label.origin_mm = corner + glm::vec3(1.0f, 44.0f, -12.0f);
    label.height_mm = 14.0f;
    label.color = {0.05f, 0.05f, 0.05f, 1.0f};
    label.layer = DrawLayer::Opaque;
    add(r, label);
  }
  // The pen cursor: a tip and a short barrel.
  PointsDrawable tip;
  tip.points_mm = {{120, -100, 80}};
  tip.color = {0.0f, 0.0f, 0.0f, 1.0f};
  tip.diameter_mm = 6.0f;
  tip.layer = DrawLayer::Overlay;
  add(r, tip);
  LineDrawable barrel;
  barrel.points_mm = {{120, -100, 80}, {160, -130, 120}};
  barrel.color = {0.3f, 0.3f, 0.3f, 0.8f};
  barrel.width_mm = 4.0f;
  barrel.layer = DrawLayer::Overlay;
  add(r, barrel);
  hud.line_height_fraction = 1.0f / 14.0f;
  hud.lines = {"MODE: CLEAN UP   TOOL: SELECT", "LAYER 2  COLOUR: RED  MIRROR: ON", "TRACKER: OK  16.7 MS"};
}

void guide_structure(ecs::Registry& r) {
  // A stroke passing through a semi-transparent box (a known structure), on guide lines.
  LineDrawable stroke;
  for (int i = 0; i <= 40; ++i) {
    const float t = float(i) / 40;
    stroke.points_mm.emplace_back(-60.0f + 120.0f * t, -170.0f + 340.0f * t, 40.0f * std::sin(2 * kPi * t));
  }
  stroke.color = {0.8f, 0.1f, 0.1f, 1.0f};
  stroke.width_mm = 6.0f;
  add(r, stroke);
  MeshDrawable box;
  const glm::vec3 lo(-50, -80, -60), hi(50, 80, 60);
  for (int k = 0; k < 8; ++k) box.positions_mm.emplace_back(k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z);
  box.indices = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1, 2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
  box.color = {0.2f, 0.7f, 0.4f, 0.35f};
  box.layer = DrawLayer::Transparent;
  add(r, box);
  LineDrawable ground;
  ground.points_mm = {{0, -190, -110}, {0, 190, -110}};
  ground.color = {0.3f, 0.3f, 0.6f, 0.7f};
  ground.width_mm = 2.0f;
  ground.layer = DrawLayer::Transparent;
  ground.flat = true;
  add(r, ground);
  for (float y : {-120.0f, 120.0f}) {
    LineDrawable wheel;
    wheel.points_mm = {{0, y, -110}, {0, y, 20}};
    wheel.color = {0.3f, 0.3f, 0.6f, 0.7f};
    wheel.width_mm = 2.0f;
    wheel.layer = DrawLayer::Transparent;
    wheel.flat = true;
    add(r, wheel);
  }
}

}  // namespace

StereoViews test_views() { return stereo_views(kTestScreen, {600, -32, 20}, {600, 32, 20}); }

std::vector<std::string> scene_names() {
  return {"strokes", "thick_strokes", "ribbons", "nurbs_patch", "zebra", "handles_menu", "guide_structure",
          "planar_surfaces", "stereo"};
}

void build_scene(const std::string& name, ecs::Registry& r, HudText& hud) {
  hud.lines.clear();
  if (name == "strokes") strokes(r);
  else if (name == "thick_strokes") thick_strokes(r);
  else if (name == "planar_surfaces") planar_surfaces(r);
  else if (name == "ribbons") ribbons(r);
  else if (name == "nurbs_patch") patch(r, Material::Shaded, true);
  else if (name == "zebra") patch(r, Material::Zebra, false);
  else if (name == "handles_menu") handles_menu(r, hud);
  else if (name == "guide_structure") guide_structure(r);
  else if (name == "stereo") {
    patch(r, Material::Shaded, false);
    strokes(r);
    hud.line_height_fraction = 1.0f / 10.0f;
    hud.lines = {"STEREO"};
  } else SPATIAL_ASSERT(false, "unknown test scene " + name);
}

StereoViews wall_views() { return stereo_views(kWallScreen, {1000, -32, 0}, {1000, 32, 0}); }

void build_load_scene(ecs::Registry& r, int segments, int surfaces, LoadLayout layout) {
  // Desk: within 400 x 300 mm; wall: the 500 mm working space, 150 mm in front of the wall.
  const float scale = layout == LoadLayout::Wall ? 500.0f / 360.0f : 1.0f;
  const float depth = layout == LoadLayout::Wall ? 150.0f : 0.0f;
  const int strokes_count = std::max(1, segments / 100);
  for (int s = 0; s < strokes_count; ++s) {
    LineDrawable line;
    const float phase = 0.37f * s;
    const float z = -140.0f + 280.0f * float(s) / float(strokes_count);
    for (int i = 0; i <= 100; ++i) {
      const float t = float(i) / 100;
      line.points_mm.emplace_back(depth + scale * 60.0f * std::sin(2 * kPi * t + phase), scale * (-180.0f + 360.0f * t),
                                  scale * (z + 10.0f * std::cos(3 * kPi * t + phase)));
    }
    line.width_mm = 2.0f;
    line.color = {0.1f + 0.8f * float(s % 7) / 7, 0.2f, 0.5f, 1.0f};
    add(r, line);
  }
  for (int k = 0; k < surfaces; ++k) {
    const double y = -150.0 + 75.0 * (k % 5), z = -110.0 + 70.0 * (k / 5 % 4);
    const geom::NurbsSurface s = bump_patch({depth - 20.0 * scale, scale * y, scale * z}, 60.0 * scale, 15.0 * scale);
    add(r, surface_drawable(geom::tessellate(s, {.chord = 0.5, .angle = 0.35}), {0.6f, 0.65f, 0.7f, 1.0f}));
  }
}

std::uint64_t sync_scene(ecs::Registry& r, const HudText& hud, DrawableSync& sync, GeometryStore& store) {
  const std::uint64_t n = sync.sync(store, r.view<const LineDrawable>(), r.view<const PointsDrawable>(),
                                    r.view<const MeshDrawable>(), r.view<const LabelDrawable>());
  sync.sync_hud(store, hud, kTestScreen);
  return n;
}

}  // namespace spatial::render::test
