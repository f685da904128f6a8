// spatial-calib screen / depth / eyes: screen registration (B), perceptual
// depth correction (C) and eye points (docs/CALIBRATION.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "calib/calibration_file.h"
#include "calib/csv.h"
#include "calib/depth_correction.h"
#include "calib/eye_model.h"
#include "calib/registration.h"
#include "calib/screen_registration.h"
#include "engine/cli/subcommand.h"

namespace spatial::calib {
namespace {

// What is about to be written is read back by its loader first, so a fit
// that came out non-finite or implausible is refused, never written.
template <class Loader>
std::function<Status(const nlohmann::json&)> checked_by(Loader loader) {
  return [loader](const nlohmann::json& j) -> Status {
    if (auto r = loader(j); !r) return r.error();
    return {};
  };
}

int fail(const char* command, const std::string& message) {
  std::cerr << "spatial-calib " << command << ": error: " << message << "\n";
  return cli::kExitFailure;
}

class ScreenCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("GRID", grid_, "Measured grid CSV (i,j,ox,oy,oz); (0,0) is the screen centre, i to the right, j up")
        ->required();
    app.add_option("--step", step_, "Grid step, mm")->check(CLI::Range(1.0, 10000.0));
    app.add_option("--out", out_, "Screen registration JSON to write")->required();
  }
  int run() override {
    auto points = read_grid_points(grid_);
    if (!points) return fail("screen", points.error().message);
    auto screen = fit_screen(*points, step_);
    if (!screen) return fail("screen", screen.error().message);
    if (Status s = write_checked_json(out_, to_json(*screen), checked_by(screen_from_json)); !s)
      return fail("screen", s.error().message);
    std::printf("screen from %zu grid points: residual rms %.3f mm, max %.3f mm, off-plane rms %.3f mm\n", screen->n,
                screen->rms, screen->max, screen->plane_rms);
    std::printf("measured step %.3f x %.3f mm (nominal %.1f), skew %.4f deg\nwrote %s\n", screen->step_y,
                screen->step_z, step_, screen->skew_deg, out_.c_str());
    return cli::kExitOk;
  }

 private:
  std::string grid_, out_;
  double step_ = 100.0;
};

class DepthCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("SAMPLES", samples_, "Samples CSV (lx,ly,lz,rx,ry,rz,tx,ty,tz,px,py,pz; screen frame, mm)")
        ->required();
    app.add_option("--out", out_, "Depth correction JSON to write")->required();
  }
  int run() override {
    auto samples = read_depth_samples(samples_);
    if (!samples) return fail("depth", samples.error().message);
    auto fit = fit_depth_correction(*samples);
    if (!fit) return fail("depth", fit.error().message);
    if (Status s = write_checked_json(out_, to_json(fit->correction), checked_by(depth_from_json)); !s)
      return fail("depth", s.error().message);
    const DepthCorrection& c = fit->correction;
    std::printf("depth correction from %zu samples: viewer model rms %.3f mm\n", fit->n, fit->model_rms);
    std::printf(
        "  left eye offset  %8.3f %8.3f %8.3f mm\n  right eye offset %8.3f %8.3f %8.3f mm\n  screen offset    %8.3f "
        "mm\n",
        c.left_offset.x, c.left_offset.y, c.left_offset.z, c.right_offset.x, c.right_offset.y, c.right_offset.z,
        c.screen_offset);
    std::printf("  mean depth difference of the samples %.3f mm; predicted after correction %.3f mm\nwrote %s\n",
                fit->mean_depth_before, fit->mean_depth_after, out_.c_str());
    return cli::kExitOk;
  }

 private:
  std::string samples_, out_;
};

Result<std::vector<EyeMarkSample>> read_marks(const std::string& path) {
  auto table = read_csv(path);
  if (!table) return table.error();
  constexpr std::string_view cols[] = {"hx", "hy", "hz", "hqw", "hqx", "hqy", "hqz", "px", "py", "pz"};
  auto v = numeric_columns(*table, cols);
  if (!v) return v.error();
  std::vector<EyeMarkSample> out;
  for (std::size_t k = 0; k < v->size(); ++k) {
    const auto& r = (*v)[k];
    const Quat q(r[3], r[4], r[5], r[6]);
    if (std::abs(glm::length(q) - 1.0) > 1e-3)
      return make_error(path + ":" + std::to_string(table->lines[k]) +
                        ": the head orientation (hqw,hqx,hqy,hqz) is not a unit quaternion");
    out.push_back({{{r[0], r[1], r[2]}, glm::normalize(q)}, {r[7], r[8], r[9]}});
  }
  return out;
}

class EyesCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("LEFT", left_, "Readings with the pen on the left lens mark (hx,hy,hz,hqw,hqx,hqy,hqz,px,py,pz)")
        ->required();
    app.add_option("RIGHT", right_, "Readings with the pen on the right lens mark")->required();
    app.add_option("--ipd", options_.ipd, "Interpupillary distance, mm (to 0.5 mm)")
        ->required()
        ->check(CLI::Range(40.0, 85.0));
    app.add_option("--eye-relief", options_.eye_relief, "Lens mark to eye centre, mm")->check(CLI::Range(0.0, 40.0));
    app.add_option("--out", out_, "Eye model JSON to write")->required();
    app.add_option("--calibration", calibration_,
                   "Register raw readings first with this tracker correction (spatial-calib fit)");
    app.add_option("--screen", screen_, "... and this screen registration (spatial-calib screen)");
  }
  int run() override {
    auto l = read_marks(left_);
    if (!l) return fail("eyes", l.error().message);
    auto r = read_marks(right_);
    if (!r) return fail("eyes", r.error().message);
    if (!calibration_.empty() || !screen_.empty()) {
      // Raw tracker readings: both sensors through A and B, so the eye model
      // lives in the registered head frame the application uses.
      auto reg = Registration::load(calibration_, screen_, "", "");
      if (!reg) return fail("eyes", reg.error().message);
      for (auto* marks : {&*l, &*r})
        for (EyeMarkSample& m : *marks) {
          m.head = reg->to_screen(m.head);
          m.pen_tip = reg->to_screen({m.pen_tip, Quat(1.0, 0.0, 0.0, 0.0)}).position;
        }
    }
    auto model = fit_eye_model(*l, *r, options_);
    if (!model) return fail("eyes", model.error().message);
    if (Status s = write_checked_json(out_, to_json(*model), checked_by(eye_model_from_json)); !s)
      return fail("eyes", s.error().message);
    std::printf("eye model: ipd %.1f mm, midpoint in head frame %.2f %.2f %.2f mm\nwrote %s\n", model->ipd,
                model->midpoint_in_head.x, model->midpoint_in_head.y, model->midpoint_in_head.z, out_.c_str());
    return cli::kExitOk;
  }

 private:
  std::string left_, right_, out_, calibration_, screen_;
  EyeFitOptions options_;
};

}  // namespace
}  // namespace spatial::calib

SPATIAL_REGISTER_SUBCOMMAND("spatial-calib", "screen", "Fit the screen frame (matrix B) from a measured projected grid",
                            spatial::calib::ScreenCommand)
SPATIAL_REGISTER_SUBCOMMAND("spatial-calib", "depth",
                            "Fit the perceptual depth correction (C) from pen-on-target samples",
                            spatial::calib::DepthCommand)
SPATIAL_REGISTER_SUBCOMMAND("spatial-calib", "eyes", "Fit the eye points from pen-on-lens-mark readings and the IPD",
                            spatial::calib::EyesCommand)
