#pragma once
// Small scenes for the renderer's golden-image tests and benchmarks, built
// as ECS entities with drawable components (the way the application feeds
// the renderer). Screen: 400 x 300 mm, eyes 600 mm in front of it.
#include <string>
#include <vector>

#include "engine/ecs/registry.h"
#include "engine/render/render_prep.h"

namespace spatial::render::test {

inline constexpr ScreenRect kTestScreen{400.0, 300.0, 0.0};
StereoViews test_views();

// Names: strokes, ribbons, nurbs_patch, zebra, handles_menu, guide_structure, stereo.
std::vector<std::string> scene_names();
void build_scene(const std::string& name, ecs::Registry& registry, HudText& hud);

// The benchmark scene: `segments` stroke segments (in strokes of 100) plus `surfaces` shaded patches.
void build_load_scene(ecs::Registry& registry, int segments, int surfaces);

// Runs the drawable sync once (as render.prepare does) into `store`.
std::uint64_t sync_scene(ecs::Registry& registry, const HudText& hud, DrawableSync& sync, GeometryStore& store);

}  // namespace spatial::render::test
