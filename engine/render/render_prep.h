#pragma once
// The renderer's frame-graph systems and the resources they share.
//
//   render.prepare (RenderPrep phase): brings SceneGeometry up to date with the
//     drawable components (re-tessellating only entities whose revision
//     changed, dropping those whose component went away), lays out the HUD on
//     the screen plane, and computes the eye views (RenderViews) from the
//     registered eye points and the screen (ViewSetup).
//   render.frame (Render phase, engine/render/render_system.h): draws
//     SceneGeometry in RenderViews with a SceneRenderer.
#include <cstdint>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "engine/ecs/registry.h"
#include "engine/frame/frame_graph.h"
#include "engine/input/tracker_frame.h"
#include "engine/render/drawables.h"
#include "engine/render/geometry_store.h"
#include "engine/render/stereo_projection.h"

namespace spatial::render {

// The physical screen and the clip range; set up from the calibration.
struct ViewSetup {
  static constexpr std::string_view kTypeName = "render.ViewSetup";
  ScreenRect screen;
  ClipRange clip;
};

// HUD lines (mode, tool, layer, colour, mirror, tracker state, frame time),
// written by the application each frame; drawn at the screen's top-left on
// the screen plane (zero parallax: the same for both eyes).
struct HudText {
  static constexpr std::string_view kTypeName = "render.HudText";
  std::vector<std::string> lines;
  glm::vec4 color{0.05f, 0.05f, 0.08f, 1.0f};
  float line_height_fraction = 1.0f / 32.0f;  // of the screen height
};

struct RenderViews {
  static constexpr std::string_view kTypeName = "render.RenderViews";
  StereoViews views;
  bool head_tracked = false;
};

// Everything drawn, in GPU-shaped pools (see GeometryStore).
struct SceneGeometry {
  static constexpr std::string_view kTypeName = "render.SceneGeometry";
  GeometryStore store;
  std::uint64_t rebuilt_last_frame = 0;  // owners re-tessellated by the last prepare
};

// Synchronises a GeometryStore with drawable components. Cost per frame: a
// lookup per drawable entity; geometry only for the changed ones.
class DrawableSync {
 public:
  template <class Lines, class Points, class Meshes, class Labels>
  std::uint64_t sync(GeometryStore& store, const Lines& lines, const Points& points, const Meshes& meshes,
                     const Labels& labels);
  // The HUD as one overlay label (part of the sync; revision from its text).
  void sync_hud(GeometryStore& store, const HudText& hud, const ScreenRect& screen);

 private:
  struct Seen {
    std::uint64_t revision = 0;
    std::uint64_t stamp = 0;
  };
  bool changed(OwnerKey key, std::uint64_t revision);
  void remove_unseen(GeometryStore& store);
  void put(GeometryStore& store, OwnerKey key, const LineDrawable& d);
  void put(GeometryStore& store, OwnerKey key, const PointsDrawable& d);
  void put(GeometryStore& store, OwnerKey key, const MeshDrawable& d);
  void put(GeometryStore& store, OwnerKey key, const LabelDrawable& d);

  std::unordered_map<OwnerKey, Seen, OwnerKeyHash> seen_;
  std::uint64_t stamp_ = 0;
  std::uint64_t rebuilt_ = 0;
  std::vector<MeshVertex> vertices_;
  std::vector<std::uint32_t> indices_;
  std::string hud_text_;
};

inline constexpr std::uint32_t kPartLine = 0, kPartPoints = 1, kPartMesh = 2, kPartLabel = 3;
inline constexpr std::uint64_t kHudOwner = ~std::uint64_t{0};

template <class Lines, class Points, class Meshes, class Labels>
std::uint64_t DrawableSync::sync(GeometryStore& store, const Lines& lines, const Points& points, const Meshes& meshes,
                                 const Labels& labels) {
  ++stamp_;
  rebuilt_ = 0;
  auto visit = [&](std::uint32_t part) {
    return [&, part](ecs::Entity e, const auto& d) {
      const OwnerKey key{e.raw(), part};
      // Hidden drawables count as changed to revision ~0 so showing them again rebuilds.
      const std::uint64_t revision = d.visible ? d.revision : ~std::uint64_t{0};
      if (!changed(key, revision)) return;
      ++rebuilt_;
      if (d.visible)
        put(store, key, d);
      else
        store.remove(key);
    };
  };
  lines.each(visit(kPartLine));
  points.each(visit(kPartPoints));
  meshes.each(visit(kPartMesh));
  labels.each(visit(kPartLabel));
  remove_unseen(store);
  return rebuilt_;
}

struct RenderPrepSystem {
  static constexpr std::string_view kName = "render.prepare";
  static constexpr frame::Phase kPhase = frame::Phase::RenderPrep;
  using Reads = frame::TypeList<LineDrawable, PointsDrawable, MeshDrawable, LabelDrawable, input::EyePoints, ViewSetup,
                                HudText>;
  using Writes = frame::TypeList<SceneGeometry, RenderViews>;
  void run(frame::Context<RenderPrepSystem>& ctx);

 private:
  DrawableSync sync_;
};

// The eye views for the eye points (the default viewing position when untracked).
RenderViews views_for(const input::EyePoints& eyes, const ViewSetup& setup);

// Adds render.prepare and the resources it needs (unless present).
void install_render_prep(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::render
