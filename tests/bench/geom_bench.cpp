// Geometry kernel benchmarks, each against a reference measured in the same
// run (docs/PERFORMANCE.md has the figures and the command):
//  - grid evaluation of a bicubic 6x6 surface vs OpenCASCADE Geom_BSplineSurface::D0;
//  - re-evaluation after moving one control point vs OpenSubdiv limit stencils;
//  - tessellation of a 16x16 bicubic surface to 0.1 mm, and re-tessellation after a drag;
//  - fitting an 84-sample stroke (0.7 s at 120 Hz);
//  - interpolating 1,000 / 2,000 / 5,000 clicked points (the banded sparse
//    solve vs the dense FullPivLU it replaced, kept here as the reference),
//    and approximating 20,000 samples at 0.001 mm;
//  - tessellating the 10 m wave surface and a 20,000-span curve within the budget.
#include <benchmark/benchmark.h>
#include <opensubdiv/far/stencilTableFactory.h>
#include <opensubdiv/far/topologyDescriptor.h>
#include <opensubdiv/far/topologyRefinerFactory.h>

#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <cmath>
#include <Eigen/Dense>  // the dense reference solve (bench_geom links Eigen itself)
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "engine/geom/basis.h"
#include "engine/geom/fit.h"
#include "engine/geom/nurbs_surface.h"
#include "engine/geom/surface_grid.h"
#include "engine/geom/tessellate.h"

namespace {

using namespace spatial::geom;
namespace osd = OpenSubdiv;

std::vector<Vec3> wavy_net(int n, double size) {
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double x = size * i / (n - 1), y = size * j / (n - 1);
      pts.emplace_back(x, y, 0.08 * size * std::sin(x / (0.13 * size)) * std::cos(y / (0.18 * size)));
    }
  return pts;
}

std::vector<double> uniform_params(int count) {
  std::vector<double> t(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) t[static_cast<std::size_t>(k)] = static_cast<double>(k) / (count - 1);
  return t;
}

// --- Grid evaluation: ours vs OpenCASCADE ----------------------------------

void BM_GridEvaluate_Ours(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const NurbsSurface s = make_clamped_surface(3, 3, 6, 6, wavy_net(6, 200.0));
  const std::vector<double> us = uniform_params(n), vs = uniform_params(n);
  std::vector<Vec3> out(us.size() * vs.size());
  for (auto _ : state) {
    evaluate_grid(s, us, vs, out);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n * n);
}
BENCHMARK(BM_GridEvaluate_Ours)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

void BM_GridEvaluate_OpenCascade(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const std::vector<Vec3> net = wavy_net(6, 200.0);
  TColgp_Array2OfPnt poles(1, 6, 1, 6);
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) {
      const Vec3& p = net[static_cast<std::size_t>(i * 6 + j)];
      poles.SetValue(i + 1, j + 1, gp_Pnt(p.x, p.y, p.z));
    }
  // Clamped uniform cubic knots for 6 points: 0, 1/3, 2/3, 1 with end multiplicity 4.
  TColStd_Array1OfReal knots(1, 4);
  TColStd_Array1OfInteger mults(1, 4);
  for (int k = 0; k < 4; ++k) knots.SetValue(k + 1, k / 3.0), mults.SetValue(k + 1, (k == 0 || k == 3) ? 4 : 1);
  Handle(Geom_BSplineSurface) surface = new Geom_BSplineSurface(poles, knots, knots, mults, mults, 3, 3);
  const std::vector<double> us = uniform_params(n), vs = uniform_params(n);
  std::vector<gp_Pnt> out(us.size() * vs.size());
  // Same surface as ours (checked once, outside the timing).
  const NurbsSurface ours = make_clamped_surface(3, 3, 6, 6, net);
  const gp_Pnt probe = surface->Value(0.37, 0.61);
  if (glm::length(evaluate(ours, 0.37, 0.61) - Vec3(probe.X(), probe.Y(), probe.Z())) > 1e-9) {
    state.SkipWithError("OpenCASCADE surface differs from ours");
    return;
  }
  for (auto _ : state) {
    std::size_t k = 0;
    for (double u : us)
      for (double v : vs) surface->D0(u, v, out[k++]);
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(state.iterations() * n * n);
}
BENCHMARK(BM_GridEvaluate_OpenCascade)->Arg(256)->Arg(1024)->Unit(benchmark::kMillisecond);

