// Our kernel against OpenCASCADE's Geom_BSplineCurve / Geom_BSplineSurface on
// random rational inputs (OpenCASCADE: test-only reference).
#include <gtest/gtest.h>

#include <Geom_BSplineCurve.hxx>
#include <Geom_BSplineSurface.hxx>
#include <TColStd_Array1OfInteger.hxx>
#include <TColStd_Array1OfReal.hxx>
#include <TColStd_Array2OfReal.hxx>
#include <TColgp_Array1OfPnt.hxx>
#include <TColgp_Array2OfPnt.hxx>
#include <cstdio>
#include <random>

#include "engine/geom/curve_edit.h"
#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"
#include "geom_fixtures.h"

namespace spatial::geom {
namespace {

Vec3 to_vec(const gp_Pnt& p) { return {p.X(), p.Y(), p.Z()}; }
Vec3 to_vec(const gp_Vec& v) { return {v.X(), v.Y(), v.Z()}; }

// OpenCASCADE takes distinct knots and multiplicities, 1-based.
void split_knots(const std::vector<double>& knots, TColStd_Array1OfReal& values, TColStd_Array1OfInteger& mults) {
  const auto km = knot_multiplicities(knots);
  values.Resize(1, static_cast<int>(km.size()), false);
  mults.Resize(1, static_cast<int>(km.size()), false);
  for (std::size_t k = 0; k < km.size(); ++k) {
    values.SetValue(static_cast<int>(k) + 1, km[k].value);
    mults.SetValue(static_cast<int>(k) + 1, km[k].multiplicity);
  }
}

Handle(Geom_BSplineCurve) to_occt(const NurbsCurve& c) {
  TColgp_Array1OfPnt poles(1, c.count());
  TColStd_Array1OfReal weights(1, c.count());
  for (int i = 0; i < c.count(); ++i) {
    const Vec3& p = c.points[static_cast<std::size_t>(i)];
    poles.SetValue(i + 1, gp_Pnt(p.x, p.y, p.z));
    weights.SetValue(i + 1, c.weight(i));
  }
  TColStd_Array1OfReal knots(1, 1);
  TColStd_Array1OfInteger mults(1, 1);
  split_knots(c.knots, knots, mults);
  return new Geom_BSplineCurve(poles, weights, knots, mults, c.degree);
}

Handle(Geom_BSplineSurface) to_occt(const NurbsSurface& s) {
  TColgp_Array2OfPnt poles(1, s.count_u, 1, s.count_v);
  TColStd_Array2OfReal weights(1, s.count_u, 1, s.count_v);
  for (int i = 0; i < s.count_u; ++i)
    for (int j = 0; j < s.count_v; ++j) {
      const Vec3& p = s.point(i, j);
      poles.SetValue(i + 1, j + 1, gp_Pnt(p.x, p.y, p.z));
      weights.SetValue(i + 1, j + 1, s.weight(i, j));
    }
  TColStd_Array1OfReal ku(1, 1), kv(1, 1);
  TColStd_Array1OfInteger mu(1, 1), mv(1, 1);
  split_knots(s.knots_u, ku, mu);
  split_knots(s.knots_v, kv, mv);
  return new Geom_BSplineSurface(poles, weights, ku, kv, mu, mv, s.degree_u, s.degree_v);
}

double rel(const Vec3& a, const Vec3& b) { return glm::length(a - b) / (1.0 + glm::length(b)); }

TEST(OcctReference, CurvesAgreeOnRandomRationalInputs) {
  std::mt19937 rng(2024);
  double worst_ours = 0.0, worst_occt = 0.0;
  for (int trial = 0; trial < 200; ++trial) {
    const int p = 1 + trial % 6;
    const double lo = trial % 3 == 0 ? -50.0 : 0.0, hi = lo + (trial % 2 ? 1.0 : 1e3);
    const NurbsCurve c = testing::random_curve(rng, p, p + 1 + trial % 9, trial % 4 != 0, lo, hi);
    const Handle(Geom_BSplineCurve) ref = to_occt(c);
    std::uniform_real_distribution<double> pick(lo, hi);
    for (int k = 0; k < 25; ++k) {
      const double u = k == 0 ? lo : k == 1 ? hi : pick(rng);
      gp_Pnt p0;
      gp_Vec v1, v2;
      ref->D2(u, p0, v1, v2);
      const CurveDerivatives d = derivatives(c, u);
      EXPECT_LT(rel(d.point, to_vec(p0)), 1e-12) << trial << " u=" << u;
      EXPECT_LT(rel(d.d1, to_vec(v1)), 1e-9) << trial << " u=" << u;
      EXPECT_LT(rel(d.d2, to_vec(v2)), 1e-7) << trial << " u=" << u;
    }
    // Degree elevation agrees in shape with OpenCASCADE's own.
    if (trial % 5 == 0) {
      const NurbsCurve e = elevate_degree(c, 2);
      Handle(Geom_BSplineCurve) re = Handle(Geom_BSplineCurve)::DownCast(ref->Copy());
      re->IncreaseDegree(p + 2);
      EXPECT_EQ(e.count(), re->NbPoles()) << trial;
      for (int k = 0; k <= 20; ++k) {
        const double u = lo + (hi - lo) * k / 20.0;
        // Both elevated curves stay on the original (OpenCASCADE's own rounding
        // is of the same order as ours, so each is compared with the source).
        const Vec3 original = evaluate(c, u);
        EXPECT_LT(rel(evaluate(e, u), original), 1e-13) << trial << " p=" << p << " n=" << c.count() << " lo=" << lo
                                                        << " hi=" << hi << " rational=" << c.rational();
        EXPECT_LT(rel(evaluate(e, u), to_vec(re->Value(u))), 1e-10) << trial;
        worst_ours = std::max(worst_ours, rel(evaluate(e, u), original));
        worst_occt = std::max(worst_occt, rel(to_vec(re->Value(u)), original));
      }
    }
  }
  RecordProperty("elevation_worst_relative_ours", std::to_string(worst_ours));
  RecordProperty("elevation_worst_relative_occt", std::to_string(worst_occt));
  std::printf("degree elevation, worst relative deviation from the source curve: ours %.3g, OpenCASCADE %.3g\n",
              worst_ours, worst_occt);
}

TEST(OcctReference, SurfacesAgreeOnRandomRationalInputs) {
  std::mt19937 rng(77);
  for (int trial = 0; trial < 80; ++trial) {
    const int p = 1 + trial % 4, q = 1 + (trial / 4) % 4;
    const NurbsSurface s = testing::random_surface(rng, p, q, p + 1 + trial % 5, q + 2 + trial % 4, trial % 3 != 0);
    const Handle(Geom_BSplineSurface) ref = to_occt(s);
    std::uniform_real_distribution<double> pu(0.0, 1.0), pv(-2.0, 3.0);
    for (int k = 0; k < 20; ++k) {
      const double u = k == 0 ? 0.0 : k == 1 ? 1.0 : pu(rng), v = k == 0 ? -2.0 : k == 1 ? 3.0 : pv(rng);
      gp_Pnt p0;
      gp_Vec du, dv, duu, dvv, duv;
      ref->D2(u, v, p0, du, dv, duu, dvv, duv);
      const SurfaceDerivatives d = derivatives(s, u, v);
      EXPECT_LT(rel(d.point, to_vec(p0)), 1e-12) << trial;
      EXPECT_LT(rel(d.du, to_vec(du)), 1e-9) << trial;
      EXPECT_LT(rel(d.dv, to_vec(dv)), 1e-9) << trial;
      EXPECT_LT(rel(d.duu, to_vec(duu)), 1e-7) << trial;
      EXPECT_LT(rel(d.duv, to_vec(duv)), 1e-7) << trial;
      EXPECT_LT(rel(d.dvv, to_vec(dvv)), 1e-7) << trial;
    }
  }
}

}  // namespace
}  // namespace spatial::geom
