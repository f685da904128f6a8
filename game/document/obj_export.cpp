#include "game/document/obj_export.h"

#include <cstdio>

#include "engine/geom/tessellate.h"

namespace spatial::document {

Result<std::string> export_obj(const Document& doc, double tol) {
  std::string out = "# Spatial Sketch OBJ export; units: millimetres\n";
  std::size_t vertex_base = 1, normal_base = 1;
  char buf[128];
  auto v = [&](const char* tag, const geom::Vec3& p) {
    std::snprintf(buf, sizeof buf, "%s %.9g %.9g %.9g\n", tag, p.x, p.y, p.z);
    out += buf;
  };
  for (ObjectId id : doc.ids()) {
    const nlohmann::json o = *doc.get(id);
    const std::string kind = o["kind"];
    const std::string what = kind + " " + std::to_string(id);
    if (kind == kSurface) {
      auto s = surface_from_json(o["surface"], what);
      if (!s) return make_error("OBJ export refused: " + s.error().message);
      const geom::SurfaceMesh mesh = geom::tessellate(*s, {.chord = tol});
      out += "o " + kind + "_" + std::to_string(id) + "\n";
      for (const geom::Vec3& p : mesh.positions) v("v", p);
      for (const geom::Vec3& n : mesh.normals) v("vn", n);
      for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const std::size_t a = mesh.indices[t] + vertex_base, b = mesh.indices[t + 1] + vertex_base,
                          c = mesh.indices[t + 2] + vertex_base;
        const std::size_t na = mesh.indices[t] + normal_base, nb = mesh.indices[t + 1] + normal_base,
                          nc = mesh.indices[t + 2] + normal_base;
        std::snprintf(buf, sizeof buf, "f %zu//%zu %zu//%zu %zu//%zu\n", a, na, b, nb, c, nc);
        out += buf;
      }
      vertex_base += mesh.positions.size();
      normal_base += mesh.normals.size();
    } else if (kind == kStroke || kind == kCurve) {
      auto c = curve_from_json(o["curve"], what);
      if (!c) return make_error("OBJ export refused: " + c.error().message);
      const geom::Polyline line = geom::tessellate(*c, {.chord = tol});
      out += "o " + kind + "_" + std::to_string(id) + "\n";
      for (const geom::Vec3& p : line.points) v("v", p);
      out += "l";
      for (std::size_t k = 0; k < line.points.size(); ++k) out += " " + std::to_string(vertex_base + k);
      out += "\n";
      vertex_base += line.points.size();
    }
  }
  return out;
}

}  // namespace spatial::document
