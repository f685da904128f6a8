#include "calib/screen_registration.h"

#include <Eigen/Dense>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "calib/csv.h"
#include "calib/field_reader.h"
#include "engine/core/format.h"

namespace spatial::calib {

Result<std::vector<GridPoint>> read_grid_points(const std::string& path) {
  auto table = read_csv(path);
  if (!table) return table.error();
  constexpr std::string_view cols[] = {"i", "j", "ox", "oy", "oz"};
  auto values = numeric_columns(*table, cols);
  if (!values) return values.error();
  std::vector<GridPoint> out;
  for (std::size_t k = 0; k < values->size(); ++k) {
    const auto& r = (*values)[k];
    if (!limits::kGridIndex.contains(r[0]) || !limits::kGridIndex.contains(r[1]))
      return make_error(path + ":" + std::to_string(table->lines[k]) + ": grid index (" + format_number(r[0]) + ", " +
                        format_number(r[1]) + ") is outside " + describe_range(limits::kGridIndex, ""));
    if (r[0] != std::round(r[0]) || r[1] != std::round(r[1]))
      return make_error(path + ":" + std::to_string(table->lines[k]) + ": grid indices i and j must be integers");
    out.push_back({static_cast<int>(r[0]), static_cast<int>(r[1]), {r[2], r[3], r[4]}});
  }
  return out;
}

Result<ScreenRegistration> fit_screen(std::span<const GridPoint> points, double step) {
  if (points.size() < 4)
    return make_error("screen: " + std::to_string(points.size()) + " grid points, at least 4 needed");
  if (!limits::kStepMm.contains(step))
    return make_error("screen: the grid step " + format_number(step) + " is outside " +
                      describe_range(limits::kStepMm, "mm"));
  for (std::size_t k = 0; k < points.size(); ++k) {
    for (int c = 0; c < 3; ++c)
      if (!limits::kLengthMm.contains(points[k].optical[c]))
        return make_error("screen: grid point " + std::to_string(k) + " has coordinate " +
                          format_number(points[k].optical[c]) + "; expected a finite number in " +
                          describe_range(limits::kLengthMm, "mm"));
    if (!limits::kGridIndex.contains(points[k].i) || !limits::kGridIndex.contains(points[k].j))
      return make_error("screen: grid point " + std::to_string(k) + " has index (" + std::to_string(points[k].i) +
                        ", " + std::to_string(points[k].j) + "); expected " + describe_range(limits::kGridIndex, ""));
  }
  // optical = O + i a + j b, by least squares.
  const auto n = static_cast<Eigen::Index>(points.size());
  Eigen::MatrixXd X(n, 3), Y(n, 3);
  for (Eigen::Index k = 0; k < n; ++k) {
    const GridPoint& g = points[static_cast<std::size_t>(k)];
    X.row(k) << 1.0, g.i, g.j;
    Y.row(k) << g.optical.x, g.optical.y, g.optical.z;
  }
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qr(X);
  if (qr.rank() < 3) return make_error("screen: the grid points lie on one line of the grid (need both directions)");
  const Eigen::MatrixXd B = qr.solve(Y);
  ScreenRegistration s;
  s.n = points.size();
  s.origin = Vec3(B(0, 0), B(0, 1), B(0, 2));
  const Vec3 a(B(1, 0), B(1, 1), B(1, 2)), b(B(2, 0), B(2, 1), B(2, 2));
  s.step_y = glm::length(a);
  s.step_z = glm::length(b);
  if (!(s.step_y > 0.0) || !(s.step_z > 0.0)) return make_error("screen: degenerate grid (zero step)");
  s.skew_deg =
      std::acos(std::clamp(glm::dot(a, b) / (s.step_y * s.step_z), -1.0, 1.0)) * 180.0 / std::numbers::pi - 90.0;
  // Symmetric re-orthonormalisation: rotate both directions by half the skew.
  const Vec3 ya = a / s.step_y, zb = b / s.step_z;
  const Vec3 sum = glm::normalize(ya + zb), diff = glm::normalize(ya - zb);
  s.y_axis = glm::normalize(sum + diff);
  s.z_axis = glm::normalize(sum - diff);
  s.x_axis = glm::cross(s.y_axis, s.z_axis);
  // Optical -> screen: rows are the axes.
  Mat4 m(1.0);
  for (int c = 0; c < 3; ++c) {
    m[c][0] = s.x_axis[c];
    m[c][1] = s.y_axis[c];
    m[c][2] = s.z_axis[c];
  }
  m[3] = glm::dvec4(-glm::dot(s.x_axis, s.origin), -glm::dot(s.y_axis, s.origin), -glm::dot(s.z_axis, s.origin), 1.0);
  s.optical_to_screen = m;
  double sq = 0.0, plane = 0.0;
  for (const GridPoint& g : points) {
    const Vec3 p = Vec3(m * glm::dvec4(g.optical, 1.0));
    const double e = glm::length(p - Vec3(0.0, step * g.i, step * g.j));
    sq += e * e;
    s.max = std::max(s.max, e);
    plane += p.x * p.x;
  }
  s.rms = std::sqrt(sq / static_cast<double>(s.n));
  s.plane_rms = std::sqrt(plane / static_cast<double>(s.n));
  return s;
}

nlohmann::json to_json(const ScreenRegistration& s) {
  nlohmann::json rows = nlohmann::json::array();
  for (int r = 0; r < 4; ++r)
    rows.push_back(
        {s.optical_to_screen[0][r], s.optical_to_screen[1][r], s.optical_to_screen[2][r], s.optical_to_screen[3][r]});
  auto v = [](const Vec3& p) { return nlohmann::json{p.x, p.y, p.z}; };
  return {{"format", "spatial-sketch-screen"},
          {"version", 1},
          {"optical_to_screen", rows},
          {"origin_mm", v(s.origin)},
          {"x_axis", v(s.x_axis)},
          {"y_axis", v(s.y_axis)},
          {"z_axis", v(s.z_axis)},
          {"residuals_mm", {{"n", s.n}, {"rms", s.rms}, {"max", s.max}, {"plane_rms", s.plane_rms}}},
          {"measured_step_mm", {s.step_y, s.step_z}},
          {"skew_deg", s.skew_deg}};
}

Result<ScreenRegistration> screen_from_json(const nlohmann::json& j) {
  using namespace limits;
  try {
    const FieldReader f(j, "");
    if (f.has("format") && f.string("format") != "spatial-sketch-screen")
      f.fail("format", "is \"" + f.string("format") + "\"; expected \"spatial-sketch-screen\"");
    if (f.has("version")) (void)f.integer("version", {1.0, 1.0});
    ScreenRegistration s;
    s.optical_to_screen = f.matrix4("optical_to_screen", kLengthMm);
    check_rigid(s.optical_to_screen, f.field("optical_to_screen"));
    // The frame the matrix encodes (rows are the axes); the stored copies, when
    // present, are informational and checked for range only.
    const Mat3 r = glm::transpose(Mat3(s.optical_to_screen));
    s.x_axis = r[0], s.y_axis = r[1], s.z_axis = r[2];
    s.origin = -(r * Vec3(s.optical_to_screen[3]));
    if (f.has("origin_mm")) (void)f.vec3("origin_mm", kLengthMm, "mm");
    for (const char* axis : {"x_axis", "y_axis", "z_axis"})
      if (f.has(axis)) {
        const Vec3 a = f.vec3(axis, {-kUnitLength.hi, kUnitLength.hi}, "");
        if (!kUnitLength.contains(glm::length(a)))
          f.fail(axis, "has length " + format_number(glm::length(a)) + "; expected a unit vector (" +
                           describe_range(kUnitLength, "") + ")");
      }
    if (f.has("measured_step_mm")) {
      const nlohmann::json& steps = f.get("measured_step_mm");
      if (!steps.is_array() || steps.size() != 2)
        f.fail("measured_step_mm", "is " + describe_value(steps) + "; expected [step_y, step_z]");
      s.step_y = checked_number(steps[0], f.field("measured_step_mm") + "[0]", kStepMm, "mm");
      s.step_z = checked_number(steps[1], f.field("measured_step_mm") + "[1]", kStepMm, "mm");
    }
    if (f.has("skew_deg")) s.skew_deg = f.number("skew_deg", kSkewDeg, "degrees");
    if (f.has("residuals_mm")) {
      const FieldReader res = f.object("residuals_mm");
      if (res.has("n")) s.n = static_cast<std::size_t>(res.integer("n", {0.0, 1e9}));
      if (res.has("rms")) s.rms = res.number("rms", kResidualMm, "mm");
      if (res.has("max")) s.max = res.number("max", kResidualMm, "mm");
      if (res.has("plane_rms")) s.plane_rms = res.number("plane_rms", kResidualMm, "mm");
    }
    return s;
  } catch (const FieldError& e) {
    return make_error(std::string("screen registration: ") + e.what());
  }
}

}  // namespace spatial::calib
