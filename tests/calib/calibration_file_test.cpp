// The checks every calibration loader applies (calib/calibration_limits.h):
// one test per class of refusal, each asserting that the message names the
// file, the field and the value, and that the writers never write what the
// loaders would refuse.
#include "calib/calibration_file.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <nlohmann/json.hpp>
#include <random>

#include "calib/calibration_limits.h"
#include "calib/csv.h"
#include "calib/depth_correction.h"
#include "calib/eye_model.h"
#include "calib/fit_correction.h"
#include "calib/mixed_correction.h"
#include "calib/paper_correction.h"
#include "calib/point_set.h"
#include "calib/polynomial_correction.h"
#include "calib/rbf_correction.h"
#include "calib/registration.h"
#include "calib/screen_registration.h"

namespace spatial::calib {
namespace {

using nlohmann::json;
using ::testing::HasSubstr;

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// A fresh folder per test (ctest runs tests in parallel).
std::filesystem::path test_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  auto dir = std::filesystem::temp_directory_path() /
             ("calib_file_test_" + std::string(info->test_suite_name()) + "_" + info->name());
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

std::string write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

std::vector<PointPair> field_pairs(int n, std::uint32_t seed, Vec3 centre, double size) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<PointPair> out;
  for (int k = 0; k < n; ++k) {
    const Vec3 m = centre + size * Vec3(u(rng), u(rng), u(rng));
    out.push_back({m, m + Vec3(100.0, -20.0, 5.0) + 2.0 * Vec3(std::sin(m.x / 200), std::cos(m.y / 150), 0.0)});
  }
  return out;
}

// One fitted correction of each kind, as a tracker.json "correction".
json affine_json() { return AffineCorrection(*fit_affine(field_pairs(20, 1, Vec3(0, 300, 0), 400))).to_json(); }
json paper_json() {
  return fit_paper(field_pairs(20, 2, Vec3(0, 150, 0), 200), field_pairs(30, 3, Vec3(0, 500, 0), 400))->to_json();
}
json poly_json() { return fit_polynomial(field_pairs(60, 4, Vec3(0, 300, 0), 400), 2)->to_json(); }
json rbf_json() { return fit_rbf(field_pairs(30, 5, Vec3(0, 300, 0), 400), RbfKernel::Cubic, 1e-3)->to_json(); }
json mixed_json() {
  return MixedCorrection(
             std::make_shared<PolynomialCorrection>(*fit_polynomial(field_pairs(60, 6, Vec3(0, 150, 0), 200), 2)),
             std::make_shared<RbfCorrection>(
                 *fit_rbf(field_pairs(30, 7, Vec3(0, 500, 0), 400), RbfKernel::ThinPlate, 1e-2)),
             250.0, 100.0)
      .to_json();
}

std::string refusal(const json& correction) {
  auto c = correction_from_json(correction);
  return c ? std::string("accepted") : c.error().message;
}

TEST(CalibrationLimits, FittedCorrectionsOfEveryKindAreAccepted) {
  for (const json& j : {affine_json(), paper_json(), poly_json(), rbf_json(), mixed_json()}) {
    auto c = correction_from_json(json::parse(j.dump()));
    EXPECT_TRUE(c) << j["method"] << ": " << c.error().message;
  }
}

TEST(CalibrationLimits, RefusesNonFiniteAndNonNumericFields) {
  json rbf = rbf_json();
  rbf["scale"] = nullptr;  // what a NaN becomes in a written file
  EXPECT_EQ(refusal(rbf),
            "tracker correction: field 'correction.scale' is null; expected a number in 0.001..100000 mm");
  rbf = rbf_json();
  rbf["weights"][2][1] = kNan;  // in memory, before writing
  EXPECT_EQ(refusal(rbf), "tracker correction: field 'correction.weights[2][1]' is nan; expected -1e+09..1e+09 mm");
  json paper = paper_json();
  paper["A2"][1][3] = "12";
  EXPECT_THAT(refusal(paper), HasSubstr("field 'correction.A2[1][3]' is \"12\"; expected a number"));
  json mixed = mixed_json();
  mixed["pen"]["centre"][0] = std::numeric_limits<double>::infinity();
  EXPECT_THAT(refusal(mixed), HasSubstr("field 'correction.pen.centre[0]' is inf"));
}

TEST(CalibrationLimits, RefusesOutOfRangeScalars) {
  for (const auto& [scale, text] : {std::pair{-1.0, "-1"}, std::pair{0.0, "0"}, std::pair{1e308, "1e+308"}}) {
    json rbf = rbf_json();
    rbf["scale"] = scale;
    EXPECT_THAT(refusal(rbf),
                HasSubstr(std::string("field 'correction.scale' is ") + text + "; expected 0.001..100000 mm"));
    json poly = poly_json();
    poly["scale"] = scale;
    EXPECT_THAT(refusal(poly), HasSubstr("field 'correction.scale' is"));
  }
  json rbf = rbf_json();
  rbf["weights"][0][0] = 1e308;
  EXPECT_THAT(refusal(rbf), HasSubstr("field 'correction.weights[0][0]' is 1e+308; expected -1e+09..1e+09 mm"));
  rbf = rbf_json();
  rbf["lambda"] = -1;
  EXPECT_THAT(refusal(rbf), HasSubstr("field 'correction.lambda' is -1"));
  rbf = rbf_json();
  rbf["nodes"][3][2] = 50.0;
  EXPECT_THAT(refusal(rbf), HasSubstr("field 'correction.nodes[3][2]' is 50; expected -10..10"));
  json paper = paper_json();
  paper["t"] = 0;
  EXPECT_THAT(refusal(paper), HasSubstr("field 'correction.t' is 0; expected 0.001..100000 mm"));
  paper = paper_json();
  paper["s"] = -5;
  EXPECT_THAT(refusal(paper), HasSubstr("field 'correction.s' is -5"));
  json mixed = mixed_json();
  mixed["eye"]["degree"] = 7;
  EXPECT_THAT(refusal(mixed), HasSubstr("field 'correction.eye.degree' is 7; expected 1..4"));
  mixed = mixed_json();
  mixed["eye"]["degree"] = 2.5;
  EXPECT_THAT(refusal(mixed), HasSubstr("field 'correction.eye.degree' is 2.5; expected a whole number"));
}

TEST(CalibrationLimits, RefusesDegenerateMatrices) {
  const json zero = json::array({{0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}, {0, 0, 0, 0}});
  json affine = affine_json();
  affine["matrix"] = zero;
  EXPECT_THAT(refusal(affine), HasSubstr("field 'correction.matrix' has last row 0 0 0 0; expected 0 0 0 1"));
  affine["matrix"][3][3] = 1;
  EXPECT_THAT(refusal(affine), HasSubstr("field 'correction.matrix' has singular values 0, 0, 0"));
  EXPECT_THAT(refusal(affine), HasSubstr("singular"));
  json paper = paper_json();
  for (int c = 0; c < 3; ++c) paper["A1"][2][c] = 0.0;  // flattens Z
  EXPECT_THAT(refusal(paper), HasSubstr("field 'correction.A1' has singular values"));
  paper = paper_json();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) paper["A2"][r][c] = paper["A2"][r][c].get<double>() * 1000.0;
  EXPECT_THAT(refusal(paper), HasSubstr("it scales implausibly"));
  // A poly or RBF whose own fields are in range but whose map is degenerate.
  json poly = poly_json();
  for (auto& c : poly["coefficients"]) c = {0.0, 0.0, 0.0};
  EXPECT_THAT(refusal(poly), HasSubstr("field 'correction (its Jacobian at the centre)' has singular values 0, 0, 0"));
  json rbf = rbf_json();
  for (auto& w : rbf["weights"]) w = {1e8, 1e8, 1e8};
  EXPECT_THAT(refusal(rbf), HasSubstr("field 'correction' maps the magnetic point"));
}

