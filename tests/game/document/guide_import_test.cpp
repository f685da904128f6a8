// OBJ guides (game/document/guide_import.cpp): what is read, what is refused
// (naming the line and the value), big polygons triangulated correctly and
// without quadratic work, the limits, and the guide.import_obj command.
#include "game/document/guide_import.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "game/document/editor.h"

namespace spatial::document {
namespace {

using geom::Vec3;

std::string error_of(std::string_view text, const ObjLimits& limits = {}) {
  auto r = parse_obj_triangles(text, "test.obj", limits);
  return r ? std::string("(no error)") : r.error().message;
}

const std::string kQuad = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n";

TEST(ObjGuide, ReadsVerticesAndFacesInEveryReferenceForm) {
  auto r = parse_obj_triangles(kQuad + "f 1 2 3\nf 1/1 3/2 4/3\nf -4//1 -3//1 -2//1\nf 1/1/1 2/2/2 3/3/3 4/4/4\n",
                               "test.obj");
  ASSERT_TRUE(r) << r.error().message;
  ASSERT_EQ(r->size(), 3u * 5u);  // 1 + 1 + 1 + 2 triangles
  EXPECT_EQ((*r)[3], Vec3(0, 0, 0));
  EXPECT_EQ((*r)[4], Vec3(1, 1, 0));
  EXPECT_EQ((*r)[5], Vec3(0, 1, 0));
  // Relative references count back from the latest vertex.
  EXPECT_EQ((*r)[6], Vec3(0, 0, 0));
  EXPECT_EQ((*r)[8], Vec3(1, 1, 0));
  // Comments, other statements, w and vertex colours, CRLF and lone CR line ends are fine.
  auto s = parse_obj_triangles(
      "# c\r\no box\r\nv 0 0 0 1\rv 1 0 0 0.5 0.5 0.5\nv 0 1 0 # corner\nvt 0 0\nvn 0 0 1\n"
      "s off\nusemtl x\nl 1 2\nf 1 2 3\n",
      "test.obj");
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->size(), 3u);
  EXPECT_EQ((*s)[1], Vec3(1, 0, 0));
}

TEST(ObjGuide, ReferencesOutOfRangeAreRefusedWithTheLineAndValue) {
  // 1431655767 * 3 overflowed an int in the old range check and mapped to vertex 0.
  const std::string e = error_of(kQuad + "f 1 2 1431655767\n");
  EXPECT_NE(e.find("line 5"), std::string::npos) << e;
  EXPECT_NE(e.find("1431655767"), std::string::npos) << e;
  EXPECT_NE(e.find("out of range"), std::string::npos) << e;
  for (const char* face : {"f 1 2 5", "f 1 2 99999999999999999999", "f 1 2 -5", "f 1 2 0", "f 1 2 -2147483649",
                           "f 1 2 4294967297", "f 1 2 3x", "f 1 2 ", "f 1 2 3/a", "f 1 2 3/1/1/1", "f 1 2 +3"}) {
    const std::string m = error_of(kQuad + face + "\n");
    EXPECT_NE(m.find("line 5"), std::string::npos) << face << ": " << m;
  }
  // A reference to a vertex defined later in the file is fine (some exporters write them so)...
  EXPECT_EQ(error_of("v 0 0 0\nv 1 0 0\nf 1 2 3\nv 0 1 0\n"), "(no error)");
  // ... but a relative one must be before it.
  EXPECT_NE(error_of("v 0 0 0\nf -1 -2 -3\nv 1 0 0\nv 0 1 0\n").find("line 2"), std::string::npos);
}

TEST(ObjGuide, VerticesMustBeThreeFiniteNumbers) {
  for (const char* v : {"v nan 0 0", "v a b c", "v 1", "v 1 2", "v inf 0 0", "v 1e400 0 0", "v 0x10 0 0", "v 1 2 3z",
                        "v -nan 0 0", "v 1 2 3 4 5 6 7 8", "v 2e9 0 0", "v 1,5 0 0"}) {
    const std::string m = error_of(kQuad + v + "\nf 1 2 3\n");
    EXPECT_NE(m.find("line 5"), std::string::npos) << v << ": " << m;
    EXPECT_NE(m.find(v), std::string::npos) << v << ": the message quotes the line: " << m;
  }
  // Signs, exponents and leading dots are numbers.
  auto r = parse_obj_triangles("v +1.5 -2e1 .25\nv 1. 0 0\nv 0 1E+1 -0\nf 1 2 3\n", "test.obj");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ((*r)[0], Vec3(1.5, -20.0, 0.25));
  EXPECT_EQ((*r)[2], Vec3(0.0, 10.0, 0.0));
}

TEST(ObjGuide, EmptyAndFacelessFilesAreRefused) {
  EXPECT_NE(error_of("").find("no faces"), std::string::npos);
  EXPECT_NE(error_of(kQuad).find("no faces"), std::string::npos);
  EXPECT_NE(error_of(kQuad + "f 1 2\n").find("at least 3"), std::string::npos);
}

TEST(ObjGuide, LimitsAreNamed) {
  ObjLimits small;
  small.max_face_vertices = 3;
  EXPECT_NE(error_of(kQuad + "f 1 2 3 4\n", small).find("at most 3"), std::string::npos);
  small = {};
  small.max_triangles = 1;
  EXPECT_NE(error_of(kQuad + "f 1 2 3\nf 1 3 4\n", small).find("line 6"), std::string::npos);
  small = {};
  small.max_vertices = 3;
  EXPECT_NE(error_of(kQuad + "f 1 2 3\n", small).find("line 4"), std::string::npos);
  small = {};
  small.max_bytes = 10;
  EXPECT_NE(error_of(kQuad + "f 1 2 3\n", small).find("bytes"), std::string::npos);
}

// Signed area of a triangle in the plane z = 0, and of a polygon (shoelace).
double area(const Vec3& a, const Vec3& b, const Vec3& c) {
  return 0.5 * ((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
}
double polygon_area(const std::vector<Vec3>& p) {
  double s = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) s += area(Vec3(0.0), p[i], p[(i + 1) % p.size()]);
  return s;
}

// Every triangle turning as the polygon does and the areas summing to the
// polygon's: the triangles cover the polygon without overlapping or leaving it.
void expect_exact_cover(const std::vector<Vec3>& polygon, const std::vector<std::uint32_t>& tri) {
  ASSERT_EQ(tri.size() % 3, 0u);
  const double whole = polygon_area(polygon);
  double sum = 0.0;
  std::size_t reversed = 0;
  for (std::size_t k = 0; k < tri.size(); k += 3) {
    const double a = area(polygon[tri[k]], polygon[tri[k + 1]], polygon[tri[k + 2]]);
    reversed += a * whole < -1e-12 ? 1 : 0;
    sum += std::abs(a);
  }
  EXPECT_EQ(reversed, 0u);
  EXPECT_NEAR(sum, std::abs(whole), 1e-9 * std::abs(whole));
}

std::vector<Vec3> star(std::size_t n, double r_out, double r_in) {
  std::vector<Vec3> p;
  for (std::size_t i = 0; i < n; ++i) {
    const double a = 2.0 * M_PI * static_cast<double>(i) / static_cast<double>(n);
    const double r = i % 2 ? r_in : r_out;
    p.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
  }
  return p;
}

TEST(ObjGuide, ConcavePolygonsAreCoveredExactly) {
  // An L, a comb, a star: ear clipping.
  const std::vector<Vec3> l = {{0, 0, 0}, {4, 0, 0}, {4, 1, 0}, {1, 1, 0}, {1, 3, 0}, {0, 3, 0}};
  auto t = triangulate_polygon(l);
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_EQ(t->size(), 3u * 4u);
  expect_exact_cover(l, *t);
  std::vector<Vec3> comb;
  for (int k = 0; k < 200; ++k) {
    comb.emplace_back(2 * k, 0, 0);
    comb.emplace_back(2 * k + 1, 0, 0);
    comb.emplace_back(2 * k + 1, -10, 0);
    comb.emplace_back(2 * k + 2, -10, 0);
  }
  comb.emplace_back(400, 5, 0);
  comb.emplace_back(0, 5, 0);
  std::reverse(comb.begin(), comb.end());  // made clockwise: the orientation is found, not assumed
  auto c = triangulate_polygon(comb);
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_EQ(c->size(), 3u * (comb.size() - 2));
  expect_exact_cover(comb, *c);
  const auto s = star(2000, 100.0, 60.0);
  auto st = triangulate_polygon(s);
  ASSERT_TRUE(st) << st.error().message;
  EXPECT_EQ(st->size(), 3u * (s.size() - 2));
  expect_exact_cover(s, *st);
}

TEST(ObjGuide, PolygonsInAnyPlaneFaceTheirNormal) {
  // A concave face in the plane x = 5, seen from +x: its triangles' normals point to +x too.
  const std::vector<Vec3> f = {{5, 0, 0}, {5, 4, 0}, {5, 4, 1}, {5, 1, 1}, {5, 1, 3}, {5, 0, 3}};
  auto t = triangulate_polygon(f);
  ASSERT_TRUE(t) << t.error().message;
  ASSERT_EQ(t->size(), 12u);
  for (std::size_t k = 0; k < t->size(); k += 3) {
    const Vec3 n = glm::cross(f[(*t)[k + 1]] - f[(*t)[k]], f[(*t)[k + 2]] - f[(*t)[k]]);
    EXPECT_GT(n.x, 0.0) << "triangle " << k / 3;
  }
  // Degenerate faces (collinear, repeated corners) give triangles or none, never a failure.
  EXPECT_TRUE(triangulate_polygon(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}));
  EXPECT_TRUE(triangulate_polygon(std::vector<Vec3>{{0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 0, 0}, {0, 1, 0}}));
}

TEST(ObjGuide, ThePolygonWorkIsBounded) {
  // The star needs a few steps per corner; one per corner is too few: refused, not a hang.
  const auto s = star(2000, 100.0, 60.0);
  auto t = triangulate_polygon(s, 1);
  ASSERT_FALSE(t);
  EXPECT_NE(t.error().message.find("2000 corners"), std::string::npos) << t.error().message;
}

std::string face_file(const std::vector<Vec3>& polygon) {
  std::ostringstream out;
  out.precision(17);
  for (const Vec3& p : polygon) out << "v " << p.x << ' ' << p.y << ' ' << p.z << '\n';
  out << 'f';
  for (std::size_t i = 1; i <= polygon.size(); ++i) out << ' ' << i;
  out << '\n';
  return out.str();
}

// Items 14: one face of 50k vertices took 44 s (quadratic triangulation), 200k past 60 s.
TEST(ObjGuide, FacesOfHundredsOfThousandsOfVerticesImport) {
  std::vector<Vec3> circle;
  for (int i = 0; i < 200000; ++i)
    circle.emplace_back(std::cos(2 * M_PI * i / 200000), std::sin(2 * M_PI * i / 200000), 0);
  auto r = parse_obj_triangles(face_file(circle), "circle.obj");
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->size(), 3u * 199998u);
  const auto s = star(50000, 1000.0, 900.0);  // concave everywhere
  auto t = parse_obj_triangles(face_file(s), "star.obj");
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_EQ(t->size(), 3u * 49998u);
  double sum = 0.0;
  for (std::size_t k = 0; k < t->size(); k += 3) sum += area((*t)[k], (*t)[k + 1], (*t)[k + 2]);
  EXPECT_NEAR(sum, polygon_area(s), 1e-6 * polygon_area(s));
}

