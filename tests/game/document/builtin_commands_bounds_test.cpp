// The built-in commands refuse numbers out of their bounds (issue 19 items 13
// and 18): NaN, infinity, tolerances that would stall the fit, degenerate
// matrices, negative widths, too many points. Each refusal names the field
// and the value, and changes nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "engine/core/format.h"
#include "game/document/editor.h"

namespace spatial::document {
namespace {

using nlohmann::json;

const double kNaN = std::numeric_limits<double>::quiet_NaN();
const double kInf = std::numeric_limits<double>::infinity();

struct World {
  ecs::Registry registry;
  Document doc{registry};
  Editor editor{doc};

  // Runs a command that must fail; returns its message, checking nothing changed.
  std::string refused(std::string_view command, const json& params) {
    const std::uint64_t before = doc.hash();
    const std::size_t steps = editor.history().size();
    auto r = editor.execute(command, params);
    EXPECT_FALSE(r) << command << " " << params.dump();
    EXPECT_EQ(doc.hash(), before);
    EXPECT_EQ(editor.history().size(), steps);
    return r ? std::string() : r.error().message;
  }
  ObjectId ok(std::string_view command, const json& params) {
    auto r = editor.execute(command, params);
    EXPECT_TRUE(r) << command << ": " << (r ? "" : r.error().message);
    return r && !r->created.empty() ? r->created[0] : 0;
  }
};

json samples(int n, double amplitude = 10.0) {
  json s = json::array();
  for (int k = 0; k < n; ++k) s.push_back({k / 120.0, 3.0 * k, amplitude * std::sin(k * 0.2), 0.5 * k});
  return s;
}

json matrix(const std::array<double, 16>& m) { return json(std::vector<double>(m.begin(), m.end())); }
constexpr std::array<double, 16> kIdentity = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};

#define EXPECT_MENTIONS(message, text) EXPECT_NE((message).find(text), std::string::npos) << (message)

TEST(StrokeDrawBounds, ToleranceOutsideItsRangeIsRefusedByName) {
  World w;
  for (double bad : {1e-300, 0.0, -1.0, 1e-4, 101.0}) {
    const std::string m = w.refused("stroke.draw", {{"samples", samples(30)}, {"tolerance_mm", bad}});
    EXPECT_MENTIONS(m, "tolerance_mm must be in [0.001, 100]");
    EXPECT_MENTIONS(m, "got " + format_number(bad));
  }
  EXPECT_MENTIONS(w.refused("stroke.draw", {{"samples", samples(30)}, {"tolerance_mm", kNaN}}), "got nan");
  EXPECT_MENTIONS(w.refused("stroke.draw", {{"samples", samples(30)}, {"tolerance_mm", kInf}}), "got inf");
  EXPECT_MENTIONS(w.refused("stroke.draw", {{"samples", samples(30)}, {"tolerance_mm", "fine"}}),
                  "tolerance_mm must be a number");
  const ObjectId id = w.ok("stroke.draw", {{"samples", samples(30)}, {"tolerance_mm", 1e-3}});
  EXPECT_EQ((*w.doc.get(id))["fit_tolerance_mm"], 1e-3);
}

TEST(StrokeDrawBounds, TwentyThousandSamplesAtTheTightestToleranceAreFitted) {
  World w;
  const ObjectId id = w.ok("stroke.draw", {{"samples", samples(20000)}, {"tolerance_mm", 1e-3}});
  ASSERT_NE(id, 0u);
  auto c = curve_from_json((*w.doc.get(id))["curve"], "stroke");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_GT(c->count(), 100);
}

TEST(StrokeDrawBounds, WidthColourAndSamplesAreChecked) {
  World w;
  EXPECT_MENTIONS(w.refused("stroke.draw", {{"samples", samples(30)}, {"width_mm", -1}}),
                  "width_mm must be in (0, 1000], got -1");
  EXPECT_MENTIONS(w.refused("stroke.draw", {{"samples", samples(30)}, {"width_mm", 0}}), "width_mm");
  EXPECT_MENTIONS(w.refused("stroke.draw", {{"samples", samples(30)}, {"width_mm", kNaN}}), "width_mm");
  EXPECT_MENTIONS(w.refused("stroke.draw", {{"samples", samples(30)}, {"colour", {1, 0, kNaN, 1}}}),
                  "colour must be [r, g, b, a], each in [0, 1]");
  EXPECT_MENTIONS(w.refused("stroke.draw", {{"samples", samples(30)}, {"colour", {2, 0, 0, 1}}}), "colour");
  json nan_sample = samples(30);
  nan_sample[7][2] = kNaN;
  EXPECT_MENTIONS(w.refused("stroke.draw", {{"samples", nan_sample}}), "samples[7] must be finite numbers");
  json far = samples(30);
  far[3][1] = 1e9;
  EXPECT_MENTIONS(w.refused("stroke.draw", {{"samples", far}}), "samples[3]'s position must have finite coordinates");
  json too_many = json::array();
  for (int k = 0; k < 100001; ++k) too_many.push_back({0.0, double(k), 0.0, 0.0});
  EXPECT_MENTIONS(w.refused("stroke.draw", {{"samples", too_many}}), "100001 samples, more than the 100000 allowed");
  json zero_q = json::array();
  for (int k = 0; k < 5; ++k) zero_q.push_back({k / 120.0, 3.0 * k, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0});
  EXPECT_MENTIONS(w.refused("ribbon.draw", {{"samples", zero_q}, {"widths_mm", {5, 5, 5, 5, 5}}}),
                  "samples[0]'s orientation is a zero quaternion");
  w.ok("stroke.draw", {{"samples", samples(30)}, {"width_mm", 2.5}, {"colour", {0.2, 0.4, 0.6, 1}}});
}

TEST(RibbonDrawBounds, WidthsAreBoundedAndFinite) {
  World w;
  json s = json::array();
  for (int k = 0; k < 4; ++k) s.push_back({k / 120.0, 10.0 * k, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0});
  EXPECT_MENTIONS(w.refused("ribbon.draw", {{"samples", s}, {"widths_mm", {5, 5, 2000, 5}}}),
                  "widths_mm[2] must be in (0, 1000], got 2000");
  EXPECT_MENTIONS(w.refused("ribbon.draw", {{"samples", s}, {"widths_mm", {5, kNaN, 5, 5}}}), "widths_mm[1]");
  w.ok("ribbon.draw", {{"samples", s}, {"widths_mm", {5, 5, 5, 5}}});
}

TEST(CurveCreateBounds, ThousandsOfPointsAreInterpolatedAndTheCountIsBounded) {
  World w;
  json pts = json::array();
  for (int k = 0; k < 5000; ++k) pts.push_back({100.0 * std::cos(0.02 * k), 100.0 * std::sin(0.02 * k), 0.5 * k});
  const ObjectId id = w.ok("curve.create", {{"points", pts}});
  ASSERT_NE(id, 0u);
  auto c = curve_from_json((*w.doc.get(id))["curve"], "curve");
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->count(), 5000);
  EXPECT_LE(glm::length(geom::evaluate(*c, 1.0) - geom::Vec3(pts[4999][0], pts[4999][1], pts[4999][2])), 1e-9);
  // Moving one of its points re-interpolates all 5,000 (banded too).
  ASSERT_TRUE(w.editor.execute("curve.move_point", {{"curve", id}, {"index", 2500}, {"position", {0, 0, 1250}}}));

