// libFuzzer target for the calibration loaders (issue 19 items 8 and 10):
// any bytes must be refused with a message or give a calibration whose every
// use yields finite numbers, never a crash, a hang or undefined behaviour.
// The first byte picks the loader, the rest is the file:
//   0 tracker.json (calibration_from_json: header, fit report, correction)
//   1 a bare correction object (correction_from_json)
//   2 screen.json  3 eyes.json  4 depth.json
//   5 a screen grid CSV through fit_screen, then the writer's check
// Built with clang 14 (-fsanitize=fuzzer,address,undefined) and run briefly by
// ctest from the seed corpus in tests/fuzz/calibration/corpus (real files, the
// selector byte first).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <memory>
#include <string_view>

#include "calib/calibration_file.h"
#include "calib/csv.h"
#include "calib/depth_correction.h"
#include "calib/eye_model.h"
#include "calib/registration.h"
#include "calib/screen_registration.h"
#include "engine/core/json_text.h"

namespace {

using namespace spatial;
using namespace spatial::calib;

void require_finite(const Vec3& v) {
  if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z)) std::abort();
}
void require_finite(const Quat& q) {
  if (!std::isfinite(q.w) || !std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z)) std::abort();
}

// Readings from the field source out to 3 m, with a turned sensor.
constexpr Vec3 kReadings[] = {{0, 0, 0}, {120, -80, 300}, {-400, 650, 900}, {1500, 2000, -2500}, {250, 0, 0}};

void use(const Registration& reg) {
  const Quat turned = glm::normalize(Quat(0.9, 0.1, -0.3, 0.2));
  for (const Vec3& m : kReadings) {
    const Pose p = reg.to_screen({m, turned});
    require_finite(p.position);
    require_finite(p.orientation);
    const StereoEyes e = reg.eye_points({m, turned});
    require_finite(e.left);
    require_finite(e.right);
    if (!std::isfinite(e.screen_offset)) std::abort();
  }
}

void use(std::unique_ptr<PositionCorrection> c) {
  for (const Vec3& m : kReadings) {
    require_finite(c->apply(m));
    const Mat3 j = c->jacobian(m);
    for (int k = 0; k < 3; ++k) require_finite(j[k]);
    require_finite(c->correct({m, Quat(1, 0, 0, 0)}).orientation);
  }
  (void)c->to_json().dump();
  use(Registration(std::move(c), Mat4(1.0), EyeModel{}, DepthCorrection{}));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const int selector = data[0] % 6;
  const std::string_view text(reinterpret_cast<const char*>(data + 1), size - 1);
  if (selector == 5) {
    auto table = parse_csv(text, "grid.csv");
    if (!table || table->rows.size() > 200) return 0;
    constexpr std::string_view cols[] = {"i", "j", "ox", "oy", "oz"};
    auto values = numeric_columns(*table, cols);
    if (!values) return 0;
    std::vector<GridPoint> grid;
    for (const auto& r : *values) {
      if (r[0] != std::round(r[0]) || r[1] != std::round(r[1]) || std::abs(r[0]) > 1000 || std::abs(r[1]) > 1000)
        return 0;
      grid.push_back({static_cast<int>(r[0]), static_cast<int>(r[1]), {r[2], r[3], r[4]}});
    }
    auto fit = fit_screen(grid);
    if (!fit) return 0;
    // What spatial-calib screen would write: either its loader accepts it, or
    // the write is refused; accepted, it must be usable.
    auto back = screen_from_json(to_json(*fit));
    if (back) use(Registration(nullptr, back->optical_to_screen, EyeModel{}, DepthCorrection{}));
    return 0;
  }
  auto j = core::parse_json_text(text, "fuzz");
  if (!j) return 0;
  switch (selector) {
    case 0: {
      auto file = calibration_from_json(*j);
      if (!file) return 0;
      auto c = correction_from_json(file->correction);
      if (!c) std::abort();  // calibration_from_json accepted it, so must the loader
      use(std::move(*c));
      break;
    }
    case 1: {
      auto c = correction_from_json(*j);
      if (c) use(std::move(*c));
      break;
    }
    case 2: {
      auto s = screen_from_json(*j);
      if (s) use(Registration(nullptr, s->optical_to_screen, EyeModel{}, DepthCorrection{}));
      break;
    }
    case 3: {
      auto e = eye_model_from_json(*j);
      if (e) use(Registration(nullptr, Mat4(1.0), *e, DepthCorrection{}));
      break;
    }
    case 4: {
      auto d = depth_from_json(*j);
      if (d) use(Registration(nullptr, Mat4(1.0), EyeModel{}, *d));
      break;
    }
  }
  return 0;
}