TEST(ObjGuide, TheCommandStoresTheTrianglesOrRefusesNamingTheFile) {
  const auto dir = std::filesystem::temp_directory_path() / ("obj_guide_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string good = (dir / "quad.obj").string(), bad = (dir / "bad.obj").string();
  std::ofstream(good) << kQuad << "f 1 2 3 4\n";
  std::ofstream(bad) << kQuad << "f 1 2 1431655767\n";
  ecs::Registry registry;
  Document doc(registry);
  Editor editor(doc);
  auto ok =
      editor.execute("guide.import_obj", {{"file", good}, {"scale", 2.0}, {"offset", {10, 0, 0}}, {"name", "quad"}});
  ASSERT_TRUE(ok) << ok.error().message;
  ASSERT_EQ(ok->created.size(), 1u);
  const auto obj = *doc.get(ok->created[0]);
  EXPECT_EQ(obj["shape"], "mesh");
  ASSERT_EQ(obj["points"].size(), 6u);
  EXPECT_EQ(obj["points"][1], nlohmann::json({12.0, 0.0, 0.0}));
  const std::uint64_t before = doc.hash();
  auto refused = editor.execute("guide.import_obj", {{"file", bad}});
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find(bad + ", line 5"), std::string::npos) << refused.error().message;
  EXPECT_EQ(doc.hash(), before);
  std::filesystem::remove_all(dir);
}

