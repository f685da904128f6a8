#include "game/tools/section_cut/section_cut.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "game/core/tool_registry.h"

namespace spatial::tools::section_cut {

namespace {

constexpr double kPi = 3.14159265358979323846;

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  h ^= v + 0x9e3779b97f4a7c15ull + (h << 6) + (h >> 2);
  return h;
}
std::uint64_t bits(double x) {
  std::uint64_t b = 0;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// A vertex's place, quantised, so the copies of a vertex along a mesh's seam are one.
std::uint64_t place_key(const glm::vec3& p) {
  std::uint64_t h = 0;
  for (int k = 0; k < 3; ++k) h = mix(h, std::uint64_t(std::llround(double(p[k]) * 1e4)));
  return h;
}

// The plane in the screen frame, where the drawables are: n . p = d.
struct ScreenPlane {
  glm::dvec3 n;
  double d;
};
ScreenPlane screen_plane(const SectionPlane& plane, const workbench::Workspace& ws) {
  const glm::dvec3 p = ws.screen_point(plane.point_mm);
  const glm::dvec3 n = glm::normalize(glm::dvec3(glm::transpose(glm::inverse(glm::dmat3(ws.to_screen))) * plane.normal));
  return {n, glm::dot(n, p)};
}

}  // namespace

std::vector<std::vector<glm::vec3>> section_of_mesh(std::span<const glm::vec3> positions,
                                                    std::span<const std::uint32_t> indices, const glm::dvec3& n,
                                                    double d) {
  struct Segment {
    std::uint64_t a, b;  // the crossed edges
    glm::vec3 pa, pb;
  };
  std::vector<Segment> segments;
  std::vector<double> side(positions.size());
  for (std::size_t i = 0; i < positions.size(); ++i) side[i] = glm::dot(n, glm::dvec3(positions[i])) - d;
  std::unordered_map<std::uint32_t, std::uint64_t> places;
  auto place = [&](std::uint32_t i) {
    auto it = places.find(i);
    if (it == places.end()) it = places.emplace(i, place_key(positions[i])).first;
    return it->second;
  };
  auto edge_key = [&](std::uint32_t i, std::uint32_t j) {
    const std::uint64_t a = place(i), b = place(j);
    return a < b ? mix(a, b) : mix(b, a);
  };
  auto crossing = [&](std::uint32_t i, std::uint32_t j) {
    const double t = side[i] / (side[i] - side[j]);
    return glm::vec3(glm::mix(glm::dvec3(positions[i]), glm::dvec3(positions[j]), t));
  };
  for (std::size_t t = 0; t + 2 < indices.size(); t += 3) {
    const std::uint32_t v[3] = {indices[t], indices[t + 1], indices[t + 2]};
    if (v[0] >= positions.size() || v[1] >= positions.size() || v[2] >= positions.size()) continue;
    const bool up[3] = {side[v[0]] >= 0.0, side[v[1]] >= 0.0, side[v[2]] >= 0.0};
    if (up[0] == up[1] && up[1] == up[2]) continue;
    std::uint64_t keys[2];
    glm::vec3 points[2];
    int found = 0;
    for (int e = 0; e < 3 && found < 2; ++e) {
      const std::uint32_t i = v[e], j = v[(e + 1) % 3];
      if (up[e] == up[(e + 1) % 3]) continue;
      keys[found] = edge_key(i, j);
      points[found] = crossing(i, j);
      ++found;
    }
    if (found == 2 && keys[0] != keys[1]) segments.push_back({keys[0], keys[1], points[0], points[1]});
  }
  // Chain the segments through the edges they share.
  std::unordered_map<std::uint64_t, std::vector<std::size_t>> at;
  for (std::size_t s = 0; s < segments.size(); ++s) {
    at[segments[s].a].push_back(s);
    at[segments[s].b].push_back(s);
  }
  std::vector<bool> used(segments.size(), false);
  std::vector<std::vector<glm::vec3>> lines;
  auto next_from = [&](std::uint64_t key) -> std::ptrdiff_t {
    for (const std::size_t s : at[key])
      if (!used[s]) return std::ptrdiff_t(s);
    return -1;
  };
  for (std::size_t first = 0; first < segments.size(); ++first) {
    if (used[first]) continue;
    used[first] = true;
    std::vector<glm::vec3> forward = {segments[first].pa, segments[first].pb};
    std::uint64_t end = segments[first].b;
    for (std::ptrdiff_t s; (s = next_from(end)) >= 0;) {
      used[std::size_t(s)] = true;
      const Segment& g = segments[std::size_t(s)];
      const bool from_a = g.a == end;
      forward.push_back(from_a ? g.pb : g.pa);
      end = from_a ? g.b : g.a;
    }
    std::vector<glm::vec3> backward;
    std::uint64_t start = segments[first].a;
    if (start != end)
      for (std::ptrdiff_t s; (s = next_from(start)) >= 0;) {
        used[std::size_t(s)] = true;
        const Segment& g = segments[std::size_t(s)];
        const bool from_a = g.a == start;
        backward.push_back(from_a ? g.pb : g.pa);
        start = from_a ? g.b : g.a;
      }
    std::vector<glm::vec3> line(backward.rbegin(), backward.rend());
    line.insert(line.end(), forward.begin(), forward.end());
    if (line.size() >= 2) lines.push_back(std::move(line));
  }
  return lines;
}

std::vector<glm::vec3> crossings_of_polyline(std::span<const glm::vec3> points, const glm::dvec3& n, double d) {
  std::vector<glm::vec3> out;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double a = glm::dot(n, glm::dvec3(points[i])) - d, b = glm::dot(n, glm::dvec3(points[i + 1])) - d;
    if ((a >= 0.0) == (b >= 0.0)) continue;
    out.emplace_back(glm::mix(glm::dvec3(points[i]), glm::dvec3(points[i + 1]), a / (a - b)));
  }
  return out;
}

