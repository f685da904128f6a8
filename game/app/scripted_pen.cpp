#include "game/app/scripted_pen.h"

#include <cmath>
#include <numbers>

namespace spatial::game {

void ScriptedPenSystem::run(frame::Context<ScriptedPenSystem>& ctx) {
  constexpr double kPeriodS = 2.0, kPressedS = 1.5, kRadiusMm = 150.0, kDepthMm = 200.0;
  input::PenState& pen = ctx.resource<input::PenState>();
  const double t = ctx.frame().time_s;
  const double phase = std::fmod(t, kPeriodS);
  const double angle = 2.0 * std::numbers::pi * phase / kPeriodS;
  // Screen frame: X toward the viewer, Y horizontal, Z vertical.
  pen.position_mm = {kDepthMm, kRadiusMm * std::cos(angle), kRadiusMm * std::sin(angle)};
  pen.raw_position_mm = pen.position_mm;
  pen.buttons = phase < kPressedS ? input::kPenPrimary : 0u;
  pen.tracked = true;
  pen.sample_time_s = t;
}

}  // namespace spatial::game