  json too_many = json::array();
  for (int k = 0; k < 10001; ++k) too_many.push_back({double(k), 0.0, 0.0});
  EXPECT_MENTIONS(w.refused("curve.create", {{"points", too_many}}),
                  "points has 10001 points, more than the 10000 allowed");
}

TEST(CurveCreateBounds, PointsAndDegreeAreChecked) {
  World w;
  const json three = {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}};
  EXPECT_MENTIONS(w.refused("curve.create", {{"points", {{0, 0, 0}, {10, kNaN, 0}, {20, 0, 3}}}}),
                  "points[1] must have finite coordinates");
  EXPECT_MENTIONS(w.refused("curve.create", {{"points", {{0, 0, 0}, {10, 5, kInf}}}}), "points[1]");
  EXPECT_MENTIONS(w.refused("curve.create", {{"points", {{0, 0, 0}, {10, 5}}}}), "points[1] must be [x, y, z]");
  EXPECT_MENTIONS(w.refused("curve.create", {{"points", three}, {"degree", 16}}),
                  "degree must be an integer in [1, 15], got 16");
  EXPECT_MENTIONS(w.refused("curve.create", {{"points", three}, {"degree", 0}}), "degree");
  EXPECT_MENTIONS(w.refused("curve.create", {{"points", three}, {"degree", 2.5}}), "got 2.5");
  EXPECT_MENTIONS(w.refused("curve.create", {{"points", three}, {"width_mm", -1}}), "width_mm");
  const ObjectId id = w.ok("curve.create", {{"points", three}, {"degree", 2}});
  EXPECT_MENTIONS(w.refused("curve.move_point", {{"curve", id}, {"index", 1}, {"position", {kNaN, 0, 0}}}),
                  "position must have finite coordinates");
}