TEST(CalibrationLimits, RefusesMalformedStructure) {
  EXPECT_THAT(refusal(json{{"method", "magic"}}),
              HasSubstr("field 'correction.method' is \"magic\"; expected affine, paper, poly, rbf or mixed"));
  EXPECT_THAT(refusal(json{{"method", "paper"}, {"A1", 3}}), HasSubstr("field 'correction.A1' is 3"));
  EXPECT_THAT(refusal(json::array()), HasSubstr("field 'correction' is []; expected an object"));
  json rbf = rbf_json();
  rbf["weights"].erase(0);
  EXPECT_THAT(refusal(rbf), HasSubstr("field 'correction.weights' has 29 entries; expected 30..30"));
  rbf.erase("weights");
  EXPECT_THAT(refusal(rbf), HasSubstr("field 'correction.weights' is missing"));
  json nested = mixed_json();
  nested["eye"] = mixed_json();
  EXPECT_THAT(refusal(nested), HasSubstr("field 'correction.eye.method' is \"mixed\" inside a mixed correction"));
}

TEST(CalibrationFile, DeeplyNestedJsonIsRefusedWithoutRecursion) {
  const auto dir = test_dir();
  // A mixed correction whose eye part nests 100,000 levels (the stack
  // overflow of issue 19 item 8).
  std::string deep = R"({"format":"spatial-sketch-calibration","version":1,"correction":{"method":"mixed","eye":)";
  deep += std::string(100000, '[') + std::string(100000, ']') + "}}";
  const std::string path = write_text(dir / "tracker.json", deep);
  auto file = read_calibration(path);
  ASSERT_FALSE(file);
  EXPECT_THAT(file.error().message, HasSubstr("'" + path + "' nests arrays and objects deeper than 64 levels"));
  for (const char* name : {"screen.json", "eyes.json", "depth.json"}) {
    const std::string p = write_text(dir / name, std::string(100000, '{'));
    auto r = Registration::load("", name == std::string("screen.json") ? p : "",
                                name == std::string("eyes.json") ? p : "", name == std::string("depth.json") ? p : "");
    ASSERT_FALSE(r) << name;
    EXPECT_THAT(r.error().message, HasSubstr("nests arrays and objects deeper than 64 levels")) << name;
  }
}

