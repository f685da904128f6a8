#pragma once
// depth_cues: what tells the designer where things are in depth, besides
// the stereo itself (and, at the desktop in mono, instead of it):
//   - a floor grid on the car's ground plane (CarPackage::ground_z_mm), in
//     document millimetres (minor lines every 100 mm, major every 500 mm), so
//     it scales and turns with the workspace like the model;
//   - a drop line from the pen's tip straight down (document -Z) to the floor
//     and a soft shadow disc where it lands, so the pen's height and depth
//     read against the floor;
//   - the mirror plane (the car's centre plane), faintly, while mirror
//     drawing is on.
// Each is switched by Workbench::view (floor_grid, pen_shadow, mirror_plane:
// the menu's VIEW icons). Everything is drawn semi-transparent
// (DrawLayer::Transparent): the model hides the grid behind it, never the
// reverse.
#include <glm/vec3.hpp>
#include <string_view>
#include <vector>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "game/view/floor_grid.h"
#include "game/workbench/car_package.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::depth_cues {

// The cues as the preview draws them, in the screen frame.
struct DepthCues {
  static constexpr std::string_view kTypeName = "depth_cues.DepthCues";
  enum class Part { Grid, Drop, MirrorPlane };
  Part part = Part::Grid;
  bool visible = false;
  std::vector<glm::vec3> points_mm;          // Grid: quads (4 corners each); Drop: tip, foot; MirrorPlane: 4 corners
  glm::vec3 floor_normal{0.0f, 0.0f, 1.0f};  // the floor's up in the screen frame (Drop: the shadow's plane)
  float shadow_mm = 0.0f;                    // Drop: the shadow disc's diameter
  friend bool operator==(const DepthCues&, const DepthCues&) = default;
};

// Where a point (document frame) drops onto the ground plane.
glm::dvec3 drop_to_floor(const workbench::CarPackage& car, const glm::dvec3& p);

struct DepthCuesSystem {
  static constexpr std::string_view kName = "depth_cues.place";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState, workbench::Workbench, workbench::Workspace>;
  using Writes = frame::TypeList<DepthCues>;
  void run(frame::Context<DepthCuesSystem>& ctx);

 private:
  bool made_ = false;
  glm::dmat4 grid_for_{0.0};  // the workspace the grid was placed for
};

void install_depth_cues(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::depth_cues