TEST(MatrixBounds, ObjectMoveRefusesDegenerateAndNonFiniteMatrices) {
  World w;
  const ObjectId id = w.ok("curve.create", {{"points", {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}}}});
  auto move = [&](const std::array<double, 16>& m) {
    return w.refused("object.move", {{"objects", {id}}, {"matrix", matrix(m)}});
  };
  EXPECT_MENTIONS(move({}), "matrix must be affine");  // all zero: its last row is 0
  std::array<double, 16> zero_linear{};
  zero_linear[15] = 1.0;
  EXPECT_MENTIONS(move(zero_linear), "matrix column 0 (the x axis) scales by 0, outside [0.001, 1000]");
  std::array<double, 16> flat = kIdentity;  // z axis along x: the axes are coplanar
  flat[8] = 1.0, flat[10] = 0.0;
  EXPECT_MENTIONS(move(flat), "matrix is degenerate");
  std::array<double, 16> huge = kIdentity;
  huge[5] = 1e4;
  EXPECT_MENTIONS(move(huge), "matrix column 1 (the y axis) scales by 10000");
  std::array<double, 16> nan = kIdentity;
  nan[6] = kNaN;
  EXPECT_MENTIONS(move(nan), "matrix[6] (column 1, row 2) is not finite: nan");
  std::array<double, 16> far = kIdentity;
  far[13] = 1e12;
  EXPECT_MENTIONS(move(far), "matrix translation (matrix[13])");
  EXPECT_MENTIONS(w.refused("object.move", {{"objects", {id}}, {"offset", {0, kInf, 0}}}),
                  "offset must have finite coordinates");
  EXPECT_MENTIONS(w.refused("object.move", {{"objects", {id}}, {"matrix", {1, 2, 3}}}), "matrix must be 16 numbers");
  EXPECT_MENTIONS(w.refused("object.copy", {{"objects", {id}}, {"matrix", matrix({})}}), "matrix must be affine");
  // A rotation, a mirror with a scale, and a translation are fine.
  const double c = std::cos(0.3), s = std::sin(0.3);
  ASSERT_TRUE(w.editor.execute(
      "object.move", {{"objects", {id}}, {"matrix", matrix({c, s, 0, 0, -s, c, 0, 0, 0, 0, 1, 0, 5, 6, 7, 1})}}));
  ASSERT_TRUE(w.editor.execute(
      "object.move", {{"objects", {id}}, {"matrix", matrix({-2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 2, 0, 0, 0, 0, 1})}}));
  ASSERT_TRUE(w.editor.execute("object.move", {{"objects", {id}}, {"offset", {1, 2, 3}}}));
}