// --- Re-evaluation after moving one control point: ours vs OpenSubdiv -------
// A regular 16 x 16 cage: its limit surface on the 13 x 13 interior faces is
// the uniform bicubic B-spline on the same points. Samples: 8 x 8 per face
// (104 x 104), the same (face, s, t) locations for both.

constexpr int kCage = 16, kPerFace = 8, kFaces = kCage - 3;

NurbsSurface uniform_bicubic(const std::vector<Vec3>& net) {
  NurbsSurface s;
  s.degree_u = s.degree_v = 3;
  s.count_u = s.count_v = kCage;
  for (int k = 0; k < kCage + 4; ++k) s.knots_u.push_back(k), s.knots_v.push_back(k);
  s.points = net;
  return s;
}

std::vector<double> face_params() {  // r + 2 + s for faces r = 1..13, s = k/8
  std::vector<double> t;
  for (int f = 1; f <= kFaces; ++f)
    for (int k = 0; k < kPerFace; ++k) t.push_back(f + 2 + static_cast<double>(k) / kPerFace);
  return t;
}

struct OsdPoint {
  double x = 0, y = 0, z = 0;
  void Clear() { x = y = z = 0; }
  void AddWithWeight(const OsdPoint& p, double w) { x += w * p.x, y += w * p.y, z += w * p.z; }
};

struct OsdStencils {
  std::unique_ptr<osd::Far::TopologyRefiner> refiner;
  std::unique_ptr<const osd::Far::LimitStencilTableReal<double>> table;
};

OsdStencils make_stencils() {
  std::vector<int> sizes, indices;
  for (int r = 0; r + 1 < kCage; ++r)
    for (int c = 0; c + 1 < kCage; ++c) {
      sizes.push_back(4);
      indices.insert(indices.end(), {r * kCage + c, (r + 1) * kCage + c, (r + 1) * kCage + c + 1, r * kCage + c + 1});
    }
  osd::Far::TopologyDescriptor desc;
  desc.numVertices = kCage * kCage;
  desc.numFaces = static_cast<int>(sizes.size());
  desc.numVertsPerFace = sizes.data();
  desc.vertIndicesPerFace = indices.data();
  osd::Sdc::Options sdc;
  sdc.SetVtxBoundaryInterpolation(osd::Sdc::Options::VTX_BOUNDARY_EDGE_AND_CORNER);
  using Factory = osd::Far::TopologyRefinerFactory<osd::Far::TopologyDescriptor>;
  OsdStencils out;
  out.refiner.reset(Factory::Create(desc, Factory::Options(osd::Sdc::SCHEME_CATMARK, sdc)));
  // Adaptive refinement: limit stencils of a uniformly refined refiner are bilinear.
  out.refiner->RefineAdaptive(osd::Far::TopologyRefiner::AdaptiveOptions(2));
  static std::vector<double> s_coords, t_coords;  // must outlive Create
  s_coords.clear(), t_coords.clear();
  for (int a = 0; a < kPerFace; ++a)
    for (int b = 0; b < kPerFace; ++b)
      s_coords.push_back(static_cast<double>(a) / kPerFace), t_coords.push_back(static_cast<double>(b) / kPerFace);
  using LimitFactory = osd::Far::LimitStencilTableFactoryReal<double>;
  LimitFactory::LocationArrayVec locations;
  // Face order matches our grid: rows (u) by face row, then columns.
  // A location's (s, t) follows the face's first edge (r,c)->(r+1,c) = u.
  for (int fr = 1; fr <= kFaces; ++fr)
    for (int fc = 1; fc <= kFaces; ++fc) {
      LimitFactory::LocationArray loc;
      loc.ptexIdx = fr * (kCage - 1) + fc;
      loc.numLocations = kPerFace * kPerFace;
      loc.s = s_coords.data();
      loc.t = t_coords.data();
      locations.push_back(loc);
    }
  out.table.reset(LimitFactory::Create(*out.refiner, locations));
  return out;
}

