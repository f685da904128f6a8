#pragma once
// What the renderer draws, as ECS components. The application (game/) attaches
// these to its entities (strokes, surfaces, handles, menu icons, guides, the
// pen cursor) and bumps `revision` whenever the contents change: the
// render-prep system re-tessellates and re-uploads an entity only when its
// revision differs from the one it last saw (or the component appeared or
// went away), so nothing unchanged is re-uploaded.
//
// All positions are in the screen frame, millimetres (docs/ARCHITECTURE.md).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "engine/render/geometry_store.h"

namespace spatial::render {

// A polyline drawn as a smooth tube of world-space width (strokes, curves,
// control polygons, guide lines, handle rings). Joints are round.
struct LineDrawable {
  static constexpr std::string_view kTypeName = "render.LineDrawable";
  std::vector<glm::vec3> points_mm;
  glm::vec4 color{0.1f, 0.1f, 0.1f, 1.0f};
  float width_mm = 2.0f;
  bool closed = false;
  bool flat = false;          // no tube shading
  bool min_pixel = true;      // never thinner than the view's minimum (about a pixel)
  DrawLayer layer = DrawLayer::Opaque;
  bool visible = true;
  std::uint64_t revision = 0;
  friend bool operator==(const LineDrawable&, const LineDrawable&) = default;
};

// Discs facing the eye (control points, passage points, handle knobs, the pen tip).
struct PointsDrawable {
  static constexpr std::string_view kTypeName = "render.PointsDrawable";
  std::vector<glm::vec3> points_mm;
  glm::vec4 color{0.9f, 0.3f, 0.1f, 1.0f};
  float diameter_mm = 6.0f;
  DrawLayer layer = DrawLayer::Opaque;
  bool visible = true;
  std::uint64_t revision = 0;
  friend bool operator==(const PointsDrawable&, const PointsDrawable&) = default;
};

// A triangle mesh: tessellated NURBS surfaces, ribbons, guide structures, icons.
// normals may be empty: then they are computed, per triangle (flat, for
// boxes and icons) or averaged per vertex (smooth, for ribbons).
struct MeshDrawable {
  static constexpr std::string_view kTypeName = "render.MeshDrawable";
  std::vector<glm::vec3> positions_mm;
  std::vector<glm::vec3> normals;
  std::vector<std::uint32_t> indices;  // triangle list
  bool smooth = false;                 // with no normals: average them per vertex
  glm::vec4 color{0.7f, 0.72f, 0.75f, 1.0f};
  Material material = Material::Shaded;
  DrawLayer layer = DrawLayer::Opaque;  // Transparent for semi-transparent guide structures
  bool visible = true;
  std::uint64_t revision = 0;
  friend bool operator==(const MeshDrawable&, const MeshDrawable&) = default;
};

// Text on a plane in space (menu labels), or on the screen plane for the HUD,
// where it has no parallax and reads the same to both eyes.
struct LabelDrawable {
  static constexpr std::string_view kTypeName = "render.LabelDrawable";
  std::string text;                  // printable ASCII; '\n' starts a new line
  glm::vec3 origin_mm{0.0f};         // the top-left corner of the first line
  glm::vec3 right{0.0f, 1.0f, 0.0f}; // the text's baseline direction
  glm::vec3 up{0.0f, 0.0f, 1.0f};
  float height_mm = 20.0f;           // the height of a line
  glm::vec4 color{1.0f, 1.0f, 1.0f, 1.0f};
  DrawLayer layer = DrawLayer::Overlay;
  bool visible = true;
  std::uint64_t revision = 0;
  friend bool operator==(const LabelDrawable&, const LabelDrawable&) = default;
};

// The tube segments of a polyline (one capsule per edge; a single point gives a disc).
std::vector<SegmentInstance> line_segments(const LineDrawable& line);
std::vector<SegmentInstance> point_discs(const PointsDrawable& points);
// Vertices and triangle indices of a mesh (flat normals when none are given).
void mesh_vertices(const MeshDrawable& mesh, std::vector<MeshVertex>& vertices, std::vector<std::uint32_t>& indices);
// Text as unlit triangles (stb_easy_font's glyph quads, placed on the label's plane).
void label_mesh(const LabelDrawable& label, std::vector<MeshVertex>& vertices, std::vector<std::uint32_t>& indices);
// The width of text in mm at the label's height (for layout).
float label_width_mm(std::string_view text, float height_mm);

}  // namespace spatial::render
