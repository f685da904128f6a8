#include "engine/geom/subdivision_surface.h"

#include <opensubdiv/bfr/refinerSurfaceFactory.h>
#include <opensubdiv/bfr/surface.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <cmath>
#include <string>

#include "engine/core/assert.h"

namespace spatial::geom {

namespace osd = OpenSubdiv;

struct SubdivisionSurface::Impl {
  SubdivisionCage cage;
  std::unique_ptr<osd::Far::TopologyRefiner> refiner;
  std::unique_ptr<osd::Bfr::RefinerSurfaceFactory<>> factory;
  std::vector<osd::Bfr::Surface<double>> surfaces;  // one per face
  std::vector<std::vector<double>> patch_points;    // per face, xyz interleaved
  std::vector<int> face_offsets;

  void prepare_points() {
    const osd::Bfr::Surface<double>::PointDescriptor desc(3);
    for (std::size_t f = 0; f < surfaces.size(); ++f) {
      if (!surfaces[f].IsValid()) continue;
      patch_points[f].resize(static_cast<std::size_t>(surfaces[f].GetNumPatchPoints()) * 3);
      surfaces[f].PreparePatchPoints(&cage.points[0].x, desc, patch_points[f].data(), desc);
    }
  }
};

SubdivisionCage grid_cage(int rows, int columns, std::vector<Vec3> points) {
  SPATIAL_ASSERT(rows >= 2 && columns >= 2 && points.size() == static_cast<std::size_t>(rows * columns),
                 "grid_cage: need rows x columns points, at least 2 x 2");
  SubdivisionCage cage;
  cage.points = std::move(points);
  for (int r = 0; r + 1 < rows; ++r)
    for (int c = 0; c + 1 < columns; ++c) {
      cage.face_sizes.push_back(4);
      cage.face_indices.insert(cage.face_indices.end(), {r * columns + c, (r + 1) * columns + c,
                                                         (r + 1) * columns + c + 1, r * columns + c + 1});
    }
  return cage;
}

Result<SubdivisionSurface> SubdivisionSurface::create(SubdivisionCage cage, CageBoundary boundary) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be tightly packed for OpenSubdiv");
  const int n_points = static_cast<int>(cage.points.size());
  if (cage.face_sizes.empty()) return make_error("subdivision cage: no faces");
  for (int i = 0; i < n_points; ++i) {
    const Vec3& p = cage.points[static_cast<std::size_t>(i)];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
      return make_error("subdivision cage: point " + std::to_string(i) + " is not finite");
  }
  std::size_t total = 0;
  for (std::size_t f = 0; f < cage.face_sizes.size(); ++f) {
    if (cage.face_sizes[f] < 3)
      return make_error("subdivision cage: face " + std::to_string(f) + " has " + std::to_string(cage.face_sizes[f]) +
                        " vertices (at least 3)");
    total += static_cast<std::size_t>(cage.face_sizes[f]);
  }
  if (total != cage.face_indices.size())
    return make_error("subdivision cage: face sizes add up to " + std::to_string(total) + " but " +
                      std::to_string(cage.face_indices.size()) + " indices are given");
  for (std::size_t k = 0; k < cage.face_indices.size(); ++k)
    if (cage.face_indices[k] < 0 || cage.face_indices[k] >= n_points)
      return make_error("subdivision cage: index " + std::to_string(k) + " (" + std::to_string(cage.face_indices[k]) +
                        ") is not a point of the cage");

