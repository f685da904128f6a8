#include "game/document/guide_import.h"

#include <tiny_obj_loader.h>

#include <cmath>

#include "game/document/editor.h"

namespace spatial::document {

Result<std::vector<geom::Vec3>> read_obj_triangles(const std::string& path) {
  tinyobj::ObjReaderConfig config;
  config.triangulate = true;
  config.vertex_color = false;
  config.mtl_search_path = "";  // materials are not needed; a missing .mtl is only a warning
  tinyobj::ObjReader reader;
  if (!reader.ParseFromFile(path, config))
    return make_error("cannot read guide " + path + ": " + (reader.Error().empty() ? "unreadable" : reader.Error()));
  const auto& attrib = reader.GetAttrib();
  std::vector<geom::Vec3> out;
  for (const auto& shape : reader.GetShapes()) {
    std::size_t offset = 0;
    for (std::size_t f = 0; f < shape.mesh.num_face_vertices.size(); ++f) {
      const std::size_t n = shape.mesh.num_face_vertices[f];
      if (n == 3)
        for (std::size_t k = 0; k < 3; ++k) {
          const int v = shape.mesh.indices[offset + k].vertex_index;
          if (v < 0 || std::size_t(3 * v + 2) >= attrib.vertices.size())
            return make_error("guide " + path + ": face " + std::to_string(f) + " refers to a missing vertex");
          const geom::Vec3 p(attrib.vertices[std::size_t(3 * v)], attrib.vertices[std::size_t(3 * v + 1)],
                             attrib.vertices[std::size_t(3 * v + 2)]);
          if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
            return make_error("guide " + path + ": vertex " + std::to_string(v) + " is not finite");
          out.push_back(p);
        }
      offset += n;
    }
  }
  if (out.empty()) return make_error("guide " + path + " has no faces");
  return out;
}

namespace {

Status guide_import_obj(CommandContext& ctx) {
  const std::string file = ctx.params.at("file").get<std::string>();
  auto triangles = read_obj_triangles(file);
  if (!triangles) return triangles.error();
  geom::Vec3 offset(0.0);
  if (ctx.params.contains("offset")) {
    const auto& o = ctx.params["offset"];
    offset = {o.at(0).get<double>(), o.at(1).get<double>(), o.at(2).get<double>()};
  }
  const double scale = ctx.params.value("scale", 1.0);
  if (!(scale > 0.0)) return make_error("guide.import_obj: scale must be positive");
  nlohmann::json points = nlohmann::json::array();
  for (const geom::Vec3& p : *triangles) {
    const geom::Vec3 q = offset + scale * p;
    points.push_back({q.x, q.y, q.z});
  }
  ObjectId layer = ctx.doc.settings().active_layer;
  if (ctx.params.contains("layer")) layer = ctx.params["layer"].get<ObjectId>();
  const ObjectId id = ctx.doc.allocate_id();
  ctx.created.push_back(id);
  nlohmann::json obj = {{"id", id}, {"kind", kGuide}, {"layer", layer}, {"shape", "mesh"}, {"points", points}};
  if (ctx.params.contains("name")) obj["name"] = ctx.params["name"];
  return ctx.tx.put(obj);
}

}  // namespace
}  // namespace spatial::document

SPATIAL_REGISTER_COMMAND("guide.import_obj", "A known structure from an OBJ file {file, offset, scale, name}",
                         spatial::document::guide_import_obj)
