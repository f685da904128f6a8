#pragma once
// pen_trail: the example tool. While the pen's primary button is held it drops
// a TrailPoint every `spacing_mm` along the pen's path; each point fades over
// `lifetime_s` and is then destroyed. Small on purpose: it shows every part a
// tool has (components, a settings resource, systems in two phases, structural
// changes through the command buffer, self-registration), and
// docs/ARCHITECTURE.md walks through it.
#include <glm/vec3.hpp>
#include <string_view>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"

namespace spatial::tools::pen_trail {

// One dropped point; a component.
struct TrailPoint {
  static constexpr std::string_view kTypeName = "pen_trail.TrailPoint";
  glm::dvec3 position_mm{0.0};
  double born_s = 0.0;
  double intensity = 1.0;  // 1 when dropped, falling linearly to 0 at lifetime_s
};

// The tool's settings; a resource.
struct PenTrailSettings {
  static constexpr std::string_view kTypeName = "pen_trail.Settings";
  double spacing_mm = 5.0;
  double lifetime_s = 1.5;
};

// Interaction phase: drops points behind the pressed pen.
struct PenTrailSpawnSystem {
  static constexpr std::string_view kName = "pen_trail.spawn";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState, PenTrailSettings>;
  using Writes = frame::TypeList<TrailPoint>;

  void run(frame::Context<PenTrailSpawnSystem>& ctx);

 private:
  bool has_last_ = false;  // a point was dropped during the current press
  glm::dvec3 last_mm_{0.0};
};

// Modeling phase: fades points and destroys expired ones.
struct PenTrailFadeSystem {
  static constexpr std::string_view kName = "pen_trail.fade";
  static constexpr frame::Phase kPhase = frame::Phase::Modeling;
  using Reads = frame::TypeList<PenTrailSettings>;
  using Writes = frame::TypeList<TrailPoint>;

  void run(frame::Context<PenTrailFadeSystem>& ctx);
};

// Adds both systems, and default settings unless the world already has some.
void install_pen_trail(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::pen_trail