std::vector<glm::dvec3> resample(std::span<const glm::vec3> points, std::size_t count) {
  std::vector<glm::dvec3> out;
  if (points.empty()) return out;
  std::vector<double> at(points.size(), 0.0);
  for (std::size_t i = 1; i < points.size(); ++i)
    at[i] = at[i - 1] + glm::distance(glm::dvec3(points[i - 1]), glm::dvec3(points[i]));
  const double length = at.back();
  count = std::max<std::size_t>(2, std::min(count, points.size()));
  if (length <= 0.0) return {glm::dvec3(points.front())};
  std::size_t seg = 0;
  for (std::size_t k = 0; k < count; ++k) {
    const double s = length * double(k) / double(count - 1);
    while (seg + 2 < points.size() && at[seg + 1] < s) ++seg;
    const double span = at[seg + 1] - at[seg];
    const double u = span > 0.0 ? std::clamp((s - at[seg]) / span, 0.0, 1.0) : 0.0;
    out.push_back(glm::mix(glm::dvec3(points[seg]), glm::dvec3(points[seg + 1]), u));
  }
  return out;
}

glm::dvec3 snap_normal(const glm::dvec3& normal, double degrees) {
  const double cos_tolerance = std::cos(degrees * kPi / 180.0);
  for (int k = 0; k < 3; ++k)
    if (std::abs(normal[k]) >= cos_tolerance) {
      glm::dvec3 axis(0.0);
      axis[k] = normal[k] > 0.0 ? 1.0 : -1.0;
      return axis;
    }
  return normal;
}

void SectionCutSystem::run(frame::Context<SectionCutSystem>& ctx) {
  if (!entities_made_) {
    ctx.emplace(ctx.create(), SectionPreview{});
    for (std::size_t i = 0; i < kMaxSectionLines; ++i) ctx.emplace(ctx.create(), SectionLine{i, {}});
    entities_made_ = true;
  }
  const input::PenState& pen = ctx.resource<const input::PenState>();
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  SectionPlane& plane = ctx.resource<SectionPlane>();
  const bool down = workbench::drawing_with(bench, "section", pen);
  if (down && !was_down_) {
    press_screen_mm_ = pen.position_mm;
    travel_mm_ = 0.0;
  }
  if (down) {
    travel_mm_ = std::max(travel_mm_, glm::distance(pen.position_mm, press_screen_mm_));
    if (travel_mm_ >= kClickTravelMm) {  // held on the pen: through its tip, across its axis
      glm::dvec3 normal = glm::normalize(ws.document_rotation() * (pen.orientation * glm::dvec3(1.0, 0.0, 0.0)));
      if (bench.snapping) normal = snap_normal(normal, kAxisSnapDeg);
      plane.active = true;
      plane.point_mm = ws.document_point(pen.position_mm);
      plane.normal = normal;
    }
  } else if (was_down_ && travel_mm_ < kClickTravelMm) {  // a click
    if (plane.active && pen.sample_time_s - last_click_s_ <= kDoubleClickS) {
      keep(ctx, plane, pen.sample_time_s);
      last_click_s_ = -1e9;
    } else {
      // Across the next car axis, through the tip. The double-click's first click moved the
      // plane on an axis; its second keeps what that click cut.
      glm::dvec3 axis(0.0);
      axis[plane.next_axis] = 1.0;
      plane.active = true;
      plane.point_mm = ws.document_point(press_screen_mm_);
      plane.normal = axis;
      plane.next_axis = plane.next_axis == 1 ? 0 : plane.next_axis == 0 ? 2 : 1;  // length, width, height
      last_click_s_ = pen.sample_time_s;
    }
  }
  was_down_ = down;
  cut(ctx, plane);
}

