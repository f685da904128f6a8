#include "game/view/document_drawables.h"

#include <glm/mat4x4.hpp>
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
                                      double chord) {
  SurfaceTessellationCache* cache = &cache_ref;
  if (cache->tessellator) {
    const SurfaceDiff d = compare(cache->tessellator->surface(), surface);
    if (d.kind == SurfaceDiff::Same) return cache->tessellator->mesh();
    if (d.kind == SurfaceDiff::OnePoint) {
      cache->tessellator->move_control_point(d.i, d.j, surface.point(d.i, d.j));
      ++cache->incremental_updates;
      return cache->tessellator->mesh();
    }
  }
  cache->tessellator = std::make_unique<geom::SurfaceTessellator>(surface, geom::TessellationTolerance{.chord = chord});
  return cache->tessellator->mesh();
}


glm::vec3 to_screen(const glm::dmat4& workspace, const geom::Vec3& p) {
  return glm::vec3(workspace * glm::dvec4(p, 1.0));
}

template <class T>
void put(ecs::Registry& registry, ecs::Entity e, T value) {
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

std::size_t DocumentView::attach_all(document::Document& doc) {
  std::size_t count = 0;
  for (const document::ObjectId id : doc.ids()) count += attach(doc, id) ? 1 : 0;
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
    return false;
  }
  const glm::dmat4 workspace = style.frame * doc.settings().workspace;
  // Widths are document mm: drawn at the workspace's (and a picture's framing) scale.
  const float scale = static_cast<float>(std::cbrt(std::abs(glm::determinant(glm::dmat3(workspace)))));
  const geom::TessellationTolerance tolerance{.chord = style.chord_mm};
  bool count = false;
  {
    if (!doc.contains(id)) return false;
    const ecs::Entity e = doc.entity(id);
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
        points = geom::tessellate(stroke->curve, tolerance).points;
      else
        for (const auto& s : stroke->samples) points.push_back(s.position);
      put(r, e, line_of(points));
      count = true;
    } else if (const auto* curve = r.try_get<document::Curve>(e)) {
      put(r, e, line_of(geom::tessellate(curve->curve, tolerance).points));
      render::PointsDrawable passage;
      for (const auto& p : curve->passage) passage.points_mm.push_back(to_screen(workspace, p));
      passage.color = {0.1f, 0.45f, 0.95f, 1.0f};
      passage.diameter_mm = std::max(3.0f * width * scale, 4.0f);
      passage.visible = visible;
      put(r, e, passage);
      count = true;
    } else if (const auto* surface = r.try_get<document::Surface>(e)) {
      render::MeshDrawable mesh =
          render::surface_drawable(surface_mesh(caches_->surfaces[id], surface->surface, style.chord_mm), colour,
                                   style.zebra ? render::Material::Zebra : render::Material::Shaded);
      if (colour == glm::vec4(0.1f, 0.1f, 0.1f, 1.0f)) mesh.color = {0.62f, 0.66f, 0.72f, 1.0f};  // unstyled: clay grey
      transform(mesh, workspace);
      mesh.visible = visible;
      put(r, e, std::move(mesh));
      if (style.control_points) {  // where the surface is drawn (the workspace applied, as for the mesh)
        render::PointsDrawable points = render::control_points(surface->surface, {0.9f, 0.2f, 0.1f, 1.0f}, 4.0f);
        for (glm::vec3& p : points.points_mm) p = glm::vec3(workspace * glm::dvec4(glm::dvec3(p), 1.0));
        points.visible = visible;
        put(r, e, std::move(points));
      }
      count = true;
    } else if (const auto* ribbon = r.try_get<document::Ribbon>(e)) {
      const int columns = static_cast<int>(ribbon->cage.size() / 2);
      if (columns < 2) return false;
      auto sub = geom::SubdivisionSurface::create(geom::grid_cage(2, columns, ribbon->cage));
      if (!sub) return false;  // a damaged cage: nothing to draw (the document keeps it)
      render::MeshDrawable mesh = render::surface_drawable(sub->tessellate(4), colour);
      transform(mesh, workspace);
      mesh.visible = visible;
      put(r, e, std::move(mesh));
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
        put(r, e, std::move(mesh));
      } else if (guide->shape == "box" && guide->points.size() >= 2) {
        const geom::Vec3 lo = glm::min(guide->points[0], guide->points[1]), hi = glm::max(guide->points[0], guide->points[1]);
        render::MeshDrawable box;
        for (int k = 0; k < 8; ++k)
          box.positions_mm.push_back(to_screen(workspace, {k & 1 ? hi.x : lo.x, k & 2 ? hi.y : lo.y, k & 4 ? hi.z : lo.z}));
        box.indices = {0, 1, 3, 0, 3, 2, 4, 6, 7, 4, 7, 5, 0, 4, 5, 0, 5, 1,
                       2, 3, 7, 2, 7, 6, 0, 2, 6, 0, 6, 4, 1, 5, 7, 1, 7, 3};
        box.color = guide_colour;
        box.layer = render::DrawLayer::Transparent;
        box.visible = visible;
        put(r, e, std::move(box));
      } else {
        render::LineDrawable line = line_of(guide->points);
        line.color = guide_colour;
        line.flat = true;
        line.layer = render::DrawLayer::Transparent;
        put(r, e, std::move(line));
      }
      count = true;
    }
  }
  return count;
}

}  // namespace spatial::view
