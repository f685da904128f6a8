#pragma once
// How each object kind looks: the drawables (engine/render) an object of the
// kind gets, registered by kind name from the kind's own file with
// SPATIAL_REGISTER_OBJECT_DRAWABLES (the document side of a kind:
// game/document/object_kind.h). DocumentView::attach finds the builder by
// the object's kind and hands it a DrawableBuilder: the object, its look
// (colour, width, layer visibility), the workspace transform, the
// tessellation tolerance within the object's share of the budget, and put()
// for the drawables. Drawables the builder does not put this time are
// removed from the entity. The built-in kinds' builders are in
// builtin_drawables.cpp; an object of a kind with no builder is not drawn.
#include <functional>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "engine/geom/tessellate.h"
#include "engine/render/drawables.h"
#include "game/document/document.h"

namespace spatial::view {

struct ViewStyle;

class DrawableBuilder {
 public:
  struct Sink;  // what attach() keeps of the build (document_drawables.cpp)
  DrawableBuilder(const document::Document& doc, ecs::Registry& registry, ecs::Entity entity, document::ObjectId id,
                  const ViewStyle& style, const glm::dmat4& workspace, std::size_t allowance, Sink& sink);

  const document::Document& doc;
  ecs::Registry& registry;
  ecs::Entity entity;
  document::ObjectId id;
  const ViewStyle& style;
  glm::dmat4 workspace;  // document -> screen frame (the view's framing applied)
  float scale;           // the workspace's scale: widths are document mm
  glm::vec4 colour{0.1f, 0.1f, 0.1f, 1.0f};  // the object's Style, else the default ink
  float width_mm = 1.0f;
  bool visible = true;  // false on a hidden layer
  std::size_t allowance;                  // the most vertices this object's tessellations may have
  geom::TessellationTolerance tolerance;  // the view's chord, within the allowance

  glm::vec3 to_screen(const geom::Vec3& p) const;
  // A curve's polyline within the tolerance (counted, its coarsening noted as `kind`'s).
  std::vector<geom::Vec3> tessellate(const geom::NurbsCurve& curve, const char* kind);
  // A surface's mesh within the tolerance, re-evaluated only where one control
  // point moved since this object was last drawn (the view's tessellator cache).
  const geom::SurfaceMesh& surface_mesh(const geom::NurbsSurface& surface, const char* kind);
  // Vertices drawn from a tessellation made otherwise, and a coarsening message.
  void count(std::size_t vertices);
  void warn(std::string message);
  // A line through the points in the object's colour, width and visibility.
  render::LineDrawable line(const std::vector<geom::Vec3>& points) const;
  // A mesh built in the document frame, taken to the screen frame.
  void to_screen(render::MeshDrawable& mesh) const;

  void put(render::LineDrawable line);
  void put(render::PointsDrawable points);
  void put(render::MeshDrawable mesh);

 private:
  Sink& sink_;
};

// Builds an object's drawables; false: nothing to draw (a damaged object's geometry).
using BuildDrawables = std::function<bool(DrawableBuilder&)>;

class ObjectDrawables {
 public:
  static bool add(std::string kind, BuildDrawables build);  // a second builder for a kind: an assertion
  static const BuildDrawables* find(std::string_view kind);
};

}  // namespace spatial::view

// In the kind's own .cpp: SPATIAL_REGISTER_OBJECT_DRAWABLES(marker, "marker", build_marker);
#define SPATIAL_REGISTER_OBJECT_DRAWABLES(tag, kind, ...) \
  static const bool spatial_object_drawables_##tag = ::spatial::view::ObjectDrawables::add(kind, __VA_ARGS__)
