#include "game/tools/surface_build/surface_build.h"

#include <algorithm>
#include <cmath>

#include "game/core/tool_registry.h"

namespace spatial::tools::surface_build {

int curves_needed(std::string_view f) {
  if (f == "ruled" || f == "t_type" || f == "sweep") return 2;
  if (f == "coons") return 4;
  return 0;  // loft
}

std::vector<glm::dvec3> resample_path(const std::vector<glm::dvec3>& path, double spacing, int max_points) {
  if (path.size() < 2) return path;
  std::vector<double> arc(path.size(), 0.0);
  for (std::size_t k = 1; k < path.size(); ++k) arc[k] = arc[k - 1] + glm::distance(path[k - 1], path[k]);
  const double total = arc.back();
  const int spans = std::clamp(static_cast<int>(std::round(total / spacing)), 1, std::max(1, max_points - 1));
  std::vector<glm::dvec3> out;
  std::size_t k = 0;
  for (int i = 0; i <= spans; ++i) {
    const double s = total * i / spans;
    while (k + 2 < path.size() && arc[k + 1] < s) ++k;
    const double w = arc[k + 1] > arc[k] ? std::clamp((s - arc[k]) / (arc[k + 1] - arc[k]), 0.0, 1.0) : 0.0;
    out.push_back(glm::mix(path[k], path[k + 1], w));
  }
  return out;
}

void SurfaceBuildSystem::run(frame::Context<SurfaceBuildSystem>& ctx) {
  if (!marks_made) {
    ctx.emplace(ctx.create(), PickMarks{});
    marks_made = true;
  }
  const std::string before = ctx.resource<const SurfaceBuild>().function;
  pick(ctx);
  const SurfaceBuild& state = ctx.resource<const SurfaceBuild>();
  // What select needs to know (it stays out of the way while a function picks curves): the
  // function this frame's click was for, also in the frame that completes it.
  ctx.resource<workbench::ArmedSurfaceFunction>().function = state.function.empty() ? before : state.function;
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  ctx.view<PickMarks>().each([&](PickMarks& marks) {
    marks.points_mm.clear();
    for (const glm::dvec3& p : state.marks_mm) marks.points_mm.emplace_back(ws.screen_point(p));
  });
}

bool disarm(frame::Resources& resources) {
  auto* state = resources.try_get<SurfaceBuild>();
  if (!state || state->function.empty()) return false;
  *state = SurfaceBuild{};
  if (auto* armed = resources.try_get<workbench::ArmedSurfaceFunction>()) armed->function.clear();
  return true;
}

namespace {
void show_marks(workbench::PreviewContext& p) {
  p.view<PickMarks>().each([&](ecs::Entity e, const PickMarks& m) {
    render::PointsDrawable d;
    d.points_mm = m.points_mm;
    d.color = {0.2f, 0.8f, 0.3f, 0.9f};
    d.diameter_mm = 9.0f;
    d.layer = render::DrawLayer::Overlay;
    d.visible = !m.points_mm.empty();
    p.points(e, d);
  });
}
}  // namespace

void SurfaceBuildSystem::pick(frame::Context<SurfaceBuildSystem>& ctx) {
  const workbench::PenClick& click = ctx.resource<const workbench::PenClick>();
  SurfaceBuild& state = ctx.resource<SurfaceBuild>();
  if (ctx.resource<const workbench::Workbench>().mode != workbench::Mode::CleanUp && !state.function.empty()) {
    state = SurfaceBuild{};
    return;
  }
  if (click.menu_action == "surface") {
    state = SurfaceBuild{};
    state.function = click.menu_value.get<std::string>();
    return;
  }
  if (state.dragging_path) {
    const input::PenState& pen = ctx.resource<const input::PenState>();
    const glm::dvec3 at = ctx.resource<const workbench::Workspace>().document_point(pen.position_mm);
    if (pen.tracked && pen.pressed(input::kPenPrimary)) {
      if (glm::distance(at, state.path_mm.back()) >= 2.0) state.path_mm.push_back(at);
      return;
    }
    state.dragging_path = false;
    double length = 0.0;
    for (std::size_t k = 1; k < state.path_mm.size(); ++k)
      length += glm::distance(state.path_mm[k - 1], state.path_mm[k]);
    if (length >= min_path_mm) {
      nlohmann::json path = nlohmann::json::array();
      for (const glm::dvec3& p : resample_path(state.path_mm, path_spacing_mm)) path.push_back({p.x, p.y, p.z});
      ctx.resource<Outbox>().push("surface.create_sweep", {{"curves", state.curves}, {"path", path}}, "",
                                  pen.sample_time_s, ctx.resource<const workbench::Workbench>().mirror);
      state = SurfaceBuild{};
    }
    state.path_mm.clear();  // a click: the path curve is picked next
    return;
  }
  if (state.function.empty() || click.action != game::SwitchAction::Selected) return;
  bool is_curve = false;
  ctx.view<const document::Curve, const document::DocObject>().each(
      [&](const document::Curve&, const document::DocObject& o) { is_curve = is_curve || o.id == click.object; });
  if (!is_curve) return;
  auto build = [&] {
    nlohmann::json ids = state.curves;
    ctx.resource<Outbox>().push("surface.create_" + state.function, {{"curves", ids}}, "", click.time_s,
                                ctx.resource<const workbench::Workbench>().mirror);
    state = SurfaceBuild{};
  };
  const bool again = std::find(state.curves.begin(), state.curves.end(), click.object) != state.curves.end();
  const int needed = curves_needed(state.function);
  if (again) {
    if (needed == 0 && state.curves.size() >= 2) build();  // the loft is finished by re-clicking a curve
    return;
  }
  state.curves.push_back(click.object);
  state.marks_mm.push_back(click.position_mm);
  if (state.function == "sweep" && state.curves.size() == 1) {
    state.dragging_path = true;  // a drag from here is the path
    state.path_mm = {click.position_mm};
  }
  if (needed > 0 && int(state.curves.size()) == needed) build();
}

void install_surface_build(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::PenClick, workbench::Workbench, SurfaceBuild, Outbox, input::PenState,
                              workbench::Workspace, workbench::ArmedSurfaceFunction>(resources);
  graph.add(SurfaceBuildSystem{});
}

}  // namespace spatial::tools::surface_build

SPATIAL_REGISTER_TOOL("surface_build", "Clean Up: surfaces from picked curves (ruled, T-type, sweep, loft, Coons)",
                      spatial::tools::surface_build::install_surface_build)
SPATIAL_REGISTER_OUTBOX("surface_build", spatial::tools::surface_build::Outbox)
SPATIAL_REGISTER_PREVIEW("surface_build", spatial::tools::surface_build::PickMarks,
                         spatial::tools::surface_build::show_marks)