TEST(MatrixBounds, WorkspaceSetRefusesTheAllZeroMatrix) {
  World w;
  EXPECT_MENTIONS(w.refused("workspace.set", {{"matrix", matrix({})}}), "matrix must be affine");
  std::array<double, 16> zero_linear{};
  zero_linear[15] = 1.0;
  EXPECT_MENTIONS(w.refused("workspace.set", {{"matrix", matrix(zero_linear)}}), "scales by 0");
  std::array<double, 16> projective = kIdentity;
  projective[3] = 0.5;
  EXPECT_MENTIONS(w.refused("workspace.set", {{"matrix", matrix(projective)}}), "got [0.5, 0, 0, 1]");
  std::array<double, 16> half = kIdentity;
  half[0] = half[5] = half[10] = 0.5;
  half[12] = 100.0;
  ASSERT_TRUE(w.editor.execute("workspace.set", {{"matrix", matrix(half)}}));
  EXPECT_EQ(w.doc.settings().workspace[0][0], 0.5);
}

TEST(OtherBounds, MirrorPlanesAndSurfaceParametersAreFinite) {
  World w;
  const ObjectId a = w.ok("curve.create", {{"points", {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}}}});
  const ObjectId b = w.ok("curve.create", {{"points", {{0, 0, 50}, {10, 5, 50}, {20, 0, 53}}}});
  EXPECT_MENTIONS(w.refused("object.mirror", {{"object", a}, {"plane", {0, kNaN, 0, 0}}}),
                  "plane[1] must be a finite number");
  EXPECT_MENTIONS(w.refused("object.mirror", {{"object", a}, {"plane", {0, 1, 0, 1e300}}}), "farther than 1e+06 mm");
  EXPECT_MENTIONS(w.refused("surface.create_extrude", {{"curves", {a}}, {"offset", {0, 0, kInf}}}),
                  "offset must have finite coordinates");
  EXPECT_MENTIONS(w.refused("surface.create_loft", {{"curves", {a, b}}, {"degree_v", 99}}), "degree_v");
  EXPECT_MENTIONS(w.refused("surface.create_t_type", {{"curves", {a, b}}, {"crossing_tolerance_mm", kNaN}}),
                  "crossing_tolerance_mm must be in");
  EXPECT_MENTIONS(w.refused("surface.create_ruled", {{"curves", {a, b}}, {"width_mm", kInf}}), "width_mm");
  EXPECT_MENTIONS(w.refused("object.set_style", {{"objects", {a}}, {"width_mm", -1}}), "width_mm must be in (0, 1000]");
  EXPECT_MENTIONS(w.refused("guide.create", {{"points", {{0, 0, kNaN}}}}), "points[0]");
  const ObjectId s = w.ok("surface.create_ruled", {{"curves", {a, b}}});
  EXPECT_MENTIONS(w.refused("surface.move_point", {{"surface", s}, {"i", 0}, {"j", 0}, {"position", {kNaN, 0, 0}}}),
                  "position");
  w.ok("object.mirror", {{"object", a}, {"plane", {0, 1, 0, 0}}});
}

TEST(OtherBounds, IndicesAreNonNegativeIntegers) {
  World w;
  const ObjectId stroke = w.ok("stroke.draw", {{"samples", samples(30)}});
  EXPECT_MENTIONS(w.refused("stroke.erase_part", {{"stroke", stroke}, {"from", kNaN}, {"to", 5}}),
                  "from must be a non-negative integer, got nan");
  EXPECT_MENTIONS(w.refused("stroke.erase_part", {{"stroke", stroke}, {"from", 2}, {"to", -1}}), "to must be");
  const ObjectId curve = w.ok("curve.create", {{"points", {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}}}});
  EXPECT_MENTIONS(w.refused("curve.move_point", {{"curve", curve}, {"index", 1.5}, {"position", {0, 0, 0}}}),
                  "index must be a non-negative integer, got 1.5");
  EXPECT_MENTIONS(w.refused("object.delete", {{"objects", {stroke, kNaN}}}),
                  "objects must be an object id (a non-negative integer), got null");  // JSON writes NaN as null
  EXPECT_MENTIONS(w.refused("curve.move_point", {{"curve", 2.5}, {"index", 0}, {"position", {0, 0, 0}}}),
                  "curve must be an object id");
  w.ok("stroke.erase_part", {{"stroke", stroke}, {"from", 10}, {"to", 12}});
}

}  // namespace
}  // namespace spatial::document
