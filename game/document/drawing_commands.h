#pragma once
// The parameters of the document commands that tools submit typed (through
// workbench::CommandOutbox::submit), shared by the commands themselves
// (builtin_commands.cpp decodes into these very structs) and the tools that
// make them, so a tool fills fields the compiler checks instead of writing
// JSON by hand. Each struct names its command (kCommand).
//
//   document::CurveCreate curve;
//   curve.points = {...};
//   curve.degree = 1;
//   outbox.submit(curve, time_s, bench.mirror);
//
// On the way the parameters are encoded to JSON (param::encode_params) and
// decoded again by the command, as every request is: the history stores the
// JSON, and a refusal still names the field.
#include <optional>
#include <string_view>
#include <tuple>
#include <vector>

#include "engine/geom/fit.h"
#include "game/document/command_params.h"

namespace spatial::document {

inline constexpr double kMaxWidthMm = 1000.0;            // width_mm, widths_mm in (0, 1000]
inline constexpr std::size_t kMaxCurvePoints = 10'000;   // passage points of a curve (and a sweep's path)
inline constexpr double kMinToleranceMm = 1e-3, kMaxToleranceMm = 100.0;  // stroke.draw's tolerance_mm (fit)

// What a command that makes an object takes besides its geometry.
struct NewObject {
  std::optional<param::Rgba> colour;
  std::optional<double> width_mm;
  ObjectId layer = 0;  // 0: the active layer
  static constexpr auto new_object_fields() {
    return std::tuple{param::colour("colour", &NewObject::colour, "its colour (default near-black)"),
                      param::number("width_mm", &NewObject::width_mm, "its width, mm (default 1)", 0.0, kMaxWidthMm,
                                    /*above_lo=*/true),
                      param::id("layer", &NewObject::layer,
                                "the layer it goes on (default: the active layer, else a new 'Layer 1')")};
  }
};

// stroke.draw: a rough-sketch line from the pen's samples (fitted to tolerance_mm).
struct StrokeDraw : NewObject {
  static constexpr std::string_view kCommand = "stroke.draw";
  std::vector<PenSample> samples;
  double tolerance_mm = 0.5;
  static constexpr auto fields() {
    return std::tuple_cat(
        std::tuple{param::samples("samples", &StrokeDraw::samples, "the pen's samples").required(),
                   param::number("tolerance_mm", &StrokeDraw::tolerance_mm,
                                 "how far the B-spline may stray from the samples, mm (default 0.5)", kMinToleranceMm,
                                 kMaxToleranceMm)},
        new_object_fields());
  }
};

// ribbon.draw: a surface-sketch ribbon from the pen's samples and a width at each.
struct RibbonDraw : NewObject {
  static constexpr std::string_view kCommand = "ribbon.draw";
  std::vector<PenSample> samples;
  std::vector<double> widths_mm;
  static constexpr auto fields() {
    return std::tuple_cat(
        std::tuple{param::samples("samples", &RibbonDraw::samples, "the pen's samples, with its orientations").required(),
                   param::numbers("widths_mm", &RibbonDraw::widths_mm, "the ribbon's width at each sample, mm", 0.0,
                                  kMaxWidthMm, /*above_lo=*/true, param::kMaxSamples)
                       .required()},
        new_object_fields());
  }
};

// curve.create: a NURBS curve through points.
struct CurveCreate : NewObject {
  static constexpr std::string_view kCommand = "curve.create";
  std::vector<geom::Vec3> points;
  int degree = 3;
  static constexpr auto fields() {
    return std::tuple_cat(
        std::tuple{param::points("points", &CurveCreate::points, "the points it passes through, mm", kMaxCurvePoints)
                       .required(),
                   param::integer("degree", &CurveCreate::degree, "its degree (default 3)", 1,
                                  geom::kInterpolationMaxDegree)},
        new_object_fields());
  }
};

}  // namespace spatial::document
