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
// steady hand gives a clean edge and a change of pace a smooth taper. Shown live; on release a `ribbon.draw` command
// stores the samples, the widths and the two-row subdivision cage (drawn as its OpenSubdiv limit surface). Mirror works
// as for lines.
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

// The ribbon being drawn, in the screen frame, drawn as it will be stored
// (document::ribbon_cage's two-row cage, its OpenSubdiv limit surface): the
// last faces, which the next samples still change. The faces before them are
// final and go to LiveRibbonParts, so a frame's work does not grow with the
// ribbon: each frame evaluates a cage of about kRibbonTailFaces +
// kRibbonMarginFaces columns, whatever the ribbon's length.
struct LiveRibbon {
  static constexpr std::string_view kTypeName = "ribbon_sketch.LiveRibbon";
  std::vector<glm::vec3> positions_mm, normals;
  std::vector<std::uint32_t> indices;
  glm::vec4 colour{0.9f, 0.6f, 0.2f, 1.0f};
  std::size_t faces_evaluated = 0;  // limit-surface faces tessellated this frame (bounded)
};

// A finished piece of the ribbon being drawn: final when made; its drawable
// is made once (the frame it appears) and left alone after.
struct LiveRibbonPart {
  static constexpr std::string_view kTypeName = "ribbon_sketch.LiveRibbonPart";
  std::vector<glm::vec3> positions_mm, normals;
  std::vector<std::uint32_t> indices;
  glm::vec4 colour{0.9f, 0.6f, 0.2f, 1.0f};
  bool shown = false;
};

// The live preview's tessellation: segments per cage face (each way).
inline constexpr int kRibbonSegments = 3;
// Faces whose cage columns may still change (the last column moves with the
// next sample; a face's limit depends on the columns next to it and on the
// end corner's rule): they are re-evaluated every frame.
inline constexpr int kRibbonTailFaces = 5;
// Columns before the first changing face that its cage window starts with, so
// the window's own start corner does not reach the faces evaluated.
inline constexpr int kRibbonMarginFaces = 3;
// Final faces are handed to a LiveRibbonPart this many at a time.
inline constexpr std::size_t kRibbonPartFaces = 64;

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
  double travel_ = 0.0;                                // path length over recent_
  double stage_ = 0.0, out_ = 0.0;
};

struct RibbonSketchSystem {
  static constexpr std::string_view kName = "ribbon_sketch.draw";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState, workbench::Workbench, workbench::Workspace, workbench::LayerState>;
  using Writes = frame::TypeList<LiveRibbon, LiveRibbonPart, Outbox>;
  void run(frame::Context<RibbonSketchSystem>& ctx);

 private:
  struct Sample {
    double t;
    glm::dvec3 p;
    glm::dquat q;
    double width;
  };
  struct Column {
    glm::dvec3 left, right;
  };
  void finish(frame::Context<RibbonSketchSystem>& ctx, const workbench::Workbench& bench);
  // The preview after a new sample: final faces to parts, the rest to `live`.
  void update_preview(frame::Context<RibbonSketchSystem>& ctx, LiveRibbon& live);
  bool drawing_ = false;
  bool refused_press_ = false;  // this press began on a hidden or locked layer: ignored until released
  std::vector<Sample> samples_;             // document coordinates (what is stored)
  std::vector<document::PenSample> shown_;  // screen frame (what is drawn), with shown_widths_
  std::vector<double> shown_widths_;
  std::vector<Column> columns_;  // the cage's final columns (all but the last), screen frame
  std::size_t final_faces_ = 0;  // faces in parts or in final_
  LiveRibbonPart final_;         // final faces not yet in a part
  std::size_t final_count_ = 0;  // ... how many
  bool parts_unshown_ = false;
  glm::vec4 colour_{0.0f};
  RibbonWidthFilter width_;
  glm::dvec3 last_screen_{0.0};
  std::uint64_t ribbons_ = 0;
};

void install_ribbon_sketch(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::ribbon_sketch
