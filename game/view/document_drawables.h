#pragma once
// How the design document looks: drawable components (engine/render) for the
// document's objects, in the screen frame (the document's workspace
// transform applied).
//
// Each object kind's look is its own builder (object_drawables.h; the
// built-in kinds': builtin_drawables.cpp), found by the object's kind.
// Colour and width come from the object's Style; objects on hidden layers get
// visible = false. Each call bumps every drawable's revision, so it suits a
// document that changed as a whole (loading, undo); tools that change one
// object update that object's drawables themselves.
#include <cstddef>
#include <cstdint>
#include <glm/mat4x4.hpp>
#include <memory>
#include <string>
#include <vector>

#include "game/document/document.h"

namespace spatial::view {

struct ViewStyle {
  bool zebra = false;           // surfaces with reflection lines
  bool control_points = false;  // curves' and surfaces' control polygons
  double chord_mm = 0.2;        // display tessellation tolerance
  // The most vertices one object's tessellation may have, and all of them
  // together (geom::TessellationBudget): half the export's, as the view's
  // chord is twice the export's. An object over its share is drawn coarser,
  // and warnings() (and, with log_warnings, stderr) says which and how.
  std::size_t object_vertices = std::size_t{1} << 16;
  std::size_t document_vertices = std::size_t{1} << 18;
  bool log_warnings = true;
  // Applied after the document's workspace (screen frame -> screen frame): a
  // picture's framing (game/view/framing.h); identity in the application.
  glm::dmat4 frame{1.0};
};

// The view of one document. It keeps each surface's tessellator by object id
// (an edit replaces the object's entity, so it cannot live there), so that an
// edit that moved one control point re-evaluates only the part of the mesh
// that point influences (geom::SurfaceTessellator::move_control_point).
class DocumentView {
 public:
  explicit DocumentView(ViewStyle style = {});
  ~DocumentView();
  DocumentView(DocumentView&&) noexcept;
  DocumentView& operator=(DocumentView&&) noexcept;

  // Gives one object its drawables (replacing earlier ones, revision bumped);
  // false if it has nothing to draw (layers, unknown kinds, removed objects).
  bool attach(document::Document& doc, document::ObjectId id);
  // Every object; returns how many got drawables.
  std::size_t attach_all(document::Document& doc);
  // How many edits of `id`'s surface were re-tessellated incrementally.
  std::uint64_t incremental_updates(document::ObjectId id) const;
  // One message per object now drawn coarser than the chord (the budget), in id order.
  std::vector<std::string> warnings() const;
  // The vertices of every object's drawables made from a tessellation.
  std::size_t tessellated_vertices() const;
  [[nodiscard]] const ViewStyle& style() const { return style_; }
  // A new look for what is attached from now on (call attach_all to redraw everything in it).
  void set_style(const ViewStyle& style) { style_ = style; }

 private:
  struct Caches;
  ViewStyle style_;
  std::unique_ptr<Caches> caches_;
};

// One-off views (no tessellator kept).
bool attach_object_drawables(document::Document& doc, document::ObjectId id, const ViewStyle& style = {});
std::size_t attach_document_drawables(document::Document& doc, const ViewStyle& style = {});

}  // namespace spatial::view
