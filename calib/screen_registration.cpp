#include "calib/screen_registration.h"

#include <Eigen/Dense>
#include <cmath>
#include <nlohmann/json.hpp>
#include <numbers>

#include "calib/csv.h"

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
    if (r[0] != std::round(r[0]) || r[1] != std::round(r[1]))
      return make_error(path + ":" + std::to_string(table->lines[k]) + ": grid indices i and j must be integers");
    out.push_back({static_cast<int>(r[0]), static_cast<int>(r[1]), {r[2], r[3], r[4]}});
  }
  return out;
}

Result<ScreenRegistration> fit_screen(std::span<const GridPoint> points, double step) {
  if (points.size() < 4)
    return make_error("screen: " + std::to_string(points.size()) + " grid points, at least 4 needed");
  if (!(step > 0.0)) return make_error("screen: the grid step must be positive");
  for (std::size_t k = 0; k < points.size(); ++k)
    for (int c = 0; c < 3; ++c)
      if (!std::isfinite(points[k].optical[c]))
        return make_error("screen: grid point " + std::to_string(k) + " is not finite");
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
  try {
    ScreenRegistration s;
    const auto& rows = j.at("optical_to_screen");
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c)
        s.optical_to_screen[c][r] = rows.at(static_cast<std::size_t>(r)).at(static_cast<std::size_t>(c)).get<double>();
    return s;
  } catch (const nlohmann::json::exception& e) {
    return make_error(std::string("screen registration: ") + e.what());
  }
}

}  // namespace spatial::calib
