#include "engine/render/render_prep.h"

#include <cmath>

namespace spatial::render {

bool DrawableSync::changed(OwnerKey key, std::uint64_t revision) {
  auto [it, inserted] = seen_.try_emplace(key, Seen{revision, stamp_});
  if (inserted) return true;
  it->second.stamp = stamp_;
  if (it->second.revision == revision) return false;
  it->second.revision = revision;
  return true;
}

void DrawableSync::remove_unseen(GeometryStore& store) {
  for (auto it = seen_.begin(); it != seen_.end();) {
    if (it->second.stamp != stamp_ && it->first.owner != kHudOwner) {
      store.remove(it->first);
      ++rebuilt_;
      it = seen_.erase(it);
    } else {
      ++it;
    }
  }
}

void DrawableSync::put(GeometryStore& store, OwnerKey key, const LineDrawable& d) {
  const auto segments = line_segments(d);
  store.set_segments(key, d.layer, segments);
}

void DrawableSync::put(GeometryStore& store, OwnerKey key, const PointsDrawable& d) {
  const auto discs = point_discs(d);
  store.set_segments(key, d.layer, discs);
}

void DrawableSync::put(GeometryStore& store, OwnerKey key, const MeshDrawable& d) {
  mesh_vertices(d, vertices_, indices_);
  store.set_mesh(key, d.layer, d.material, vertices_, indices_);
}

void DrawableSync::put(GeometryStore& store, OwnerKey key, const LabelDrawable& d) {
  label_mesh(d, vertices_, indices_);
  store.set_mesh(key, d.layer, Material::Unlit, vertices_, indices_);
}

void DrawableSync::sync_hud(GeometryStore& store, const HudText& hud, const ScreenRect& screen) {
  std::string text;
  for (const std::string& line : hud.lines) text += (text.empty() ? "" : "\n") + line;
  if (text == hud_text_ && (store.contains({kHudOwner, kPartLabel}) || text.empty())) return;
  hud_text_ = text;
  LabelDrawable label;
  label.text = text;
  label.height_mm = static_cast<float>(screen.height_mm * hud.line_height_fraction);
  const float margin = 0.6f * label.height_mm;
  // On the projection plane: no parallax, so it reads the same to both eyes.
  label.origin_mm = glm::vec3(static_cast<float>(screen.plane_offset_mm),
                              static_cast<float>(-0.5 * screen.width_mm) + margin,
                              static_cast<float>(0.5 * screen.height_mm) - margin);
  label.color = hud.color;
  label.layer = DrawLayer::Overlay;
  if (text.empty()) {
    store.remove({kHudOwner, kPartLabel});
    return;
  }
  put(store, {kHudOwner, kPartLabel}, label);
}

RenderViews views_for(const input::EyePoints& eyes, const ViewSetup& setup) {
  RenderViews out;
  glm::dvec3 left = eyes.left_mm, right = eyes.right_mm;
  const double plane = setup.screen.plane_offset_mm;
  const bool usable = eyes.tracked && left.x > plane + setup.clip.near_mm && right.x > plane + setup.clip.near_mm &&
                      std::isfinite(left.x + left.y + left.z + right.x + right.y + right.z);
  if (!usable) {
    left = glm::dvec3(kDefaultViewingDistanceMm, -0.5 * kDefaultInterpupillaryMm, 0.0);
    right = glm::dvec3(kDefaultViewingDistanceMm, 0.5 * kDefaultInterpupillaryMm, 0.0);
  }
  ScreenRect screen = setup.screen;
  screen.plane_offset_mm = plane;
  out.views = stereo_views(screen, left, right, setup.clip);
  out.head_tracked = usable;
  return out;
}

void RenderPrepSystem::run(frame::Context<RenderPrepSystem>& ctx) {
  SceneGeometry& geometry = ctx.resource<SceneGeometry>();
  const ViewSetup& setup = ctx.resource<const ViewSetup>();
  geometry.rebuilt_last_frame =
      sync_.sync(geometry.store, ctx.view<const LineDrawable>(), ctx.view<const PointsDrawable>(),
                 ctx.view<const MeshDrawable>(), ctx.view<const LabelDrawable>());
  sync_.sync_hud(geometry.store, ctx.resource<const HudText>(), setup.screen);
  ViewSetup effective = setup;
  effective.screen.plane_offset_mm = ctx.resource<const input::EyePoints>().screen_offset_mm + setup.screen.plane_offset_mm;
  ctx.resource<RenderViews>() = views_for(ctx.resource<const input::EyePoints>(), effective);
}

void install_render_prep(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  if (!resources.has<ViewSetup>()) resources.emplace<ViewSetup>();
  if (!resources.has<HudText>()) resources.emplace<HudText>();
  if (!resources.has<RenderViews>()) resources.emplace<RenderViews>();
  if (!resources.has<SceneGeometry>()) resources.emplace<SceneGeometry>();
  if (!resources.has<input::EyePoints>()) resources.emplace<input::EyePoints>();
  graph.add(RenderPrepSystem{});
}

}  // namespace spatial::render
