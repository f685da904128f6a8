#pragma once
// PenState: the pen as the interaction phase sees it, a frame resource.
//
// Written in the input/registration phases (by the tracker and registration
// systems; by a scripted source in the smoke run) and read by tools. Positions
// are in the screen frame, millimetres (docs/ARCHITECTURE.md, "Coordinates").
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <string_view>

namespace spatial::input {

enum PenButton : std::uint32_t {
  kPenPrimary = 1u << 0,
  kPenSecondary = 1u << 1,
  kAuxPrimary = 1u << 2,
};

struct PenState {
  static constexpr std::string_view kTypeName = "input.PenState";

  glm::dvec3 position_mm{0.0};      // smoothed (1€) for drawing
  glm::dvec3 raw_position_mm{0.0};  // registered and guarded, not smoothed (gesture recognition filters its own way)
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
  std::uint32_t buttons = 0;
  bool tracked = false;
  double sample_time_s = 0.0;
  // The non-dominant hand's sensor (its clicks: kAuxPrimary), registered, not
  // smoothed. Without one (the desktop) the aux click is taken at the pen.
  glm::dvec3 aux_position_mm{0.0};
  bool aux_tracked = false;

  [[nodiscard]] bool pressed(std::uint32_t button) const { return (buttons & button) != 0; }
};

}  // namespace spatial::input