  auto impl = std::make_unique<Impl>();
  impl->cage = std::move(cage);
  osd::Far::TopologyDescriptor desc;
  desc.numVertices = n_points;
  desc.numFaces = static_cast<int>(impl->cage.face_sizes.size());
  desc.numVertsPerFace = impl->cage.face_sizes.data();
  desc.vertIndicesPerFace = impl->cage.face_indices.data();
  osd::Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(boundary == CageBoundary::Sharp ? osd::Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER
                                                                  : osd::Sdc::Options::VTX_BOUNDARY_EDGE_ONLY);
  using Factory = osd::Far::TopologyRefinerFactory<osd::Far::TopologyDescriptor>;
  impl->refiner.reset(Factory::Create(desc, Factory::Options(osd::Sdc::SCHEME_CATMARK, sdc)));
  if (!impl->refiner) return make_error("subdivision cage: OpenSubdiv refused the topology (non-manifold?)");
  impl->factory = std::make_unique<osd::Bfr::RefinerSurfaceFactory<>>(*impl->refiner);
  impl->surfaces.resize(impl->cage.face_sizes.size());
  impl->patch_points.resize(impl->surfaces.size());
  for (std::size_t f = 0; f < impl->surfaces.size(); ++f)
    impl->factory->InitVertexSurface(static_cast<int>(f), &impl->surfaces[f]);
  impl->prepare_points();
  return SubdivisionSurface(std::move(impl));
}

SubdivisionSurface::SubdivisionSurface(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
SubdivisionSurface::SubdivisionSurface(SubdivisionSurface&&) noexcept = default;
SubdivisionSurface& SubdivisionSurface::operator=(SubdivisionSurface&&) noexcept = default;
SubdivisionSurface::~SubdivisionSurface() = default;

int SubdivisionSurface::face_count() const { return static_cast<int>(impl_->surfaces.size()); }
bool SubdivisionSurface::has_limit(int face) const { return impl_->surfaces[static_cast<std::size_t>(face)].IsValid(); }

SubdivisionSurface::LimitPoint SubdivisionSurface::evaluate(int face, double u, double v) const {
  const auto f = static_cast<std::size_t>(face);
  SPATIAL_ASSERT(face >= 0 && f < impl_->surfaces.size() && impl_->surfaces[f].IsValid(),
                 "evaluate: face has no limit surface");
  const double uv[2] = {u, v};
  LimitPoint out;
  impl_->surfaces[f].Evaluate(uv, impl_->patch_points[f].data(), osd::Bfr::Surface<double>::PointDescriptor(3),
                              &out.point.x, &out.du.x, &out.dv.x);
  return out;
}

void SubdivisionSurface::set_points(std::span<const Vec3> points) {
  SPATIAL_ASSERT(points.size() == impl_->cage.points.size(), "set_points: the cage's point count cannot change");
  std::copy(points.begin(), points.end(), impl_->cage.points.begin());
  impl_->prepare_points();
}

std::span<const Vec3> SubdivisionSurface::points() const { return impl_->cage.points; }

SurfaceMesh SubdivisionSurface::tessellate(int segments) const {
  SPATIAL_ASSERT(segments >= 1, "tessellate: at least one segment per face");
  SurfaceMesh mesh;
  const int per = segments + 1;
  for (int f = 0; f < face_count(); ++f) {
    if (!has_limit(f) || impl_->cage.face_sizes[static_cast<std::size_t>(f)] != 4) continue;
    const auto base = static_cast<std::uint32_t>(mesh.positions.size());
    for (int a = 0; a < per; ++a)
      for (int b = 0; b < per; ++b) {
        const double u = static_cast<double>(a) / segments, v = static_cast<double>(b) / segments;
        const LimitPoint p = evaluate(f, u, v);
        const Vec3 n = glm::cross(p.du, p.dv);
        mesh.positions.push_back(p.point);
        mesh.normals.push_back(glm::length(n) > 0.0 ? glm::normalize(n) : Vec3(0.0));
        mesh.uvs.emplace_back(f + u, v);
      }
    for (int a = 0; a < segments; ++a)
      for (int b = 0; b < segments; ++b) {
        const std::uint32_t v00 = base + static_cast<std::uint32_t>(a * per + b);
        const std::uint32_t v10 = v00 + static_cast<std::uint32_t>(per), v01 = v00 + 1, v11 = v10 + 1;
        mesh.indices.insert(mesh.indices.end(), {v00, v10, v11, v00, v11, v01});
      }
  }
  return mesh;
}

}  // namespace spatial::geom
