#include "game/workbench/menu.h"

#include <algorithm>
#include <cmath>

#include "game/workbench/guides.h"

namespace spatial::workbench {

bool on_icon(const MenuIcon& icon, const glm::dvec3& p) {
  const glm::dvec3 d = p - icon.centre_mm;
  const double h = 0.5 * icon.size_mm;
  return std::abs(d.x) <= h && std::abs(d.y) <= h && std::abs(d.z) <= h;
}

bool ray_on_icon(const MenuIcon& icon, const glm::dvec3& eye, const glm::dvec3& tip) {
  const double dx = tip.x - eye.x;
  if (std::abs(dx) < 1e-9) return false;  // along the icon's plane
  const double t = (icon.centre_mm.x - eye.x) / dx;
  if (!(t > 0.0)) return false;  // behind the eye
  const glm::dvec2 at = place_on_icon(icon, eye, tip);
  return std::abs(at.x) <= 1.0 && std::abs(at.y) <= 1.0;
}

glm::dvec2 place_on_icon(const MenuIcon& icon, const glm::dvec3& p) {
  const double h = 0.5 * icon.size_mm;
  return {(p.y - icon.centre_mm.y) / h, (p.z - icon.centre_mm.z) / h};
}

glm::dvec2 place_on_icon(const MenuIcon& icon, const glm::dvec3& eye, const glm::dvec3& tip) {
  const double dx = tip.x - eye.x;
  if (std::abs(dx) < 1e-9) return place_on_icon(icon, tip);
  const double t = (icon.centre_mm.x - eye.x) / dx;
  return place_on_icon(icon, eye + t * (tip - eye));
}

double strip_value(double across) { return std::clamp(0.5 + 0.5 * across / kStripSpan, 0.0, 1.0); }

glm::vec3 hsl_to_rgb(const glm::vec3& hsl) {
  const float h = hsl.x - std::floor(hsl.x), s = std::clamp(hsl.y, 0.0f, 1.0f), l = std::clamp(hsl.z, 0.0f, 1.0f);
  const float c = (1.0f - std::abs(2.0f * l - 1.0f)) * s;
  auto channel = [&](float n) {  // the standard formulation: k = (n + 12 h) mod 12
    const float k = std::fmod(n + 12.0f * h, 12.0f);
    return l - 0.5f * c * std::clamp(std::min(k - 3.0f, 9.0f - k), -1.0f, 1.0f);
  };
  return {channel(0.0f), channel(8.0f), channel(4.0f)};
}

glm::vec3 rgb_to_hsl(const glm::vec3& rgb) {
  const float r = std::clamp(rgb.r, 0.0f, 1.0f), g = std::clamp(rgb.g, 0.0f, 1.0f), b = std::clamp(rgb.b, 0.0f, 1.0f);
  const float hi = std::max({r, g, b}), lo = std::min({r, g, b}), c = hi - lo, l = 0.5f * (hi + lo);
  if (c < 1e-6f) return {0.0f, 0.0f, l};
  const float s = c / (1.0f - std::abs(2.0f * l - 1.0f));
  float h = hi == r ? std::fmod((g - b) / c + 6.0f, 6.0f) : hi == g ? (b - r) / c + 2.0f : (r - g) / c + 4.0f;
  return {h / 6.0f, std::clamp(s, 0.0f, 1.0f), l};
}

namespace {
// The pencil colour with one HSL part set from a strip's value (menu.h: "colour.hue", ...).
bool custom_colour(const std::string& action, double value, Workbench& bench) {
  glm::vec3 hsl = rgb_to_hsl(glm::vec3(bench.colour));
  const float v = static_cast<float>(value);
  if (action == "colour.hue") {
    hsl.x = std::min(v, 0.999f);
    if (hsl.y < 0.15f) hsl.y = 0.8f;
    if (hsl.z < 0.2f || hsl.z > 0.8f) hsl.z = 0.5f;
  } else if (action == "colour.lightness") {
    hsl.z = v;
  } else if (action == "colour.saturation") {
    hsl.y = v;
  } else {
    return false;
  }
  bench.colour = glm::vec4(hsl_to_rgb(hsl), bench.colour.a);
  return true;
}

// The view cue a "view.*" toggle icon switches, or null.
template <class Cues>
auto view_toggle(const std::string& action, Cues& view) -> decltype(&view.floor_grid) {
  if (action == "view.grid") return &view.floor_grid;
  if (action == "view.shadow") return &view.pen_shadow;
  if (action == "view.mirror_plane") return &view.mirror_plane;
  if (action == "view.zebra") return &view.zebra;
  return nullptr;
}
}  // namespace

double next_zebra_stripes(double stripes) {
  for (const double step : kZebraStripeSteps)
    if (step > stripes + 1e-9) return step;
  return kZebraStripeSteps[0];
}

glm::dmat4 rescaled_workspace(const Workspace& ws, double scale, const glm::dvec3& pivot) {
  const double factor = scale / ws.scale;
  glm::dmat4 about(1.0);
  about[0][0] = about[1][1] = about[2][2] = factor;
  about[3] = glm::dvec4(pivot - factor * pivot, 1.0);
  return about * ws.to_screen;
}

bool apply_menu_action(const MenuIcon& icon, Workbench& bench, CommandOutbox& outbox, const LayerState& layers,
                       const Workspace& workspace, const glm::dvec2& place) {
  const auto& v = icon.value;
  if (icon.action == "tool") return v.is_string() && choose_tool(bench, v.get<std::string>());
  if (icon.action.starts_with("colour.")) return custom_colour(icon.action, strip_value(place.x), bench);
  if (icon.action == "history.previous" || icon.action == "history.next") {
    outbox.push("history.alternative", {{"step", icon.action == "history.next" ? 1 : -1}});
    return true;
  }
  if (icon.action == "view.frame_all" || icon.action == "view.reset") {
    bench.view_request =
        icon.action == "view.frame_all" ? Workbench::ViewRequest::FrameAll : Workbench::ViewRequest::ResetView;
    return true;
  }
  if (icon.action == "colour") {
    if (!v.is_array() || v.size() != 4) return false;
    bench.colour = {v[0].get<float>(), v[1].get<float>(), v[2].get<float>(), v[3].get<float>()};
    return true;
  }
  if (icon.action == "width") {
    if (!v.is_number() || v.get<double>() <= 0.0) return false;
    bench.width_mm = v.get<double>();
    return true;
  }
  if (icon.action == "layer.new") {
    // A new document draws on an implicit "Layer 1": make it first, so the new layer is the second.
    if (layers.layers.empty()) outbox.push("layer.create", {{"name", "Layer 1"}, {"activate", true}});
    const std::size_t n = std::max<std::size_t>(layers.layers.size(), 1) + 1;
    outbox.push("layer.create", {{"name", "Layer " + std::to_string(n)}, {"activate", true}});
    bench.layer = 0;  // draw on the document's active layer, which the new one becomes
    return true;
  }
  if (icon.action == "layer.next") {
    if (layers.layers.empty()) return false;
    std::size_t next = 0;
    for (std::size_t i = 0; i < layers.layers.size(); ++i)
      if (layers.layers[i].id == layers.active) next = (i + 1) % layers.layers.size();
    outbox.push("layer.set_active", {{"layer", layers.layers[next].id}});
    bench.layer = 0;
    return true;
  }
  if (icon.action == "layer.hide" || icon.action == "layer.lock") {
    const LayerState::Entry* active = layers.find(layers.active);
    if (!active) return false;
    if (icon.action == "layer.hide")
      outbox.push("layer.set_visible", {{"layer", active->id}, {"visible", !active->visible}});
    else
      outbox.push("layer.set_locked", {{"layer", active->id}, {"locked", !active->locked}});
    return true;
  }
  if (icon.action == "mirror") {
    bench.mirror = !bench.mirror;
    outbox.push("mirror.toggle", {{"on", bench.mirror}});
    return true;
  }
  if (icon.action == "guides.car") {
    // One undo step, all or nothing (the document's "compound" command).
    nlohmann::json steps = nlohmann::json::array();
    for (nlohmann::json params : car_package_guides(CarPackage{}))
      steps.push_back({{"command", "guide.create"}, {"params", std::move(params)}});
    outbox.push("compound", {{"name", "car package guides"}, {"steps", std::move(steps)}});
    return true;
  }
  if (icon.action == "mirror.unlink" || icon.action == "object.to_layer") return true;  // select acts on its selection
  if (icon.action == "workspace.scale") {
    if (!v.is_number() || !(v.get<double>() > 0.0)) return false;
    const glm::dmat4 m = rescaled_workspace(workspace, v.get<double>(), glm::dvec3(150.0, 0.0, 0.0));
    nlohmann::json a = nlohmann::json::array();
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) a.push_back(m[c][r]);
    outbox.push("workspace.set", {{"matrix", a}});
    return true;
  }
  if (icon.action == "snap") {
    bench.snapping = !bench.snapping;
    return true;
  }
  if (bool* cue = view_toggle(icon.action, bench.view)) {
    *cue = !*cue;
    return true;
  }
  if (icon.action == "view.zebra_density") {
    bench.view.zebra_stripes = next_zebra_stripes(bench.view.zebra_stripes);
    return true;
  }
  if (icon.action == "surface") {
    static const char* kFunctions[] = {"ruled", "loft", "sweep", "t_type", "coons", "extrude"};
    if (!v.is_string()) return false;
    for (const char* f : kFunctions)
      if (v.get<std::string>() == f) {
        if (const PenToolDescriptor* select = default_pen_tool(Mode::CleanUp)) choose_tool(bench, select->id);
        bench.mode = Mode::CleanUp;
        return true;  // the surface_build tool arms itself from the PenClick
      }
    return false;
  }
  return false;
}

