#pragma once
// Drawables from the geometry kernel's results: tessellated NURBS surfaces,
// curves, control nets. Used by the tools that put surfaces and curves on
// screen, and by the renderer's tests.
#include <glm/vec4.hpp>

#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"
#include "engine/geom/tessellate.h"
#include "engine/render/drawables.h"

namespace spatial::render {

MeshDrawable surface_drawable(const geom::SurfaceMesh& mesh, const glm::vec4& color, Material material = Material::Shaded);
LineDrawable curve_drawable(const geom::NurbsCurve& curve, const glm::vec4& color, float width_mm,
                            const geom::TessellationTolerance& tolerance = {});
// The control polygon (rows and columns of the net) as one line per row/column.
std::vector<LineDrawable> control_net_lines(const geom::NurbsSurface& surface, const glm::vec4& color, float width_mm);
PointsDrawable control_points(const geom::NurbsSurface& surface, const glm::vec4& color, float diameter_mm);
PointsDrawable control_points(const geom::NurbsCurve& curve, const glm::vec4& color, float diameter_mm);

}  // namespace spatial::render