void BM_MoveControlPoint_Ours(benchmark::State& state) {
  std::vector<Vec3> net = wavy_net(kCage, 300.0);
  SurfaceGridEvaluator grid(uniform_bicubic(net), face_params(), face_params());
  const Vec3 base = grid.surface().point(8, 7);
  int flip = 0;
  std::int64_t touched = 0;
  for (auto _ : state) {
    const GridRect r = grid.set_control_point(8, 7, base + Vec3(0, 0, (flip ^= 1) ? 2.0 : 0.0));
    touched += r.count();
    benchmark::DoNotOptimize(grid.points().data());
  }
  state.counters["samples_updated"] = static_cast<double>(touched) / static_cast<double>(state.iterations());
  state.SetItemsProcessed(state.iterations() * grid.rows() * grid.columns());  // per sample of the whole surface
}
BENCHMARK(BM_MoveControlPoint_Ours)->Unit(benchmark::kMicrosecond);

void BM_FullReevaluation_Ours(benchmark::State& state) {
  SurfaceGridEvaluator grid(uniform_bicubic(wavy_net(kCage, 300.0)), face_params(), face_params());
  for (auto _ : state) {
    grid.evaluate_all();  // points and normals of every sample
    benchmark::DoNotOptimize(grid.points().data());
  }
  state.SetItemsProcessed(state.iterations() * grid.rows() * grid.columns());
}
BENCHMARK(BM_FullReevaluation_Ours)->Unit(benchmark::kMicrosecond);

