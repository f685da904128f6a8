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
#include "engine/core/assert.h"
#include "game/view/object_drawables.h"

namespace spatial::view {

namespace detail {
void add_builtin_drawables();  // builtin_drawables.cpp
}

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

struct DrawableBuilder::Sink {
  std::unordered_map<document::ObjectId, SurfaceTessellationCache>* surfaces;  // the view's, by object
  Given given;
  std::size_t vertices = 0;
  std::string warning;
};

DrawableBuilder::DrawableBuilder(const document::Document& doc, ecs::Registry& registry, ecs::Entity entity,
                                 document::ObjectId id, const ViewStyle& style, const glm::dmat4& workspace,
                                 std::size_t allowance, Sink& sink)
    : doc(doc),
      registry(registry),
      entity(entity),
      id(id),
      style(style),
      workspace(workspace),
      // Widths are document mm: drawn at the workspace's (and a picture's framing) scale.
      scale(static_cast<float>(std::cbrt(std::abs(glm::determinant(glm::dmat3(workspace)))))),
      allowance(allowance),
      tolerance{.chord = style.chord_mm, .max_vertices = allowance},
      sink_(sink) {
  if (const auto* s = registry.try_get<document::Style>(entity)) {
    colour = glm::vec4(s->colour[0], s->colour[1], s->colour[2], s->colour[3]);
    width_mm = static_cast<float>(s->width_mm);
  }
  if (const auto* ref = registry.try_get<document::LayerRef>(entity); ref && doc.contains(ref->layer))
    if (const auto* layer = registry.try_get<document::Layer>(doc.entity(ref->layer))) visible = layer->visible;
}

glm::vec3 DrawableBuilder::to_screen(const geom::Vec3& p) const { return view::to_screen(workspace, p); }

void DrawableBuilder::count(std::size_t vertices) { sink_.vertices += vertices; }

void DrawableBuilder::warn(std::string message) { sink_.warning = std::move(message); }

std::vector<geom::Vec3> DrawableBuilder::tessellate(const geom::NurbsCurve& curve, const char* kind) {
  geom::Polyline line = geom::tessellate(curve, tolerance);
  count(line.report.vertices);
  if (line.report.coarsened) warn(geom::coarsening_message(std::string(kind) + " " + std::to_string(id), line.report));
  return std::move(line.points);
}

const geom::SurfaceMesh& DrawableBuilder::surface_mesh(const geom::NurbsSurface& surface, const char* kind) {
  const geom::SurfaceMesh& mesh = view::surface_mesh((*sink_.surfaces)[id], surface, tolerance);
  count(mesh.report.vertices);
  if (mesh.report.coarsened) warn(geom::coarsening_message(std::string(kind) + " " + std::to_string(id), mesh.report));
  return mesh;
}

render::LineDrawable DrawableBuilder::line(const std::vector<geom::Vec3>& points) const {
  render::LineDrawable out;
  for (const auto& p : points) out.points_mm.push_back(to_screen(p));
  out.color = colour;
  out.width_mm = width_mm * scale;
  out.visible = visible;
  return out;
}

void DrawableBuilder::to_screen(render::MeshDrawable& mesh) const { transform(mesh, workspace); }

void DrawableBuilder::put(render::LineDrawable line) { view::put(registry, entity, std::move(line), sink_.given); }
void DrawableBuilder::put(render::PointsDrawable points) { view::put(registry, entity, std::move(points), sink_.given); }
void DrawableBuilder::put(render::MeshDrawable mesh) { view::put(registry, entity, std::move(mesh), sink_.given); }

namespace {

struct BuilderRegistry {
  std::map<std::string, BuildDrawables, std::less<>> builders;
  bool builtins_added = false;
};

BuilderRegistry& builders() {
  static BuilderRegistry r;
  return r;
}

void ensure_builtin_drawables() {
  BuilderRegistry& r = builders();
  if (r.builtins_added) return;
  r.builtins_added = true;
  detail::add_builtin_drawables();
}

}  // namespace

bool ObjectDrawables::add(std::string kind, BuildDrawables build) {
  ensure_builtin_drawables();
  SPATIAL_ASSERT(!kind.empty() && build, "object drawables need a kind and a builder");
  SPATIAL_ASSERT(!builders().builders.contains(kind), "two drawable builders for one object kind");
  builders().builders.emplace(std::move(kind), std::move(build));
  return true;
}

const BuildDrawables* ObjectDrawables::find(std::string_view kind) {
  ensure_builtin_drawables();
  const auto& b = builders().builders;
  const auto it = b.find(kind);
  return it == b.end() ? nullptr : &it->second;
}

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
  DrawableBuilder::Sink sink{&caches_->surfaces, {}, 0, {}};
  bool count = false;
  {
    const ecs::Entity e = doc.entity(id);
    struct DropOthers {  // on every way out of this block
      const Given& given;
      ecs::Registry& r;
      ecs::Entity e;
      ~DropOthers() { given.drop_others(r, e); }
    } drop_others{sink.given, r, e};
    // The kind's builder (object_drawables.h); none: not drawn (layers, unknown kinds).
    const auto* object = r.try_get<document::DocObject>(e);
    if (const BuildDrawables* build = object ? ObjectDrawables::find(object->kind) : nullptr) {
      DrawableBuilder builder(doc, r, e, id, style, workspace, allowance, sink);
      count = (*build)(builder);
    }
  }
  if (!count) {  // nothing to draw (a damaged ribbon's cage: the document keeps it)
    caches_->forget(id);
    return false;
  }
  const std::size_t vertices = sink.vertices;
  const std::string& warning = sink.warning;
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
