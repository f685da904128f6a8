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

// The benchmark scenes: `segments` stroke segments (strokes of 100, 2 mm wide)
// plus `surfaces` shaded patches (display tessellation: chord 0.5 mm, 20 degrees).
//   Wall: the paper's set-up: a 2400 x 1350 mm rear-projection wall seen from
//     1000 mm, the sketch in the pen's 500 x 500 x 300 mm working space in front of it.
//   Desk: the same counts crammed in front of a 400 x 300 mm monitor seen from
//     600 mm (the golden tests' screen): every stroke several pixels wide, the
//     scene covering most of the image; a fill-rate stress case.
enum class LoadLayout { Wall, Desk };
void build_load_scene(ecs::Registry& registry, int segments, int surfaces, LoadLayout layout = LoadLayout::Desk);
inline constexpr ScreenRect kWallScreen{2400.0, 1350.0, 0.0};
StereoViews wall_views();

// Runs the drawable sync once (as render.prepare does) into `store`.
std::uint64_t sync_scene(ecs::Registry& registry, const HudText& hud, DrawableSync& sync, GeometryStore& store);

}  // namespace spatial::render::test
