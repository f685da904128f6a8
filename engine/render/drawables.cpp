#include "engine/render/drawables.h"

#include <glm/geometric.hpp>
#include <stb/stb_easy_font.h>

#include "engine/core/assert.h"

namespace spatial::render {

std::vector<SegmentInstance> line_segments(const LineDrawable& line) {
  std::vector<SegmentInstance> out;
  const std::size_t n = line.points_mm.size();
  if (n == 0) return out;
  const float r = 0.5f * line.width_mm;
  const std::uint32_t rgba = pack_rgba(line.color);
  const std::uint32_t flags = (line.flat ? kSegmentFlat : 0u) | (line.min_pixel ? kSegmentMinPixel : 0u);
  if (n == 1) {
    out.push_back({glm::vec4(line.points_mm[0], r), glm::vec4(line.points_mm[0], r), rgba, flags});
    return out;
  }
  const std::size_t edges = line.closed ? n : n - 1;
  out.reserve(edges);
  auto direction = [&](std::size_t i) {  // of edge i, or zero when it has no length
    const glm::vec3 d = line.points_mm[(i + 1) % n] - line.points_mm[i % n];
    const float len = glm::length(d);
    return len > 0.0f ? d / len : glm::vec3(0.0f);
  };
  for (std::size_t i = 0; i < edges; ++i) {
    const glm::vec3& a = line.points_mm[i];
    const glm::vec3& b = line.points_mm[(i + 1) % n];
    SegmentInstance s{glm::vec4(a, r), glm::vec4(b, r), rgba, flags};
    const glm::vec3 d = direction(i);
    // The joints' bisecting planes (none where an edge is degenerate or turns back).
    if (i > 0 || line.closed) {
      const glm::vec3 m = direction((i + edges - 1) % edges) + d;
      if (glm::length(m) > 1e-3f && d != glm::vec3(0.0f)) {
        s.joint_a = pack_unit_vector(glm::normalize(m));
        s.flags |= kSegmentJointA;
      }
    }
    if (i + 1 < edges || line.closed) {
      const glm::vec3 m = d + direction((i + 1) % edges);
      if (glm::length(m) > 1e-3f && d != glm::vec3(0.0f)) {
        s.joint_b = pack_unit_vector(glm::normalize(m));
        s.flags |= kSegmentJointB;
      }
    }
    out.push_back(s);
  }
  return out;
}

std::vector<SegmentInstance> point_discs(const PointsDrawable& points) {
  std::vector<SegmentInstance> out;
  out.reserve(points.points_mm.size());
  const float r = 0.5f * points.diameter_mm;
  const std::uint32_t rgba = pack_rgba(points.color);
  for (const glm::vec3& p : points.points_mm)
    out.push_back({glm::vec4(p, r), glm::vec4(p, r), rgba, kSegmentMinPixel});
  return out;
}

void mesh_vertices(const MeshDrawable& mesh, std::vector<MeshVertex>& vertices, std::vector<std::uint32_t>& indices) {
  SPATIAL_ASSERT(mesh.indices.size() % 3 == 0, "MeshDrawable: the index count is not a multiple of 3");
  SPATIAL_ASSERT(mesh.normals.empty() || mesh.normals.size() == mesh.positions_mm.size(),
                 "MeshDrawable: normals and positions differ in count");
  const std::uint32_t rgba = pack_rgba(mesh.color);
  vertices.clear();
  indices.clear();
  if (!mesh.normals.empty() || mesh.smooth) {
    std::vector<glm::vec3> normals = mesh.normals;
    if (normals.empty()) {
      // Area-weighted vertex normals, oriented like the first triangle's winding.
      normals.assign(mesh.positions_mm.size(), glm::vec3(0.0f));
      for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        const std::uint32_t i = mesh.indices[t], j = mesh.indices[t + 1], k = mesh.indices[t + 2];
        const glm::vec3 n = glm::cross(mesh.positions_mm.at(j) - mesh.positions_mm.at(i),
                                       mesh.positions_mm.at(k) - mesh.positions_mm.at(i));
        normals[i] += n;
        normals[j] += n;
        normals[k] += n;
      }
      for (glm::vec3& n : normals) {
        const float len = glm::length(n);
        n = len > 0.0f ? n / len : glm::vec3(1, 0, 0);
      }
    }
    vertices.reserve(mesh.positions_mm.size());
    for (std::size_t i = 0; i < mesh.positions_mm.size(); ++i)
      vertices.push_back({mesh.positions_mm[i], normals[i], rgba});
    indices = mesh.indices;
    return;
  }
  // Flat shading: one vertex per corner.
  vertices.reserve(mesh.indices.size());
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const glm::vec3 a = mesh.positions_mm.at(mesh.indices[t]), b = mesh.positions_mm.at(mesh.indices[t + 1]),
                    c = mesh.positions_mm.at(mesh.indices[t + 2]);
    glm::vec3 n = glm::cross(b - a, c - a);
    const float len = glm::length(n);
    n = len > 0.0f ? n / len : glm::vec3(1, 0, 0);
    for (const glm::vec3& p : {a, b, c}) {
      indices.push_back(static_cast<std::uint32_t>(vertices.size()));
      vertices.push_back({p, n, rgba});
    }
  }
}

namespace {
// stb_easy_font's glyphs are about 7 units tall with 12-unit line spacing, y down.
constexpr float kFontLineUnits = 12.0f;
}  // namespace

float label_width_mm(std::string_view text, float height_mm) {
  std::string s(text);
  return static_cast<float>(stb_easy_font_width(s.data())) * height_mm / kFontLineUnits;
}

void label_mesh(const LabelDrawable& label, std::vector<MeshVertex>& vertices, std::vector<std::uint32_t>& indices) {
  vertices.clear();
  indices.clear();
  if (label.text.empty()) return;
  // stb_easy_font emits 4 vertices (x, y, z, rgba) = 16 bytes per quad: up to 9 quads (576 bytes) for
  // letters like B, R or 8; a smaller buffer silently drops the last strokes.
  std::vector<char> buffer(label.text.size() * 640 + 64);
  std::string text = label.text;
  const int quads = stb_easy_font_print(0.0f, 0.0f, text.data(), nullptr, buffer.data(), static_cast<int>(buffer.size()));
  const float scale = label.height_mm / kFontLineUnits;
  const glm::vec3 right = glm::normalize(label.right), up = glm::normalize(label.up);
  const glm::vec3 normal = glm::cross(right, up);
  const std::uint32_t rgba = pack_rgba(label.color);
  vertices.reserve(static_cast<std::size_t>(quads) * 4);
  indices.reserve(static_cast<std::size_t>(quads) * 6);
  const float* v = reinterpret_cast<const float*>(buffer.data());
  for (int q = 0; q < quads; ++q) {
    const std::uint32_t base = static_cast<std::uint32_t>(vertices.size());
    for (int k = 0; k < 4; ++k) {
      const float* p = v + (q * 4 + k) * 4;
      vertices.push_back({label.origin_mm + right * (p[0] * scale) - up * (p[1] * scale), normal, rgba});
    }
    for (std::uint32_t i : {0u, 1u, 2u, 0u, 2u, 3u}) indices.push_back(base + i);
  }
}

}  // namespace spatial::render