TEST(CalibrationFile, RegistrationLoadNamesTheFileTheFieldAndTheValue) {
  const auto dir = test_dir();
  // The reported cases: depth screen_offset_mm 1e308, RBF scale -1, ipd 0 / 1e308, a zero screen matrix.
  const std::string depth =
      write_text(dir / "depth.json", R"({"left_eye_offset_mm":[0,0,0],"right_eye_offset_mm":[0,0,0],)"
                                     R"("screen_offset_mm":1e308})");
  auto r = Registration::load("", "", "", depth);
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message,
            "'" + depth + "': depth correction: field 'screen_offset_mm' is 1e+308; expected -300..300 mm");

  json rbf = rbf_json();
  rbf["scale"] = -1;
  const std::string tracker = write_text(
      dir / "tracker.json", json{{"format", "spatial-sketch-calibration"}, {"version", 1}, {"correction", rbf}}.dump());
  r = Registration::load(tracker, "", "", "");
  ASSERT_FALSE(r);
  EXPECT_EQ(r.error().message,
            "'" + tracker + "': tracker correction: field 'correction.scale' is -1; expected 0.001..100000 mm");

  for (const char* ipd : {"0", "-63", "1e308", "20"}) {
    const std::string eyes =
        write_text(dir / "eyes.json", std::string(R"({"ipd_mm":)") + ipd +
                                          R"(,"midpoint_in_head_mm":[20,0,-40],"axis_in_head":[0,-1,0]})");
    r = Registration::load("", "", eyes, "");
    ASSERT_FALSE(r) << ipd;
    EXPECT_THAT(r.error().message, HasSubstr("'" + eyes + "': eye model: field 'ipd_mm' is")) << ipd;
    EXPECT_THAT(r.error().message, HasSubstr("expected 40..90 mm")) << ipd;
  }
  const std::string eyes =
      write_text(dir / "eyes.json", R"({"ipd_mm":63,"midpoint_in_head_mm":[20,0,-40],"axis_in_head":[0,0,0]})");
  r = Registration::load("", "", eyes, "");
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().message, HasSubstr("field 'axis_in_head' has length 0; expected a unit vector"));

  const std::string screen =
      write_text(dir / "screen.json", R"({"format":"spatial-sketch-screen","version":1,)"
                                      R"("optical_to_screen":[[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,1]]})");
  r = Registration::load("", screen, "", "");
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().message,
              HasSubstr("'" + screen + "': screen registration: field 'optical_to_screen' is not rigid"));
  const std::string mirror =
      write_text(dir / "mirror.json", R"({"optical_to_screen":[[-1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})");
  r = Registration::load("", mirror, "", "");
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().message, HasSubstr("field 'optical_to_screen' has determinant -1"));
  const std::string far =
      write_text(dir / "far.json", R"({"optical_to_screen":[[1,0,0,1e9],[0,1,0,0],[0,0,1,0],[0,0,0,1]]})");
  r = Registration::load("", far, "", "");
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().message, HasSubstr("field 'optical_to_screen[0][3]' is 1e+09; expected -100000..100000"));
  const std::string nulls =
      write_text(dir / "nulls.json", R"({"optical_to_screen":[[1,0,0,0],[0,1,0,0],[0,0,1,0],[0,0,0,1]],)"
                                     R"("residuals_mm":{"n":5,"rms":null,"max":1,"plane_rms":1}})");
  r = Registration::load("", nulls, "", "");
  ASSERT_FALSE(r);
  EXPECT_THAT(r.error().message, HasSubstr("field 'residuals_mm.rms' is null"));

  // And the good parts together load.
  const std::string good_eyes =
      write_text(dir / "good_eyes.json", R"({"ipd_mm":63,"midpoint_in_head_mm":[20,0,-40],"axis_in_head":[0,-1,0]})");
  const std::string good_depth =
      write_text(dir / "good_depth.json",
                 R"({"left_eye_offset_mm":[3,-1,1],"right_eye_offset_mm":[-1,3,0],"screen_offset_mm":7})");
  const std::string good_tracker =
      write_text(dir / "good.json",
                 json{{"format", "spatial-sketch-calibration"}, {"version", 1}, {"correction", mixed_json()}}.dump());
  const std::string good_screen =
      write_text(dir / "good_screen.json", R"({"optical_to_screen":[[0,1,0,10],[-1,0,0,20],[0,0,1,-30],[0,0,0,1]]})");
  auto ok = Registration::load(good_tracker, good_screen, good_eyes, good_depth);
  EXPECT_TRUE(ok) << ok.error().message;
}

