#include "game/app/hud.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>

namespace spatial::app {

namespace {
std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}
std::string number(double v) {  // 2, 2.5, 0.25: no trailing zeros
  char text[32];
  std::snprintf(text, sizeof text, "%.2f", v);
  std::string s = text;
  while (!s.empty() && s.back() == '0') s.pop_back();
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}
}  // namespace

// The menu's palette by name (game/tools/menu/menu.cpp's colour icons, the
// same values); any other colour (the menu's HUE / LIGHT / SAT strips make
// them) as #RRGGBB.
std::string colour_name(const glm::vec4& c) {
  struct Named {
    const char* name;
    glm::vec3 rgb;
  };
  static const Named kPalette[] = {
      {"BLACK", {0.1f, 0.1f, 0.1f}},    {"RED", {0.85f, 0.15f, 0.1f}},     {"BLUE", {0.1f, 0.35f, 0.85f}},
      {"GREEN", {0.1f, 0.6f, 0.2f}},    {"WHITE", {0.95f, 0.95f, 0.95f}},  {"GREY", {0.5f, 0.5f, 0.5f}},
      {"ORANGE", {0.95f, 0.55f, 0.1f}}, {"YELLOW", {0.95f, 0.85f, 0.15f}}, {"PURPLE", {0.55f, 0.2f, 0.75f}},
      {"CYAN", {0.1f, 0.75f, 0.85f}},   {"BROWN", {0.5f, 0.3f, 0.15f}},    {"PINK", {0.95f, 0.5f, 0.7f}},
      {"DK GREY", {0.3f, 0.3f, 0.3f}},  {"SILVER", {0.75f, 0.75f, 0.75f}},
  };
  for (const Named& n : kPalette)
    if (std::abs(n.rgb.r - c.r) < 0.03f && std::abs(n.rgb.g - c.g) < 0.03f && std::abs(n.rgb.b - c.b) < 0.03f)
      return n.name;
  char hex[16];
  auto byte = [](float v) { return static_cast<unsigned>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f)); };
  std::snprintf(hex, sizeof hex, "#%02X%02X%02X", byte(c.r), byte(c.g), byte(c.b));
  return hex;
}

std::string scale_text(double s) {
  if (!(s > 0.0) || !std::isfinite(s)) return "?";
  if (std::abs(s - 1.0) < 1e-3) return "1:1";
  return s < 1.0 ? "1:" + number(1.0 / s) : number(s) + ":1";
}

void HudMessages::post(std::string text, double now_s) {
  messages_.emplace_back(now_s, upper(std::move(text)));
  while (messages_.size() > 16) messages_.pop_front();
}

std::vector<std::string> HudMessages::shown(double now_s) {
  while (!messages_.empty() && now_s - messages_.front().first > kShowS) messages_.pop_front();
  std::vector<std::string> out;
  const std::size_t first = messages_.size() > kMaxShown ? messages_.size() - kMaxShown : 0;
  for (std::size_t i = first; i < messages_.size(); ++i) out.push_back(messages_[i].second);
  return out;
}

std::vector<std::string> hud_lines(const HudInputs& in, std::vector<std::string> messages) {
  const workbench::Workbench& bench = *in.bench;
  std::string mode = std::string(workbench::to_string(bench.mode)) + "  " + upper(bench.tool) +
                     (bench.mirror ? "  MIRROR" : "") + (bench.snapping ? "  SNAP" : "");
  if (!in.armed_function.empty()) mode += "  " + upper(in.armed_function) + ": PICK CURVES";
  std::string layer = "LAYER -";
  if (in.layers) {
    if (const auto* l = in.layers->find(in.layers->active)) {
      const std::string name = upper(l->name);
      layer = name.rfind("LAYER", 0) == 0 ? name : "LAYER " + name;  // "LAYER 1", not "LAYER LAYER 1"
      if (!l->visible) layer += " (HIDDEN)";
      if (l->locked) layer += " (LOCKED)";
    }
  }
  char width[32];
  std::snprintf(width, sizeof width, "WIDTH %s MM", number(bench.width_mm).c_str());
  std::string style = layer + "  COLOUR " + colour_name(bench.colour) + "  " + width;
  if (in.workspace) style += "  SCALE " + scale_text(in.workspace->scale);
  if (bench.view.zebra) style += "  ZEBRA";
  char timing[32];
  std::snprintf(timing, sizeof timing, "%.1f MS", in.frame_ms);
  std::string status = std::string("TRACKER ") + (in.tracked ? "OK" : "LOST") + "  " + timing;
  if (in.desktop) {
    char depth[48];
    std::snprintf(depth, sizeof depth, "PEN %.0f MM OUT  ", in.pen_depth_mm);
    status = depth + status;
  }
  std::vector<std::string> lines = {mode, style, status};
  if (in.history)
    if (std::string alternative = in.history->describe_alternative(); !alternative.empty())
      lines.push_back(upper(std::move(alternative)));
  // A message that only repeats the alternative's line (the switch's notice) is not shown twice.
  for (std::string& m : messages)
    if (lines.size() == 3 || m != lines.back()) lines.push_back(std::move(m));
  return lines;
}

}  // namespace spatial::app