bool icon_is_current(const MenuIcon& icon, const Workbench& bench, const LayerState& layers, const Workspace& workspace,
                     const ArmedSurfaceFunction& armed) {
  if (icon.action == "layer.hide" || icon.action == "layer.lock") {
    const LayerState::Entry* active = layers.find(layers.active);
    if (!active) return false;
    return icon.action == "layer.hide" ? !active->visible : active->locked;
  }
  const auto& v = icon.value;
  if (icon.action == "tool" && v.is_string()) {
    return v.get<std::string>() == bench.tool;
  }
  if (icon.action == "colour" && v.is_array() && v.size() == 4)
    return std::abs(v[0].get<float>() - bench.colour.r) < 1e-3f &&
           std::abs(v[1].get<float>() - bench.colour.g) < 1e-3f && std::abs(v[2].get<float>() - bench.colour.b) < 1e-3f;
  if (icon.action == "width" && v.is_number()) return std::abs(v.get<double>() - bench.width_mm) < 1e-6;
  if (icon.action == "mirror") return bench.mirror;
  if (icon.action == "workspace.scale" && v.is_number()) return std::abs(v.get<double>() - workspace.scale) < 1e-6;
  if (icon.action == "snap") return bench.snapping;
  if (const bool* cue = view_toggle(icon.action, bench.view)) return *cue;
  if (icon.action == "surface" && v.is_string())
    return !armed.function.empty() && v.get<std::string>() == armed.function;
  return false;
}

}  // namespace spatial::workbench
