#pragma once
// ribbon_sketch: Rough Sketch's Surface Sketch. Dragging the pen with the
// ribbon tool draws a ribbon surface: its direction across follows the pen's
// orientation (the pen's local +Y axis, the flat of its nib) and its width
// follows the pen's speed (Workbench: ribbon_min_width_mm + speed x
// ribbon_width_per_speed_s, at most ribbon_max_width_mm), so a quick sweep
// lays a broad surface and a slow stroke a narrow band. The speed is measured
// over the last kSpeedWindowS of travel (not sample to sample, where tracker
// noise dominates) and the width follows it through two cascaded first-order
// lags of kWidthLagS each (a critically damped response, about 0.15 s), so a
// steady hand gives a clean edge and a change of pace a smooth taper. Shown live; on release a `ribbon.draw` command stores the samples,
// the widths and the two-row subdivision cage (drawn as its OpenSubdiv limit
// surface). Mirror works as for lines.
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <string_view>
#include <vector>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "game/document/document.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::ribbon_sketch {

struct Outbox : workbench::CommandOutbox {
  static constexpr std::string_view kTypeName = "ribbon_sketch.Outbox";
};

// The ribbon being drawn, in the screen frame: its samples and widths so far
// (drawn through document::ribbon_cage, as it will be stored).
struct LiveRibbon {
  static constexpr std::string_view kTypeName = "ribbon_sketch.LiveRibbon";
  std::vector<document::PenSample> samples;
  std::vector<double> widths_mm;
  glm::vec4 colour{0.9f, 0.6f, 0.2f, 1.0f};
};

// The width for a speed, before smoothing.
double ribbon_width(const workbench::Workbench& bench, double speed_mm_s);

inline constexpr double kSpeedWindowS = 0.06;
inline constexpr double kWidthLagS = 0.06;

// The pen's speed and the width it gives, smoothed as described above.
class RibbonWidthFilter {
 public:
  void reset(double width_mm);
  // Feeds one sample (screen frame, mm, s); returns the smoothed width.
  double update(const workbench::Workbench& bench, double t, const glm::dvec3& p);
  [[nodiscard]] double width() const { return out_; }

 private:
  std::vector<std::pair<double, glm::dvec3>> recent_;  // samples inside the speed window (and one before)
  double travel_ = 0.0;  // path length over recent_
  double stage_ = 0.0, out_ = 0.0;
};

struct RibbonSketchSystem {
  static constexpr std::string_view kName = "ribbon_sketch.draw";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState, workbench::Workbench, workbench::Workspace>;
  using Writes = frame::TypeList<LiveRibbon, Outbox>;
  void run(frame::Context<RibbonSketchSystem>& ctx);

 private:
  struct Sample {
    double t;
    glm::dvec3 p;
    glm::dquat q;
    double width;
  };
  void finish(frame::Context<RibbonSketchSystem>& ctx, const workbench::Workbench& bench);
  bool drawing_ = false;
  std::vector<Sample> samples_;
  RibbonWidthFilter width_;
  glm::dvec3 last_screen_{0.0};
  std::uint64_t ribbons_ = 0;
};

void install_ribbon_sketch(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::ribbon_sketch