void run_osd(benchmark::State& state, bool with_derivatives) {
  const OsdStencils st = make_stencils();
  std::vector<Vec3> net = wavy_net(kCage, 300.0);
  std::vector<OsdPoint> src(net.size());
  for (std::size_t k = 0; k < net.size(); ++k) src[k] = {net[k].x, net[k].y, net[k].z};
  const int n = st.table->GetNumStencils();
  std::vector<OsdPoint> dst(static_cast<std::size_t>(n)), du(dst.size()), dv(dst.size());
  st.table->UpdateValues(src.data(), dst.data());
  // Same samples as ours: compare one interior sample.
  SurfaceGridEvaluator ours(uniform_bicubic(net), face_params(), face_params());
  const int a = 5 * kPerFace + 3, b = 7 * kPerFace + 6;  // face row 6 (index 5), column 8, sample (3, 6)
  const std::size_t osd_index = static_cast<std::size_t>(((5 * kFaces) + 7) * kPerFace * kPerFace + 3 * kPerFace + 6);
  const Vec3 mine = ours.points()[static_cast<std::size_t>(a * ours.columns() + b)];
  if (glm::length(mine - Vec3(dst[osd_index].x, dst[osd_index].y, dst[osd_index].z)) > 1e-9) {
    state.SkipWithError("OpenSubdiv samples differ from ours");
    return;
  }
  const std::size_t moved = 8 * kCage + 7;
  const OsdPoint base = src[moved];
  int flip = 0;
  for (auto _ : state) {
    src[moved].z = base.z + ((flip ^= 1) ? 2.0 : 0.0);
    st.table->UpdateValues(src.data(), dst.data());
    if (with_derivatives) st.table->UpdateDerivs(src.data(), du.data(), dv.data());
    benchmark::DoNotOptimize(dst.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
}
void BM_MoveControlPoint_OpenSubdivStencils(benchmark::State& state) { run_osd(state, false); }
void BM_MoveControlPoint_OpenSubdivStencilsWithDerivatives(benchmark::State& state) { run_osd(state, true); }
BENCHMARK(BM_MoveControlPoint_OpenSubdivStencils)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MoveControlPoint_OpenSubdivStencilsWithDerivatives)->Unit(benchmark::kMicrosecond);

// --- Tessellation -----------------------------------------------------------

NurbsSurface patch16() { return make_clamped_surface(3, 3, 16, 16, wavy_net(16, 300.0)); }

void BM_Tessellate16x16_0p1mm(benchmark::State& state) {
  const NurbsSurface s = patch16();
  std::size_t vertices = 0;
  for (auto _ : state) {
    const SurfaceMesh mesh = tessellate(s, {.chord = 0.1});
    vertices = mesh.positions.size();
    benchmark::DoNotOptimize(mesh.indices.data());
  }
  state.counters["vertices"] = static_cast<double>(vertices);
}
BENCHMARK(BM_Tessellate16x16_0p1mm)->Unit(benchmark::kMillisecond);

void BM_Retessellate16x16_Drag(benchmark::State& state) {
  SurfaceTessellator tess(patch16(), {.chord = 0.1});
  const Vec3 base = tess.surface().point(8, 7);
  int flip = 0, replans = 0;
  std::int64_t touched = 0;
  for (auto _ : state) {
    // A drag step of 0.5 mm, back and forth.
    const auto up = tess.move_control_point(8, 7, base + Vec3(0, 0, (flip ^= 1) ? 0.5 : 0.0));
    replans += up.topology_changed;
    touched += up.rect.count();
    benchmark::DoNotOptimize(tess.mesh().positions.data());
  }
  state.counters["vertices_updated"] = static_cast<double>(touched) / static_cast<double>(state.iterations());
  state.counters["replans"] = replans;
  state.counters["vertices"] = static_cast<double>(tess.mesh().positions.size());
}
BENCHMARK(BM_Retessellate16x16_Drag)->Unit(benchmark::kMicrosecond);

// --- Stroke fitting ---------------------------------------------------------

std::vector<Vec3> stroke_84() {  // 0.7 s at 120 Hz, 0.2 mm tracker noise
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0.0, 0.2);
  std::vector<Vec3> pts;
  for (int k = 0; k < 84; ++k) {
    const double t = k / 83.0;
    pts.emplace_back(400.0 * t + g(rng), 80.0 * std::sin(2.0 * std::numbers::pi * t) + g(rng), 30.0 * t * t + g(rng));
  }
  return pts;
}

void BM_FitStroke84_Approximate(benchmark::State& state) {
  const std::vector<Vec3> pts = stroke_84();
  int count = 0;
  for (auto _ : state) {
    auto fit = approximate(pts, {.tolerance = 1.0});
    count = fit->curve.count();
    benchmark::DoNotOptimize(fit->curve.points.data());
  }
  state.counters["control_points"] = count;
}
BENCHMARK(BM_FitStroke84_Approximate)->Unit(benchmark::kMicrosecond);

void BM_FitStroke84_Incremental(benchmark::State& state) {
  const std::vector<Vec3> pts = stroke_84();
  for (auto _ : state) {
    StrokeFitter fitter;
    for (const Vec3& p : pts) fitter.add_sample(p);
    benchmark::DoNotOptimize(fitter.curve().points.data());
  }
  state.SetItemsProcessed(state.iterations() * 84);  // per sample
}
BENCHMARK(BM_FitStroke84_Incremental)->Unit(benchmark::kMicrosecond);

// --- Interpolation of many clicked points: banded vs dense -----------------------

std::vector<Vec3> helix(int n) {  // 2 mm between clicks
  std::vector<Vec3> pts;
  for (int k = 0; k < n; ++k) {
    const double a = 0.02 * k;
    pts.emplace_back(100.0 * std::cos(a), 100.0 * std::sin(a), 0.5 * k);
  }
  return pts;
}

