#include "game/document/obj_export.h"

#include <cstdio>

#include "game/document/object_kind.h"

namespace spatial::document {

void report_tessellation_warnings(const std::vector<std::string>& messages, std::vector<std::string>* warnings) {
  for (const std::string& m : messages)
    if (warnings)
      warnings->push_back(m);
    else
      std::fprintf(stderr, "warning: %s\n", m.c_str());
}

Result<std::string> export_obj(const Document& doc, double tol, const geom::TessellationBudget& budget,
                               std::vector<std::string>* warnings) {
  // Everything read (and refused) first, then tessellated within the budget.
  std::vector<std::string> names, whats;
  std::vector<geom::Shape> shapes;
  for (ObjectId id : doc.ids()) {
    std::vector<geom::Shape> own = export_shapes(doc, id);  // its kind's (object_kind.h)
    if (own.empty()) continue;
    const std::string kind = kind_of(doc, id)->name;
    for (std::size_t k = 0; k < own.size(); ++k) {
      const std::string suffix = own.size() > 1 ? "_" + std::to_string(k) : "";
      names.push_back(kind + "_" + std::to_string(id) + suffix);
      whats.push_back(kind + " " + std::to_string(id) + suffix);
      if (Status valid = std::visit([&](const auto& g) { return geom::validate(g, whats.back()); }, own[k]); !valid)
        return make_error("OBJ export refused: " + valid.error().message);
      shapes.push_back(std::move(own[k]));
    }
  }
  const std::vector<geom::Tessellated> parts = geom::tessellate_all(shapes, {.chord = tol}, budget);
  std::vector<std::string> messages;
  for (std::size_t k = 0; k < parts.size(); ++k)
    if (geom::report_of(parts[k]).coarsened)
      messages.push_back("OBJ export: " + geom::coarsening_message(whats[k], geom::report_of(parts[k])));
  report_tessellation_warnings(messages, warnings);

  std::string out = "# Spatial Sketch OBJ export; units: millimetres\n";
  std::size_t vertex_base = 1, normal_base = 1;
  char buf[128];
  auto v = [&](const char* tag, const geom::Vec3& p) {
    std::snprintf(buf, sizeof buf, "%s %.9g %.9g %.9g\n", tag, p.x, p.y, p.z);
    out += buf;
  };
  for (std::size_t k = 0; k < parts.size(); ++k) {
    out += "o " + names[k] + "\n";
    if (const auto* mesh = std::get_if<geom::SurfaceMesh>(&parts[k])) {
      for (const geom::Vec3& p : mesh->positions) v("v", p);
      for (const geom::Vec3& n : mesh->normals) v("vn", n);
      for (std::size_t t = 0; t < mesh->indices.size(); t += 3) {
        const std::size_t a = mesh->indices[t] + vertex_base, b = mesh->indices[t + 1] + vertex_base,
                          c = mesh->indices[t + 2] + vertex_base;
        const std::size_t na = mesh->indices[t] + normal_base, nb = mesh->indices[t + 1] + normal_base,
                          nc = mesh->indices[t + 2] + normal_base;
        std::snprintf(buf, sizeof buf, "f %zu//%zu %zu//%zu %zu//%zu\n", a, na, b, nb, c, nc);
        out += buf;
      }
      vertex_base += mesh->positions.size();
      normal_base += mesh->normals.size();
    } else {
      const auto& line = std::get<geom::Polyline>(parts[k]);
      for (const geom::Vec3& p : line.points) v("v", p);
      out += "l";
      for (std::size_t i = 0; i < line.points.size(); ++i) out += " " + std::to_string(vertex_base + i);
      out += "\n";
      vertex_base += line.points.size();
    }
  }
  return out;
}

}  // namespace spatial::document