TEST(CalibrationFile, TrackerFileHeaderAndFitReportAreChecked) {
  const auto dir = test_dir();
  json j = {{"format", "spatial-sketch-calibration"}, {"version", 2}, {"correction", affine_json()}};
  const std::string v2 = write_text(dir / "v2.json", j.dump());
  EXPECT_THAT(read_calibration(v2).error().message, HasSubstr("'" + v2 + "': field 'version' is 2; expected 1..1"));
  j["version"] = 1;
  j["fit"] = {{"chosen", "paper"}, {"candidates", {{{"label", "paper"}, {"cv_mean_mm", nullptr}}}}};
  const std::string report = write_text(dir / "report.json", j.dump());
  EXPECT_THAT(read_calibration(report).error().message,
              HasSubstr("field 'fit.candidates[0].cv_mean_mm' is null; expected a number in 0..1e+09 mm"));
}

TEST(CalibrationFile, WritersRefuseWhatTheLoadersWouldRefuse) {
  const auto dir = test_dir();
  CalibrationFile file;
  file.correction = rbf_json();
  file.correction["weights"][1][0] = kNan;
  const std::string path = (dir / "tracker.json").string();
  Status s = write_calibration(path, file);
  ASSERT_FALSE(s);
  EXPECT_THAT(s.error().message, HasSubstr("refusing to write '" + path + "'"));
  EXPECT_THAT(s.error().message, HasSubstr("field 'correction.weights[1][0]' is nan"));
  EXPECT_FALSE(std::filesystem::exists(path));
  // What a good fit writes reads back.
  file.correction = mixed_json();
  ASSERT_TRUE(write_calibration(path, file));
  auto back = read_calibration(path);
  ASSERT_TRUE(back) << back.error().message;

  DepthCorrection depth;
  depth.screen_offset = kNan;
  const std::string depth_path = (dir / "depth.json").string();
  s = write_checked_json(depth_path, to_json(depth), [](const json& j) -> Status {
    if (auto d = depth_from_json(j); !d) return d.error();
    return {};
  });
  ASSERT_FALSE(s);
  EXPECT_THAT(s.error().message, HasSubstr("field 'screen_offset_mm' is nan"));
  EXPECT_FALSE(std::filesystem::exists(depth_path));
}

