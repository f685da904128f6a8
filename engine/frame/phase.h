#pragma once
// The fixed phases of a frame, in execution order. Every system and GPU pass
// belongs to exactly one; phases are separated by sync points where recorded
// structural changes are applied.
#include <array>
#include <cstdint>
#include <string_view>

namespace spatial::frame {

enum class Phase : std::uint8_t {
  Input,         // devices -> raw samples (tracker, 3D mouse, desktop pointer)
  Registration,  // raw samples -> screen-frame poses (calibration A, B; eye points with C)
  Interaction,   // gestures, command switching, tools reacting to the pen
  Modeling,      // geometry updates: fitting, mirror, NURBS tessellation
  RenderPrep,    // ECS -> draw lists and GPU uploads
  Render,        // GPU passes (stereo views, HUD, present)
};

inline constexpr std::size_t kPhaseCount = 6;

inline constexpr std::array<Phase, kPhaseCount> kAllPhases = {Phase::Input,    Phase::Registration, Phase::Interaction,
                                                              Phase::Modeling, Phase::RenderPrep,   Phase::Render};

constexpr std::string_view phase_name(Phase p) {
  switch (p) {
    case Phase::Input:
      return "input";
    case Phase::Registration:
      return "registration";
    case Phase::Interaction:
      return "interaction";
    case Phase::Modeling:
      return "modeling";
    case Phase::RenderPrep:
      return "render-prep";
    case Phase::Render:
      return "render";
  }
  return "?";
}

}  // namespace spatial::frame
