#include "game/tools/surface_build/surface_build.h"

#include <algorithm>

#include "game/core/tool_registry.h"

namespace spatial::tools::surface_build {

int curves_needed(std::string_view f) {
  if (f == "ruled" || f == "t_type" || f == "sweep") return 2;
  if (f == "coons") return 4;
  return 0;  // loft
}

void SurfaceBuildSystem::run(frame::Context<SurfaceBuildSystem>& ctx) {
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
  if (needed > 0 && int(state.curves.size()) == needed) build();
}

void install_surface_build(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::PenClick, workbench::Workbench, SurfaceBuild, Outbox>(resources);
  graph.add(SurfaceBuildSystem{});
}

}  // namespace spatial::tools::surface_build

SPATIAL_REGISTER_TOOL("surface_build", "Clean Up: surfaces from picked curves (ruled, T-type, sweep, loft, Coons)",
                      spatial::tools::surface_build::install_surface_build)
SPATIAL_REGISTER_OUTBOX("surface_build", spatial::tools::surface_build::Outbox)
