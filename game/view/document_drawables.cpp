#include "game/view/document_drawables.h"

#include <algorithm>
#include <cstdio>
#include <glm/mat4x4.hpp>
#include <map>
#include <memory>
#include <unordered_map>

#include "engine/geom/subdivision_surface.h"
#include "engine/geom/tessellate.h"
#include "engine/render/drawables.h"
#include "engine/render/geom_drawables.h"

namespace spatial::view {

struct SurfaceTessellationCache {
  std::unique_ptr<geom::SurfaceTessellator> tessellator;
  std::uint64_t incremental_updates = 0;
};

struct DocumentView::Caches {
  std::unordered_map<document::ObjectId, SurfaceTessellationCache> surfaces;
  // The budget: each object's tessellated vertices, caps set by attach_all
  // when the document is over its budget, and the coarsening messages.
  std::unordered_map<document::ObjectId, std::size_t> vertices;
  std::unordered_map<document::ObjectId, std::size_t> caps;
  std::map<document::ObjectId, std::string> warnings;
  std::unordered_map<document::ObjectId, bool> logged;  // written to stderr since it was last drawn in full
  std::size_t total = 0;
  bool first_pass = false;  // attach_all's first pass: every object at the object budget

  void set_vertices(document::ObjectId id, std::size_t n) {
    std::size_t& v = vertices[id];
    total = total - v + n;
    v = n;
  }
  void forget(document::ObjectId id) {
    set_vertices(id, 0);
    vertices.erase(id);
    caps.erase(id);
    warnings.erase(id);
    logged.erase(id);
  }
};

namespace {

// How a surface differs from the tessellated one: not at all, in exactly one
// control point (which is returned), or otherwise.
struct SurfaceDiff {
  enum Kind { Same, OnePoint, Other } kind = Other;
  int i = -1, j = -1;
};
SurfaceDiff compare(const geom::NurbsSurface& a, const geom::NurbsSurface& b) {
  if (a.degree_u != b.degree_u || a.degree_v != b.degree_v || a.count_u != b.count_u || a.count_v != b.count_v ||
      a.knots_u != b.knots_u || a.knots_v != b.knots_v || a.weights != b.weights)
    return {};
  SurfaceDiff d{SurfaceDiff::Same};
  for (int i = 0; i < a.count_u; ++i)
    for (int j = 0; j < a.count_v; ++j)
      if (a.point(i, j) != b.point(i, j)) {
        if (d.kind == SurfaceDiff::OnePoint) return {};
        d = {SurfaceDiff::OnePoint, i, j};
      }
  return d;
}

// The mesh of a surface, incrementally when only one control point moved.
const geom::SurfaceMesh& surface_mesh(SurfaceTessellationCache& cache_ref, const geom::NurbsSurface& surface,
                                      const geom::TessellationTolerance& tolerance) {
  SurfaceTessellationCache* cache = &cache_ref;
  if (cache->tessellator && cache->tessellator->tolerance().chord == tolerance.chord &&
      cache->tessellator->tolerance().max_vertices == tolerance.max_vertices) {
    const SurfaceDiff d = compare(cache->tessellator->surface(), surface);
    if (d.kind == SurfaceDiff::Same) return cache->tessellator->mesh();
    if (d.kind == SurfaceDiff::OnePoint) {
      cache->tessellator->move_control_point(d.i, d.j, surface.point(d.i, d.j));
      ++cache->incremental_updates;
      return cache->tessellator->mesh();
    }
  }
  cache->tessellator = std::make_unique<geom::SurfaceTessellator>(surface, tolerance);
  return cache->tessellator->mesh();
}

glm::vec3 to_screen(const glm::dmat4& workspace, const geom::Vec3& p) {
  return glm::vec3(workspace * glm::dvec4(p, 1.0));
}

// The drawables one attach() gave an entity: an object keeps its entity
// across edits (document.h), so those it no longer has are removed.
struct Given {
  bool line = false, points = false, mesh = false;
  void note(const render::LineDrawable*) { line = true; }
  void note(const render::PointsDrawable*) { points = true; }
  void note(const render::MeshDrawable*) { mesh = true; }
  void drop_others(ecs::Registry& r, ecs::Entity e) const {
    if (!line) r.remove<render::LineDrawable>(e);
    if (!points) r.remove<render::PointsDrawable>(e);
    if (!mesh) r.remove<render::MeshDrawable>(e);
  }
};

template <class T>
void put(ecs::Registry& registry, ecs::Entity e, T value, Given& given) {
  given.note(static_cast<const T*>(nullptr));
  if (T* existing = registry.try_get<T>(e)) {
    value.revision = existing->revision + 1;
    *existing = std::move(value);
  } else {
    registry.emplace<T>(e, std::move(value));
  }
}

void transform(render::MeshDrawable& m, const glm::dmat4& workspace) {
  const glm::mat3 normal_matrix = glm::transpose(glm::inverse(glm::mat3(workspace)));
  for (glm::vec3& p : m.positions_mm) p = glm::vec3(workspace * glm::dvec4(p, 1.0));
  for (glm::vec3& n : m.normals) n = glm::normalize(normal_matrix * n);
}

}  // namespace

DocumentView::DocumentView(ViewStyle style) : style_(style), caches_(std::make_unique<Caches>()) {}
DocumentView::~DocumentView() = default;
DocumentView::DocumentView(DocumentView&&) noexcept = default;
DocumentView& DocumentView::operator=(DocumentView&&) noexcept = default;

std::uint64_t DocumentView::incremental_updates(document::ObjectId id) const {
  auto it = caches_->surfaces.find(id);
  return it == caches_->surfaces.end() ? 0 : it->second.incremental_updates;
}

std::vector<std::string> DocumentView::warnings() const {
  std::vector<std::string> out;
  for (const auto& [id, message] : caches_->warnings) out.push_back(message);
  return out;
}

std::size_t DocumentView::tessellated_vertices() const { return caches_->total; }

// Every object at the object budget first; then, if they are over the
// document's budget together, the largest are capped alike
// (geom::share_vertex_budget) and drawn again.
std::size_t DocumentView::attach_all(document::Document& doc) {
  caches_->caps.clear();
  caches_->vertices.clear();
  caches_->warnings.clear();
  caches_->total = 0;
  caches_->first_pass = true;
  std::size_t count = 0;
  const std::vector<document::ObjectId> ids = doc.ids();
  for (const document::ObjectId id : ids) count += attach(doc, id) ? 1 : 0;
  caches_->first_pass = false;
  std::vector<document::ObjectId> drawn;
  std::vector<std::size_t> wanted;
  for (const document::ObjectId id : ids)
    if (auto it = caches_->vertices.find(id); it != caches_->vertices.end() && it->second > 0) {
      drawn.push_back(id);
      wanted.push_back(it->second);
    }
  const std::vector<std::size_t> share = geom::share_vertex_budget(wanted, style_.document_vertices);
  for (std::size_t k = 0; k < drawn.size(); ++k)
    if (share[k] < wanted[k]) {
      caches_->caps[drawn[k]] = share[k];
      attach(doc, drawn[k]);
    }
  return count;
}

std::size_t attach_document_drawables(document::Document& doc, const ViewStyle& style) {
  return DocumentView(style).attach_all(doc);
}

bool attach_object_drawables(document::Document& doc, document::ObjectId id, const ViewStyle& style) {
  return DocumentView(style).attach(doc, id);
}

bool DocumentView::attach(document::Document& doc, document::ObjectId id) {
  const ViewStyle& style = style_;
  ecs::Registry& r = doc.registry();
  if (!doc.contains(id)) {
    caches_->surfaces.erase(id);
    caches_->forget(id);
    return false;
  }
  const glm::dmat4 workspace = style.frame * doc.settings().workspace;
  // Widths are document mm: drawn at the workspace's (and a picture's framing) scale.
  const float scale = static_cast<float>(std::cbrt(std::abs(glm::determinant(glm::dmat3(workspace)))));
  // This object's budget: the object budget, its cap from attach_all, and
  // (after attach_all) what the rest of the document leaves of its budget.
  std::size_t allowance = style.object_vertices;
  if (auto it = caches_->caps.find(id); it != caches_->caps.end()) allowance = std::min(allowance, it->second);
  if (!caches_->first_pass) {
    const auto it = caches_->vertices.find(id);
    const std::size_t others = caches_->total - (it == caches_->vertices.end() ? 0 : it->second);
    constexpr std::size_t kFloor = 64;  // what share_vertex_budget leaves any object
    allowance =
        std::min(allowance, std::max(style.document_vertices > others ? style.document_vertices - others : 0, kFloor));
  }
  const geom::TessellationTolerance tolerance{.chord = style.chord_mm, .max_vertices = allowance};
  std::size_t vertices = 0;
  std::string warning;
  auto note = [&](const geom::TessellationReport& report, const char* kind) {
    vertices += report.vertices;
    if (report.coarsened) warning = geom::coarsening_message(std::string(kind) + " " + std::to_string(id), report);
  };
  auto tessellated = [&](const geom::NurbsCurve& c, const char* kind) {
    geom::Polyline line = geom::tessellate(c, tolerance);
    note(line.report, kind);
    return std::move(line.points);
  };
  bool count = false;
  {
    if (!doc.contains(id)) return false;
    const ecs::Entity e = doc.entity(id);
    Given given;
    struct DropOthers {  // on every way out of this block
      const Given& given;
      ecs::Registry& r;
      ecs::Entity e;
      ~DropOthers() { given.drop_others(r, e); }
    } drop_others{given, r, e};
    glm::vec4 colour(0.1f, 0.1f, 0.1f, 1.0f);
    float width = 1.0f;
    if (const auto* s = r.try_get<document::Style>(e)) {
      colour = glm::vec4(s->colour[0], s->colour[1], s->colour[2], s->colour[3]);
      width = static_cast<float>(s->width_mm);
    }
    bool visible = true;
    if (const auto* ref = r.try_get<document::LayerRef>(e); ref && doc.contains(ref->layer))
      if (const auto* layer = r.try_get<document::Layer>(doc.entity(ref->layer))) visible = layer->visible;

    auto line_of = [&](std::vector<geom::Vec3> points) {
      render::LineDrawable line;
      for (const auto& p : points) line.points_mm.push_back(to_screen(workspace, p));
      line.color = colour;
      line.width_mm = width * scale;
      line.visible = visible;
      return line;
    };
    if (const auto* stroke = r.try_get<document::Stroke>(e)) {
      std::vector<geom::Vec3> points;
      if (stroke->curve.count() > stroke->curve.degree)
        points = tessellated(stroke->curve, "stroke");
      else
        for (const auto& s : stroke->samples) points.push_back(s.position);
      put(r, e, line_of(points), given);
      count = true;
    } else if (const auto* curve = r.try_get<document::Curve>(e)) {
      put(r, e, line_of(tessellated(curve->curve, "curve")), given);
      render::PointsDrawable passage;
      for (const auto& p : curve->passage) passage.points_mm.push_back(to_screen(workspace, p));
      passage.color = {0.1f, 0.45f, 0.95f, 1.0f};
      passage.diameter_mm = std::max(3.0f * width * scale, 4.0f);
      passage.visible = visible;
      put(r, e, passage, given);
      count = true;
    } else if (const auto* surface = r.try_get<document::Surface>(e)) {
      const geom::SurfaceMesh& tessellation = surface_mesh(caches_->surfaces[id], surface->surface, tolerance);
      note(tessellation.report, "surface");
      render::MeshDrawable mesh = render::surface_drawable(
          tessellation, colour, style.zebra ? render::Material::Zebra : render::Material::Shaded);
      if (colour == glm::vec4(0.1f, 0.1f, 0.1f, 1.0f)) mesh.color = {0.62f, 0.66f, 0.72f, 1.0f};  // unstyled: clay grey
      transform(mesh, workspace);
      mesh.visible = visible;
      put(r, e, std::move(mesh), given);
      if (style.control_points) {  // where the surface is drawn (the workspace applied, as for the mesh)
        render::PointsDrawable points = render::control_points(surface->surface, {0.9f, 0.2f, 0.1f, 1.0f}, 4.0f);
        for (glm::vec3& p : points.points_mm) p = glm::vec3(workspace * glm::dvec4(glm::dvec3(p), 1.0));
        points.visible = visible;
        put(r, e, std::move(points), given);
      }
      count = true;
    } else if (const auto* ribbon = r.try_get<document::Ribbon>(e)) {
      const int columns = static_cast<int>(ribbon->cage.size() / 2);
      auto sub = columns < 2 ? Result<geom::SubdivisionSurface>(make_error("no cage"))
                             : geom::SubdivisionSurface::create(geom::grid_cage(2, columns, ribbon->cage));
      if (!sub) {  // a damaged cage: nothing to draw (the document keeps it)
        caches_->forget(id);
        return false;
      }
      // 4 x 4 cells per face, fewer when that is over the budget.
      int segments = 4;
      auto ribbon_vertices = [&](int n) {
        return static_cast<std::size_t>(columns - 1) * std::size_t(n + 1) * std::size_t(n + 1);
      };
      while (segments > 1 && ribbon_vertices(segments) > allowance) segments /= 2;
      const geom::SurfaceMesh limit = sub->tessellate(segments);
      vertices += limit.positions.size();
      if (segments < 4)
        warning = "ribbon " + std::to_string(id) + ": drawn with " + std::to_string(segments) +
                  " segment(s) per face instead of 4 (" + std::to_string(limit.positions.size()) +
                  " vertices; the budget is " + std::to_string(allowance) + ")";
      render::MeshDrawable mesh = render::surface_drawable(limit, colour);
      transform(mesh, workspace);
      mesh.visible = visible;
      put(r, e, std::move(mesh), given);
      count = true;
    } else if (const auto* guide = r.try_get<document::Guide>(e)) {
      glm::vec4 guide_colour = colour;
      guide_colour.a = std::min(guide_colour.a, 0.45f);
      if (guide->shape == "mesh" && guide->points.size() >= 3) {
        render::MeshDrawable mesh;
        for (const auto& p : guide->points) mesh.positions_mm.push_back(to_screen(workspace, p));
        for (std::uint32_t i = 0; i + 2 < mesh.positions_mm.size(); i += 3)
          for (std::uint32_t k : {i, i + 1, i + 2}) mesh.indices.push_back(k);
        mesh.color = guide_colour;
        if (mesh.color == glm::vec4(0.1f, 0.1f, 0.1f, 0.45f)) mesh.color = {0.3f, 0.6f, 0.45f, 0.35f};
        mesh.layer = render::DrawLayer::Transparent;
        mesh.visible = visible;
        put(r, e, std::move(mesh), given);
      } else if (guide->shape == "box" && guide->points.size() >= 2) {
        const geom::Vec3 lo = glm::min(guide->points[0], guide->points[1]),
                         hi = glm::max(guide->points[0], guide->points[1]);
        render::MeshDrawable box;
        for (int k = 0; k < 8; ++k)
          box.positions_mm.push_back(
              to_screen(workspace, {k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z}));
        box.indices = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1,
                       2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
        box.color = guide_colour;
        box.layer = render::DrawLayer::Transparent;
        box.visible = visible;
        put(r, e, std::move(box), given);
      } else {
        render::LineDrawable line = line_of(guide->points);
        line.color = guide_colour;
        line.flat = true;
        line.layer = render::DrawLayer::Transparent;
        put(r, e, std::move(line), given);
      }
      count = true;
    }
  }
  caches_->set_vertices(id, vertices);
  if (warning.empty()) {
    caches_->warnings.erase(id);
    caches_->logged.erase(id);
  } else {
    caches_->warnings[id] = warning;
    if (style.log_warnings && !caches_->logged[id]) std::fprintf(stderr, "warning: view: %s\n", warning.c_str());
    caches_->logged[id] = true;
  }
  return count;
}

}  // namespace spatial::view