// The command checks where the guide goes as the other commands check theirs.
TEST(ObjGuide, TheImportCommandRefusesPlacementsBeyondTheBounds) {
  const std::string path =
      (std::filesystem::temp_directory_path() / ("placement_" + std::to_string(::getpid()) + ".obj")).string();
  std::ofstream(path) << kQuad << "f 1 2 3 4\n";
  ecs::Registry reg;
  Document doc(reg);
  Editor editor(doc);
  auto curve = editor.execute("curve.create", {{"points", {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}}}});
  ASSERT_TRUE(curve) << curve.error().message;
  const nlohmann::json base = {{"file", path}};
  const std::vector<std::pair<nlohmann::json, std::string>> cases = {
      {{{"layer", 999}}, "layer 999 is not a layer"},
      {{{"layer", curve->created[0]}}, "is not a layer"},
      {{{"offset", {1e300, 0, 0}}}, "offset must have finite coordinates within +-1e+06 mm"},
      {{{"offset", {0, 0}}}, "offset must be"},
      {{{"scale", 1e300}}, "scale must be in [1e-06, 1e+06]"},
      {{{"scale", -1}}, "scale must be in"},
      {{{"scale", 1e6}, {"offset", {9e5, 0, 0}}}, "beyond +-1e6 mm"},
      {{{"name", {{"a", 1}}}}, "name must be a string"},
  };
  const std::size_t before = doc.size();
  for (const auto& [extra, expected] : cases) {
    nlohmann::json params = base;
    params.update(extra);
    auto r = editor.execute("guide.import_obj", params);
    ASSERT_FALSE(r) << params.dump();
    EXPECT_NE(r.error().message.find(expected), std::string::npos) << r.error().message;
  }
  EXPECT_EQ(doc.size(), before);
  EXPECT_TRUE(editor.execute("guide.import_obj", {{"file", path}, {"scale", 2.0}, {"offset", {10, 0, 0}}}));
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace spatial::document
