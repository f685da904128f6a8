#include "game/tools/depth_cues/depth_cues.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>

#include "game/core/tool_registry.h"
#include "game/view/floor_grid.h"

namespace spatial::tools::depth_cues {

glm::dvec3 drop_to_floor(const workbench::CarPackage& car, const glm::dvec3& p) { return {p.x, p.y, car.ground_z_mm}; }

void DepthCuesSystem::run(frame::Context<DepthCuesSystem>& ctx) {
  if (!made_) {
    made_ = true;
    for (DepthCues::Part part : {DepthCues::Part::Grid, DepthCues::Part::Drop, DepthCues::Part::MirrorPlane}) {
      DepthCues c;
      c.part = part;
      ctx.emplace(ctx.create(), c);
    }
    return;
  }
  const input::PenState& pen = ctx.resource<const input::PenState>();
  const workbench::Workbench& bench = ctx.resource<const workbench::Workbench>();
  const workbench::Workspace& ws = ctx.resource<const workbench::Workspace>();
  const workbench::CarPackage car;
  const glm::vec3 up(glm::normalize(ws.to_screen * glm::dvec4(0.0, 0.0, 1.0, 0.0)));
  const bool grid_moved = grid_for_ != ws.to_screen;
  grid_for_ = ws.to_screen;
  ctx.view<DepthCues>().each([&](DepthCues& c) {
    c.floor_normal = up;
    switch (c.part) {
      case DepthCues::Part::Grid: {
        c.visible = bench.view.floor_grid;
        if (grid_moved || c.points_mm.empty()) {
          // Lines about 1 mm wide on the screen, whatever the workspace's scale.
          c.points_mm = view::floor_grid_drawable(car.floor_grid(), ws.to_screen).positions_mm;
        }
        break;
      }
      case DepthCues::Part::Drop: {
        c.visible = bench.view.pen_shadow && pen.tracked;
        const glm::dvec3 tip = ws.document_point(pen.position_mm);
        const glm::dvec3 foot = drop_to_floor(car, tip);
        const std::vector<glm::vec3> points = {glm::vec3(pen.position_mm), glm::vec3(ws.screen_point(foot))};
        // The shadow grows a little with height, like a soft light's.
        const float height = static_cast<float>(std::max(tip.z - car.ground_z_mm, 0.0) * ws.scale);
        const float shadow = static_cast<float>(8.0 + 0.04 * height);
        c.points_mm = points;
        c.shadow_mm = shadow;
        break;
      }
      case DepthCues::Part::MirrorPlane: {
        c.visible = bench.view.mirror_plane && bench.mirror;
        if (grid_moved || c.points_mm.empty()) {
          const double x = bench.mirror_plane.w / std::max(std::abs(bench.mirror_plane.x), 1e-9);
          const double z0 = car.ground_z_mm, z1 = car.ground_z_mm + 600.0;
          const double y0 = car.centre_y_mm - 900.0, y1 = car.centre_y_mm + 900.0;
          c.points_mm.clear();
          for (const glm::dvec3& p :
               {glm::dvec3(x, y0, z0), glm::dvec3(x, y1, z0), glm::dvec3(x, y1, z1), glm::dvec3(x, y0, z1)})
            c.points_mm.emplace_back(ws.screen_point(p));
        }
        break;
      }
    }
  });
}

namespace {

// What every cue's surface is: unlit, semi-transparent, shown while the cue is on.
render::MeshDrawable veil(std::vector<glm::vec3> positions, std::vector<std::uint32_t> indices, glm::vec4 colour,
                          bool visible) {
  render::MeshDrawable m;
  m.positions_mm = std::move(positions);
  m.indices = std::move(indices);
  m.color = colour;
  m.material = render::Material::Unlit;
  m.layer = render::DrawLayer::Transparent;
  m.visible = visible;
  return m;
}

void show_cues(workbench::PreviewContext& p) {
  p.view<DepthCues>().each([&](ecs::Entity e, const DepthCues& c) {
    switch (c.part) {
      case DepthCues::Part::Grid: {
        std::vector<std::uint32_t> quads;  // view::floor_grid_drawable's, already in the screen frame
        for (std::uint32_t q = 0; q + 3 < c.points_mm.size(); q += 4)
          quads.insert(quads.end(), {q, q + 1, q + 2, q, q + 2, q + 3});
        p.mesh(e, veil(c.points_mm, std::move(quads), view::kFloorGridColour, c.visible));
        break;
      }
      case DepthCues::Part::Drop: {
        if (c.points_mm.size() < 2) return;
        render::LineDrawable drop;
        const glm::vec3 tip = c.points_mm[0], foot = c.points_mm[1];
        drop.points_mm = {tip, foot};
        drop.width_mm = 0.8f;
        drop.flat = true;
        drop.color = {0.25f, 0.27f, 0.32f, 0.55f};
        drop.layer = render::DrawLayer::Transparent;
        drop.visible = c.visible;
        p.line(e, std::move(drop));
        // The shadow: a disc on the floor, darkest in the middle (a centre and two rings).
        std::vector<glm::vec3> disc;
        std::vector<std::uint32_t> fan;
        const glm::vec3 n = c.floor_normal;
        const glm::vec3 a = glm::normalize(std::abs(n.x) < 0.9f ? glm::cross(n, glm::vec3(1, 0, 0))
                                                                : glm::cross(n, glm::vec3(0, 1, 0)));
        const glm::vec3 b = glm::cross(n, a);
        const glm::vec3 centre = foot + n * 0.5f;  // just above the grid
        constexpr int kSides = 24;
        disc.push_back(centre);
        const float r = 0.5f * c.shadow_mm;
        for (int k = 0; k < kSides; ++k) {
          const float t = 6.2831853f * static_cast<float>(k) / kSides;
          disc.push_back(centre + r * (std::cos(t) * a + std::sin(t) * b));
        }
        for (std::uint32_t k = 0; k < kSides; ++k) fan.insert(fan.end(), {0u, 1u + k, 1u + (k + 1) % kSides});
        p.mesh(e, veil(std::move(disc), std::move(fan), {0.05f, 0.05f, 0.08f, 0.35f}, c.visible));
        break;
      }
      case DepthCues::Part::MirrorPlane: {
        std::vector<std::uint32_t> quad;
        if (c.points_mm.size() == 4) quad = {0, 1, 2, 0, 2, 3};
        p.mesh(e, veil(c.points_mm, std::move(quad), {0.3f, 0.55f, 0.95f, 0.05f}, c.visible));
        render::LineDrawable edge;
        edge.points_mm = c.points_mm;
        edge.closed = true;
        edge.width_mm = 0.6f;
        edge.flat = true;
        edge.color = {0.3f, 0.55f, 0.95f, 0.22f};
        edge.layer = render::DrawLayer::Transparent;
        edge.visible = c.visible;
        p.line(e, std::move(edge));
        break;
      }
    }
  });
}

}  // namespace

void install_depth_cues(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, input::PenState, workbench::Workspace>(resources);
  graph.add(DepthCuesSystem{});
}

}  // namespace spatial::tools::depth_cues

SPATIAL_REGISTER_TOOL("depth_cues", "Depth cues: the floor grid, the pen's drop line and shadow, the mirror plane",
                      spatial::tools::depth_cues::install_depth_cues)
SPATIAL_REGISTER_PREVIEW("depth_cues", spatial::tools::depth_cues::DepthCues, spatial::tools::depth_cues::show_cues)