TEST(CalibrationInput, MeasurementsOutOfRangeAreRefused) {
  auto t = parse_csv("i,j,ox,oy,oz\n0,0,1,2,3\n1,0,1e308,2,3\n", "grid.csv");
  ASSERT_TRUE(t);
  constexpr std::string_view cols[] = {"i", "j", "ox", "oy", "oz"};
  auto v = numeric_columns(*t, cols);
  ASSERT_FALSE(v);
  EXPECT_EQ(v.error().message,
            "grid.csv:3: column 'ox' is 1e+308, outside -100000..100000 (measurements are millimetres within 100 m)");

  std::vector<GridPoint> grid;
  for (int i = -2; i <= 2; ++i)
    for (int j = -2; j <= 2; ++j) grid.push_back({i, j, Vec3(1000.0, 100.0 * i, 100.0 * j)});
  ASSERT_TRUE(fit_screen(grid));
  grid[7].optical.y = 1e308;
  EXPECT_THAT(fit_screen(grid).error().message, HasSubstr("screen: grid point 7 has coordinate 1e+308"));
  grid[7].optical.y = kNan;
  EXPECT_THAT(fit_screen(grid).error().message, HasSubstr("screen: grid point 7 has coordinate nan"));
  EXPECT_THAT(fit_screen(std::span(grid).first(6), kNan).error().message, HasSubstr("grid step nan"));

  auto pairs = field_pairs(10, 8, Vec3(0.0), 100.0);
  pairs[4].magnetic.z = 1e308;
  EXPECT_THAT(check_point_pairs(pairs, 4, "pts").error().message,
              HasSubstr("pts: point 4 is out of range (magnetic coordinate 1e+308"));

  std::vector<EyeMarkSample> left, right;
  for (int k = 0; k < 4; ++k) {
    const Pose head{Vec3(900, 0, 100), Quat(1, 0, 0, 0)};
    left.push_back({head, head.position + Vec3(20, -30, -5)});
    right.push_back({head, head.position + Vec3(20, 32, -5)});
  }
  ASSERT_TRUE(fit_eye_model(left, right));
  left[2].pen_tip.x = kNan;
  EXPECT_THAT(fit_eye_model(left, right).error().message,
              HasSubstr("eye points: reading 2 of the left mark has coordinate nan"));
}

TEST(CalibrationUse, AcceptedCorrectionsGiveFiniteOrientationsEverywhere) {
  // Where a Jacobian has no rotation as its polar factor, the orientation is left uncorrected, not NaN.
  EXPECT_EQ(nearest_rotation(Mat3(0.0)), Mat3(1.0));
  Mat3 mirror(1.0);
  mirror[0][0] = -1.0;
  EXPECT_EQ(nearest_rotation(mirror), Mat3(1.0));
  Mat3 inf(1.0);
  inf[1][2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(nearest_rotation(inf), Mat3(1.0));
  // A multiquadric with shape 0 (phi = r) at one of its nodes.
  json rbf = rbf_json();
  rbf["kernel"] = "multiquadric";
  rbf["shape"] = 0.0;
  auto c = correction_from_json(rbf);
  ASSERT_TRUE(c) << c.error().message;
  const Vec3 centre(rbf["centre"][0], rbf["centre"][1], rbf["centre"][2]);
  const Vec3 node(rbf["nodes"][0][0], rbf["nodes"][0][1], rbf["nodes"][0][2]);
  const Vec3 at_node = centre + rbf["scale"].get<double>() * node;
  const Pose p = (*c)->correct({at_node, Quat(1, 0, 0, 0)});
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(std::isfinite(p.orientation[k]));
  // Far outside the fitted box a cubic RBF still gives finite numbers.
  auto cubic = correction_from_json(rbf_json());
  ASSERT_TRUE(cubic);
  const Pose far = (*cubic)->correct({Vec3(5e4, -5e4, 5e4), glm::normalize(Quat(0.9, 0.1, 0.2, 0.3))});
  for (int k = 0; k < 3; ++k) EXPECT_TRUE(std::isfinite(far.position[k]));
  for (int k = 0; k < 4; ++k) EXPECT_TRUE(std::isfinite(far.orientation[k]));
}

// A fit's cost is bounded: the dense RBF solve would take minutes and
// gigabytes for 20,000 points, so a fit refuses more than kMaxFitPoints.
TEST(CalibrationLimits, AFitRefusesMoreThanItsPointLimit) {
  std::vector<PointPair> eye, pen;
  for (int k = 0; k < 50; ++k) {
    const Vec3 p(10.0 * (k % 5), 10.0 * ((k / 5) % 5), 10.0 * (k / 25));
    eye.push_back({p, p});
  }
  for (std::size_t k = 0; k < limits::kMaxFitPoints + 1; ++k) {
    const double x = static_cast<double>(k % 20), y = static_cast<double>((k / 20) % 20), z = static_cast<double>(k / 400);
    pen.push_back({Vec3(x, y, z), Vec3(x, y, z)});
  }
  auto fit = fit_correction(eye, pen, Method::Best);
  ASSERT_FALSE(fit);
  EXPECT_THAT(fit.error().message, ::testing::HasSubstr("at most 5000 pen points, got 5001"));
}

}  // namespace
}  // namespace spatial::calib
