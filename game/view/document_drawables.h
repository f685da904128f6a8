#pragma once
// How the design document looks: drawable components (engine/render) for the
// document's objects, in the screen frame (the document's workspace
// transform applied).
//
//   stroke   -> LineDrawable (its B-spline, tessellated; the samples if it has none)
//   ribbon   -> MeshDrawable (the limit surface of its subdivision cage, smooth-shaded)
//   curve    -> LineDrawable + PointsDrawable (its passage points)
//   surface  -> MeshDrawable (shaded, or zebra when ViewStyle::zebra)
//   guide    -> LineDrawable (line / polyline, semi-transparent) or a
//               semi-transparent MeshDrawable (box: two opposite corners)
// Colour and width come from the object's Style; objects on hidden layers get
// visible = false. Each call bumps every drawable's revision, so it suits a
// document that changed as a whole (loading, undo); tools that change one
// object update that object's drawables themselves.
#include <cstdint>

#include "game/document/document.h"

namespace spatial::view {

struct ViewStyle {
  bool zebra = false;           // surfaces with reflection lines
  bool control_points = false;  // curves' and surfaces' control polygons
  double chord_mm = 0.2;        // display tessellation tolerance
};

// Gives one object its drawables (replacing earlier ones, revision bumped);
// false if it has nothing to draw (layers, unknown kinds).
bool attach_object_drawables(document::Document& doc, document::ObjectId id, const ViewStyle& style = {});
// Every object; returns how many got drawables.
std::size_t attach_document_drawables(document::Document& doc, const ViewStyle& style = {});

}  // namespace spatial::view
