#pragma once
// Raw tracker readings and the registered eye points: frame resources.
//
// RawTrackerFrame is written in the input phase by the tracker source (replay,
// network, desktop) with readings in the tracker's own frame (for a magnetic
// tracker: millimetres, origin at the field source). The registration phase
// turns it into screen-frame state (PenState, EyePoints) with the loaded
// calibration (docs/CALIBRATION.md).
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <string_view>
#include <vector>

namespace spatial::input {

enum class Sensor : std::uint8_t { Head, Pen, Aux };

struct SensorReading {
  Sensor sensor = Sensor::Pen;
  double time_s = 0.0;
  glm::dvec3 position_mm{0.0};
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
  bool tracked = true;
};

struct RawTrackerFrame {
  static constexpr std::string_view kTypeName = "input.RawTrackerFrame";
  std::vector<SensorReading> readings;  // the readings of this frame, any order (several per sensor allowed)
  std::uint32_t pen_buttons = 0;        // PenButton bits
  bool screen_frame = false;            // readings are already registered (desktop source, `# frame: screen` traces)
  double time_s = 0.0;                  // the newest reading's time
  // The readings come from a pointer (the desktop mouse, or a trace recorded
  // there): a cursor jumps across the window between two readings but never
  // lies, so the sample guard sets it no speed limit (it still rejects
  // non-finite and out-of-range values).
  bool pointer = false;
};

// The eye points the stereo pass renders with: screen frame, with the
// perceptual depth correction applied, and the projection plane's offset along X.
struct EyePoints {
  static constexpr std::string_view kTypeName = "input.EyePoints";
  glm::dvec3 left_mm{0.0, -31.5, 0.0};
  glm::dvec3 right_mm{0.0, 31.5, 0.0};
  double screen_offset_mm = 0.0;
  bool tracked = false;
};

}  // namespace spatial::input