void BM_Interpolate_Banded(benchmark::State& state) {
  const std::vector<Vec3> pts = helix(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    auto c = interpolate(pts);
    benchmark::DoNotOptimize(c->points.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Interpolate_Banded)->Arg(1000)->Arg(2000)->Arg(5000)->Unit(benchmark::kMillisecond);

// What interpolate() did before issue 19: the same system, dense, by FullPivLU.
void BM_Interpolate_DenseReference(benchmark::State& state) {
  const std::vector<Vec3> pts = helix(static_cast<int>(state.range(0)));
  const int n = static_cast<int>(pts.size()), p = 3;
  for (auto _ : state) {
    const std::vector<double> t = parameterize(pts, Parameterization::Centripetal);
    const std::vector<double> knots = averaging_knots(t, p);
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(n, n), b(n, 3);
    double basis[4];
    for (int k = 0; k < n; ++k) {
      const int span = find_span(knots, p, t[static_cast<std::size_t>(k)]);
      basis_functions(knots, p, span, t[static_cast<std::size_t>(k)], basis);
      for (int j = 0; j <= p; ++j) A(k, span - p + j) = basis[j];
      const Vec3& q = pts[static_cast<std::size_t>(k)];
      b(k, 0) = q.x, b(k, 1) = q.y, b(k, 2) = q.z;
    }
    const Eigen::FullPivLU<Eigen::MatrixXd> lu(A);
    const Eigen::MatrixXd x = lu.solve(b);
    benchmark::DoNotOptimize(x.data());
  }
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(BM_Interpolate_DenseReference)->Arg(1000)->Arg(2000)->Iterations(1)->Unit(benchmark::kMillisecond);

void BM_Approximate20000Samples_0p001mm(benchmark::State& state) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 0.2);
  std::vector<Vec3> pts;
  for (int k = 0; k < 20000; ++k) {
    const double t = k / 19999.0;
    pts.emplace_back(4000.0 * t + g(rng), 80.0 * std::sin(20.0 * t) + g(rng), g(rng));
  }
  int count = 0;
  for (auto _ : state) {
    auto fit = approximate(pts, {.tolerance = 1e-3});
    count = fit->curve.count();
    benchmark::DoNotOptimize(fit->curve.points.data());
  }
  state.counters["control_points"] = count;
}
BENCHMARK(BM_Approximate20000Samples_0p001mm)->Unit(benchmark::kMillisecond);

// --- Tessellation within the budget (issue 19 item 11) -----------------------------

void BM_Tessellate_TenMetreWaves_Budget(benchmark::State& state) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 12; ++j) pts.emplace_back(100.0 * i, 100.0 * j, (i + j) % 2 == 0 ? 10000.0 : -10000.0);
  const NurbsSurface s = make_clamped_surface(3, 3, 12, 12, pts);
  std::size_t vertices = 0;
  for (auto _ : state) {
    const SurfaceMesh mesh = tessellate(s, {.chord = 0.1});
    vertices = mesh.positions.size();
    benchmark::DoNotOptimize(mesh.positions.data());
  }
  state.counters["vertices"] = static_cast<double>(vertices);
}
BENCHMARK(BM_Tessellate_TenMetreWaves_Budget)->Unit(benchmark::kMillisecond);

void BM_Tessellate_Curve20000Spans_Budget(benchmark::State& state) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 20003; ++i) pts.emplace_back(double(i), i % 2 == 0 ? 50.0 : -50.0, 0.0);
  const NurbsCurve c = make_clamped_curve(3, pts);
  std::size_t vertices = 0;
  for (auto _ : state) {
    const Polyline line = tessellate(c, {.chord = 0.1});
    vertices = line.points.size();
    benchmark::DoNotOptimize(line.points.data());
  }
  state.counters["vertices"] = static_cast<double>(vertices);
}
BENCHMARK(BM_Tessellate_Curve20000Spans_Budget)->Unit(benchmark::kMillisecond);

}  // namespace