void SectionCutSystem::cut(frame::Context<SectionCutSystem>& ctx, SectionPlane& plane) {
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  // Cut again only when the plane or a cut drawable changed.
  std::uint64_t signature = mix(0, plane.active);
  for (int k = 0; k < 3; ++k) signature = mix(mix(signature, bits(plane.point_mm[k])), bits(plane.normal[k]));
  for (int c = 0; c < 4; ++c)
    for (int r = 0; r < 4; ++r) signature = mix(signature, bits(ws.to_screen[c][r]));
  auto sign_meshes = [&](auto view) {
    view.each([&](ecs::Entity e, const auto&, const render::MeshDrawable& m) {
      signature = mix(mix(signature, e.raw()), m.revision * 2 + (m.visible ? 1 : 0));
    });
  };
  auto sign_lines = [&](auto view) {
    view.each([&](ecs::Entity e, const auto&, const render::LineDrawable& l) {
      signature = mix(mix(signature, e.raw()), l.revision * 2 + (l.visible ? 1 : 0));
    });
  };
  if (plane.active) {
    sign_meshes(ctx.view<const document::Surface, const render::MeshDrawable>());
    sign_meshes(ctx.view<const document::Ribbon, const render::MeshDrawable>());
    sign_lines(ctx.view<const document::Curve, const render::LineDrawable>());
    sign_lines(ctx.view<const document::Stroke, const render::LineDrawable>());
  }
  if (signature == cut_signature_) return;
  cut_signature_ = signature;
  plane.lines_mm.clear();
  plane.crossings_mm.clear();
  if (plane.active) {
    const ScreenPlane sp = screen_plane(plane, ws);
    auto cut_meshes = [&](auto view) {
      view.each([&](const auto&, const render::MeshDrawable& m) {
        if (!m.visible) return;
        for (auto& line : section_of_mesh(m.positions_mm, m.indices, sp.n, sp.d))
          plane.lines_mm.push_back(std::move(line));
      });
    };
    auto cross_lines = [&](auto view) {
      view.each([&](const auto&, const render::LineDrawable& l) {
        if (!l.visible) return;
        for (const glm::vec3& p : crossings_of_polyline(l.points_mm, sp.n, sp.d)) plane.crossings_mm.push_back(p);
      });
    };
    cut_meshes(ctx.view<const document::Surface, const render::MeshDrawable>());
    cut_meshes(ctx.view<const document::Ribbon, const render::MeshDrawable>());
    cross_lines(ctx.view<const document::Curve, const render::LineDrawable>());
    cross_lines(ctx.view<const document::Stroke, const render::LineDrawable>());
  }
  // The drawables: the plane's square (as large as what it cuts, at least 300 mm), the lines' pool.
  ctx.view<SectionPreview>().each([&](SectionPreview& preview) {
    preview.visible = plane.active;
    preview.crossings_mm = plane.crossings_mm;
    if (!plane.active) return;
    const ScreenPlane sp = screen_plane(plane, ws);
    const glm::dvec3 centre = ws.screen_point(plane.point_mm);
    const glm::dvec3 helper = std::abs(sp.n.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
    const glm::dvec3 u = glm::normalize(glm::cross(helper, sp.n)), v = glm::cross(sp.n, u);
    double half = 150.0;
    for (const auto& line : plane.lines_mm)
      for (const glm::vec3& p : line) half = std::max(half, 1.1 * glm::distance(glm::dvec3(p), centre));
    half = std::min(half, 2000.0);
    preview.centre_mm = glm::vec3(centre);
    preview.u = glm::vec3(u * half);
    preview.v = glm::vec3(v * half);
  });
  ctx.view<SectionLine>().each([&](SectionLine& line) {
    line.points_mm = line.index < plane.lines_mm.size() ? plane.lines_mm[line.index] : std::vector<glm::vec3>{};
  });
}

void SectionCutSystem::keep(frame::Context<SectionCutSystem>& ctx, const SectionPlane& plane, double time_s) {
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  Outbox& outbox = ctx.resource<Outbox>();
  nlohmann::json steps = nlohmann::json::array();
  for (const auto& line : plane.lines_mm) {
    std::vector<glm::dvec3> points = resample(line, kKeptCurvePoints);
    if (points.size() < 2) continue;
    document::CurveCreate curve;  // typed: game/document/drawing_commands.h
    workbench::apply_style(bench, ws.scale, curve);
    for (const glm::dvec3& p : points) curve.points.push_back(ws.document_point(p));
    curve.degree = 3;
    steps.push_back(workbench::command_step(curve));
  }
  if (steps.empty()) {
    outbox.notify("the section plane cuts nothing: no curve kept");
    return;
  }
  const std::size_t n = steps.size();
  outbox.push("compound", {{"name", "section curves"}, {"steps", std::move(steps)}}, "", time_s);
  outbox.notify("kept " + std::to_string(n) + (n == 1 ? " section curve" : " section curves"));
}

const char* remove_section(frame::Resources& resources) {
  auto* plane = resources.try_get<SectionPlane>();
  if (!plane || !plane->active) return nullptr;
  plane->active = false;
  return "section removed";
}

namespace {
constexpr glm::vec4 kSectionColour{0.95f, 0.1f, 0.55f, 1.0f};  // magenta: no pencil colour is

void show_plane(workbench::PreviewContext& p) {
  p.view<SectionPreview>().each([&](ecs::Entity e, const SectionPreview& s) {
    render::MeshDrawable square;
    const glm::vec3 c = s.centre_mm;
    square.positions_mm = {c - s.u - s.v, c + s.u - s.v, c + s.u + s.v, c - s.u + s.v};
    square.indices = {0, 1, 2, 0, 2, 3};
    square.color = {0.95f, 0.4f, 0.7f, 0.12f};
    square.material = render::Material::Unlit;
    square.layer = render::DrawLayer::Transparent;
    square.visible = s.visible;
    p.mesh(e, std::move(square));
    render::LineDrawable outline;
    outline.points_mm = {c - s.u - s.v, c + s.u - s.v, c + s.u + s.v, c - s.u + s.v};
    outline.closed = true;
    outline.color = {0.95f, 0.4f, 0.7f, 0.5f};
    outline.width_mm = 1.0f;
    outline.flat = true;
    outline.layer = render::DrawLayer::Transparent;
    outline.visible = s.visible;
    p.line(e, std::move(outline));
    render::PointsDrawable dots;
    dots.points_mm = s.crossings_mm;
    dots.color = kSectionColour;
    dots.diameter_mm = 7.0f;
    dots.visible = s.visible && !s.crossings_mm.empty();
    p.points(e, std::move(dots));
  });
}

void show_lines(workbench::PreviewContext& p) {
  p.view<SectionLine>().each([&](ecs::Entity e, const SectionLine& l) {
    render::LineDrawable line;
    line.points_mm = l.points_mm;
    line.color = kSectionColour;
    line.width_mm = 2.5f;
    line.visible = l.points_mm.size() >= 2;
    p.line(e, std::move(line));
  });
}

// The menu icon: a plane seen edge-on, cutting a curved surface.
workbench::IconGlyph section_glyph() {
  workbench::IconGlyph g;
  // Lines meet at their ends (menu_glyphs.h): the surface and the plane, split where they cross.
  g.lines.push_back({{-0.9f, -0.5f}, {-0.4f, 0.3f}, {0.0f, 0.5f}});
  g.lines.push_back({{0.0f, 0.5f}, {0.3f, 0.55f}, {0.9f, 0.4f}});
  g.lines.push_back({{0.0f, -0.95f}, {0.0f, 0.5f}});
  g.lines.push_back({{0.0f, 0.5f}, {0.0f, 0.95f}});
  g.dots = {{0.0f, 0.5f}};
  return g;
}
}  // namespace

void install_section_cut(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, Outbox, input::PenState, workbench::Workspace, SectionPlane>(
      resources);
  graph.add(SectionCutSystem{});
}

}  // namespace spatial::tools::section_cut

SPATIAL_REGISTER_TOOL("section_cut", "A section plane: where every surface and curve crosses it, live",
                      spatial::tools::section_cut::install_section_cut)
SPATIAL_REGISTER_OUTBOX("section_cut", spatial::tools::section_cut::Outbox)
SPATIAL_REGISTER_PREVIEW("section_cut.plane", spatial::tools::section_cut::SectionPreview,
                         spatial::tools::section_cut::show_plane)
SPATIAL_REGISTER_PREVIEW("section_cut.lines", spatial::tools::section_cut::SectionLine,
                         spatial::tools::section_cut::show_lines)
SPATIAL_REGISTER_PEN_TOOL({.id = "section",
                           .label = "SECTION",
                           .summary = "a section plane through the model: surfaces' and curves' crossings drawn "
                                      "live, kept as curves at a double-click",
                           .mode = spatial::workbench::Mode::RoughSketch,
                           .role = spatial::workbench::PenRole::Inspects,
                           .menu_order = 110,
                           .key = '6',
                           .glyph = spatial::tools::section_cut::section_glyph(),
                           .cancel = spatial::tools::section_cut::remove_section})
