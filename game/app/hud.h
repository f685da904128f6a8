#pragma once
// The application's HUD (render::HudText, drawn on the screen plane): what
// the designer needs at a glance, in words rather than numbers, and for a
// few seconds what just happened.
//
//   ROUGH SKETCH  LINE  MIRROR  SNAP  LOFT: PICK CURVES
//   LAYER 2 (LOCKED)  COLOUR RED  WIDTH 2 MM  SCALE 1:2  ZEBRA
//   PEN 150 MM OUT  TRACKER OK  16.7 MS
//   ALTERNATIVE 2 OF 3: VERSION B           <- only when the history has branches
//   SAVED SKETCH.SSK                        <- transient messages, newest last
#include <deque>
#include <glm/vec4.hpp>
#include <string>
#include <vector>

#include "game/document/history.h"
#include "game/workbench/workbench.h"

namespace spatial::app {

// The colour's name from the palette (the menu's), or #RRGGBB.
std::string colour_name(const glm::vec4& colour);
// The workspace's scale as the designer says it: 1:2, 1:1, 2:1, 1:2.5.
std::string scale_text(double screen_mm_per_document_mm);

// Messages shown for a few seconds (refusals, saves, recoveries), newest last.
class HudMessages {
 public:
  static constexpr double kShowS = 4.0;
  static constexpr std::size_t kMaxShown = 3;
  void post(std::string text, double now_s);
  // The messages still shown at `now_s` (older ones are dropped).
  std::vector<std::string> shown(double now_s);

 private:
  std::deque<std::pair<double, std::string>> messages_;
};

struct HudInputs {
  const workbench::Workbench* bench = nullptr;
  const workbench::LayerState* layers = nullptr;
  const workbench::Workspace* workspace = nullptr;
  std::string armed_function;  // a surface function picking curves, or empty
  bool tracked = false;
  bool desktop = false;       // the mouse pen: show its depth
  double pen_depth_mm = 0.0;  // the pen plane's distance in front of the screen
  double frame_ms = 0.0;
  // The undo tree: its alternative line (History::describe_alternative) is
  // shown when it has more than one alternative. Null: no line.
  const document::History* history = nullptr;
};
std::vector<std::string> hud_lines(const HudInputs& in, std::vector<std::string> messages);

}  // namespace spatial::app
