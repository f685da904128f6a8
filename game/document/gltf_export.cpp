#include "game/document/gltf_export.h"

#include <tiny_gltf.h>

#include <cstring>
#include <map>

#include "engine/geom/tessellate.h"
#include "game/document/obj_export.h"
#include "game/document/object_kind.h"

namespace spatial::document {

namespace {

std::array<float, 3> to_gltf(const geom::Vec3& p) {
  return {static_cast<float>(p.y / 1000.0), static_cast<float>(p.z / 1000.0), static_cast<float>(p.x / 1000.0)};
}
std::array<float, 3> dir_to_gltf(const geom::Vec3& n) {
  return {static_cast<float>(n.y), static_cast<float>(n.z), static_cast<float>(n.x)};
}

struct Builder {
  tinygltf::Model model;
  std::vector<unsigned char>& data() { return model.buffers[0].data; }

  int view(const void* bytes, std::size_t size, int target) {
    while (data().size() % 4) data().push_back(0);
    tinygltf::BufferView v;
    v.buffer = 0;
    v.byteOffset = data().size();
    v.byteLength = size;
    v.target = target;
    const auto* b = static_cast<const unsigned char*>(bytes);
    data().insert(data().end(), b, b + size);
    model.bufferViews.push_back(v);
    return static_cast<int>(model.bufferViews.size()) - 1;
  }
  int vec3_accessor(const std::vector<std::array<float, 3>>& v, bool with_bounds) {
    tinygltf::Accessor a;
    a.bufferView = view(v.data(), v.size() * sizeof(v[0]), TINYGLTF_TARGET_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
    a.count = v.size();
    a.type = TINYGLTF_TYPE_VEC3;
    if (with_bounds) {  // required for POSITION
      std::array<double, 3> lo{1e30, 1e30, 1e30}, hi{-1e30, -1e30, -1e30};
      for (const auto& p : v)
        for (int c = 0; c < 3; ++c) lo[c] = std::min(lo[c], double(p[c])), hi[c] = std::max(hi[c], double(p[c]));
      a.minValues.assign(lo.begin(), lo.end());
      a.maxValues.assign(hi.begin(), hi.end());
    }
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
  }
  int index_accessor(const std::vector<std::uint32_t>& idx) {
    tinygltf::Accessor a;
    a.bufferView = view(idx.data(), idx.size() * sizeof(std::uint32_t), TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
    a.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
    a.count = idx.size();
    a.type = TINYGLTF_TYPE_SCALAR;
    model.accessors.push_back(a);
    return static_cast<int>(model.accessors.size()) - 1;
  }
  std::map<std::array<double, 4>, int> materials;
  int material(const nlohmann::json& style) {
    std::array<double, 4> c{0.1, 0.1, 0.1, 1.0};
    if (style.is_object() && style.contains("colour"))
      for (std::size_t k = 0; k < 4; ++k) c[k] = style["colour"][k].get<double>();
    auto it = materials.find(c);
    if (it != materials.end()) return it->second;
    tinygltf::Material m;
    m.name = "colour";
    m.pbrMetallicRoughness.baseColorFactor = {c[0], c[1], c[2], c[3]};
    m.pbrMetallicRoughness.metallicFactor = 0.0;
    m.doubleSided = true;
    model.materials.push_back(m);
    return materials[c] = static_cast<int>(model.materials.size()) - 1;
  }
  void add_node(const std::string& name, tinygltf::Primitive prim) {
    tinygltf::Mesh mesh;
    mesh.name = name;
    mesh.primitives.push_back(std::move(prim));
    model.meshes.push_back(std::move(mesh));
    tinygltf::Node node;
    node.name = name;
    node.mesh = static_cast<int>(model.meshes.size()) - 1;
    model.nodes.push_back(node);
    model.scenes[0].nodes.push_back(static_cast<int>(model.nodes.size()) - 1);
  }
};

}  // namespace

Status export_gltf(const Document& doc, const std::string& path, double tol, const geom::TessellationBudget& budget,
                   std::vector<std::string>* warnings) {
  Builder b;
  b.model.asset.version = "2.0";
  b.model.asset.generator = "Spatial Sketch";
  b.model.buffers.resize(1);
  b.model.scenes.resize(1);
  b.model.defaultScene = 0;
  // Everything read (and refused) first, then tessellated within the budget.
  std::vector<std::string> names;
  std::vector<nlohmann::json> styles;
  std::vector<geom::Shape> shapes;
  for (ObjectId id : doc.ids()) {
    std::vector<geom::Shape> own = export_shapes(doc, id);  // its kind's (object_kind.h)
    if (own.empty()) continue;
    const nlohmann::json style = doc.get(id)->value("style", nlohmann::json());
    const std::string name = kind_of(doc, id)->name + " " + std::to_string(id);
    for (std::size_t k = 0; k < own.size(); ++k) {
      names.push_back(own.size() > 1 ? name + "." + std::to_string(k) : name);
      if (Status valid = std::visit([&](const auto& g) { return geom::validate(g, names.back()); }, own[k]); !valid)
        return make_error("glTF export refused: " + valid.error().message);
      styles.push_back(style);
      shapes.push_back(std::move(own[k]));
    }
  }
  const std::vector<geom::Tessellated> parts = geom::tessellate_all(shapes, {.chord = tol}, budget);
  std::vector<std::string> messages;
  for (std::size_t k = 0; k < parts.size(); ++k)
    if (geom::report_of(parts[k]).coarsened)
      messages.push_back("glTF export: " + geom::coarsening_message(names[k], geom::report_of(parts[k])));
  report_tessellation_warnings(messages, warnings);

  for (std::size_t k = 0; k < parts.size(); ++k) {
    tinygltf::Primitive prim;
    if (const auto* mesh = std::get_if<geom::SurfaceMesh>(&parts[k])) {
      std::vector<std::array<float, 3>> pos, nrm;
      for (const geom::Vec3& p : mesh->positions) pos.push_back(to_gltf(p));
      for (const geom::Vec3& n : mesh->normals) nrm.push_back(dir_to_gltf(n));
      prim.mode = TINYGLTF_MODE_TRIANGLES;
      prim.attributes["POSITION"] = b.vec3_accessor(pos, true);
      prim.attributes["NORMAL"] = b.vec3_accessor(nrm, false);
      prim.indices = b.index_accessor(mesh->indices);
    } else {
      std::vector<std::array<float, 3>> pos;
      for (const geom::Vec3& p : std::get<geom::Polyline>(parts[k]).points) pos.push_back(to_gltf(p));
      prim.mode = TINYGLTF_MODE_LINE_STRIP;
      prim.attributes["POSITION"] = b.vec3_accessor(pos, true);
    }
    prim.material = b.material(styles[k]);
    b.add_node(names[k], std::move(prim));
  }
  tinygltf::TinyGLTF writer;
  if (!writer.WriteGltfSceneToFile(&b.model, path, true, true, true, false))
    return make_error("cannot write the glTF file '" + path + "'");
  return {};
}

}  // namespace spatial::document
