// circle_tool: a pen tool from a plugin. Press where the circle's centre
// goes and drag out to its radius; the release makes it a NURBS curve (in the
// plane facing the viewer, through the point released at), in the pencil's
// colour and width, mirrored when mirror drawing is on. Key 7, the menu's
// CIRCLE icon. Everything here is the tool API a tree tool uses too.
#include <cmath>
#include <glm/geometric.hpp>

#include "game/core/tool_registry.h"
#include "game/plugins/plugin_abi.h"
#include "game/workbench/pen_tools.h"
#include "game/workbench/workbench.h"

SPATIAL_PLUGIN("circle", "1.0")

namespace circle_tool {
using namespace spatial;

constexpr int kPoints = 24;  // passage points round the circle

struct Outbox : workbench::CommandOutbox {
  static constexpr std::string_view kTypeName = "circle_tool.Outbox";
};

// The circle being dragged out, shown while the button is held (screen frame).
struct CirclePreview {
  static constexpr std::string_view kTypeName = "circle_tool.Preview";
  std::vector<glm::vec3> points_mm;
  glm::vec4 colour{0.1f, 0.1f, 0.1f, 1.0f};
  float width_mm = 2.0f;
};

// A circle about `centre` through `rim`, in the plane facing +X (the screen's Y-Z), closed.
std::vector<glm::dvec3> circle(const glm::dvec3& centre, const glm::dvec3& rim) {
  const glm::dvec2 d(rim.y - centre.y, rim.z - centre.z);
  const double radius = glm::length(d);
  const double start = std::atan2(d.y, d.x);
  std::vector<glm::dvec3> points;
  for (int i = 0; i <= kPoints; ++i) {
    const double a = start + 2.0 * 3.14159265358979323846 * i / kPoints;
    points.push_back(centre + glm::dvec3(0.0, radius * std::cos(a), radius * std::sin(a)));
  }
  return points;
}

struct CircleSystem {
  static constexpr std::string_view kName = "circle_tool.drag";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState, workbench::Workbench, workbench::Workspace, workbench::LayerState>;
  using Writes = frame::TypeList<Outbox, CirclePreview>;

  void run(frame::Context<CircleSystem>& ctx) {
    if (!made_) {
      ctx.emplace(ctx.create(), CirclePreview{});
      made_ = true;
    }
    const auto& pen = ctx.resource<const input::PenState>();
    const auto& bench = ctx.resource<const workbench::Workbench>();
    const auto& ws = ctx.resource<const workbench::Workspace>();
    const bool down = workbench::drawing_with(bench, "circle", pen);
    if (down && !was_down_) {
      const std::string why = workbench::drawing_refusal(bench, ctx.resource<const workbench::LayerState>());
      refused_ = !why.empty();
      if (refused_) ctx.resource<Outbox>().notify(why);
      centre_ = pen.position_mm;
    }
    const bool dragging = down && !refused_ && glm::distance(pen.position_mm, centre_) > 1.0;
    if (!down && was_down_ && !refused_ && last_radius_ > 1.0) {
      document::CurveCreate curve;  // a typed command (game/document/drawing_commands.h)
      workbench::apply_style(bench, ws.scale, curve);
      for (const glm::dvec3& p : circle(centre_, rim_)) curve.points.push_back(ws.document_point(p));
      curve.degree = 3;
      ctx.resource<Outbox>().submit(curve, pen.sample_time_s, bench.mirror);
    }
    if (down) {
      rim_ = pen.position_mm;
      last_radius_ = dragging ? glm::length(glm::dvec2(rim_.y - centre_.y, rim_.z - centre_.z)) : 0.0;
    }
    was_down_ = down;
    ctx.view<CirclePreview>().each([&](CirclePreview& preview) {
      preview.points_mm.clear();
      if (dragging)
        for (const glm::dvec3& p : circle(centre_, rim_)) preview.points_mm.emplace_back(p);
      preview.colour = bench.colour;
      preview.width_mm = float(bench.width_mm);
    });
  }

 private:
  bool made_ = false, was_down_ = false, refused_ = false;
  glm::dvec3 centre_{0.0}, rim_{0.0};
  double last_radius_ = 0.0;
};

void show(workbench::PreviewContext& p) {
  p.view<CirclePreview>().each([&](ecs::Entity e, const CirclePreview& c) {
    render::LineDrawable line;
    line.points_mm = c.points_mm;
    line.color = c.colour;
    line.width_mm = c.width_mm;
    line.visible = c.points_mm.size() >= 2;
    p.line(e, std::move(line));
  });
}

void install(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  workbench::ensure_resources<workbench::Workbench, Outbox, input::PenState, workbench::Workspace,
                              workbench::LayerState>(resources);
  graph.add(CircleSystem{});
}

workbench::IconGlyph glyph() {
  workbench::IconGlyph g;
  std::vector<glm::vec2> ring;
  for (int i = 0; i <= 16; ++i) ring.emplace_back(0.8f * std::cos(i * 0.3927f), 0.8f * std::sin(i * 0.3927f));
  g.lines.push_back(std::move(ring));
  g.dots = {{0.0f, 0.0f}};
  return g;
}

}  // namespace circle_tool

SPATIAL_REGISTER_TOOL("circle_tool", "Rough Sketch: drag out a circle (a plugin)", circle_tool::install)
SPATIAL_REGISTER_OUTBOX("circle_tool", circle_tool::Outbox)
SPATIAL_REGISTER_PREVIEW("circle_tool", circle_tool::CirclePreview, circle_tool::show)
SPATIAL_REGISTER_PEN_TOOL({.id = "circle",
                           .label = "CIRCLE",
                           .summary = "drag out a circle from its centre (an example plugin)",
                           .mode = spatial::workbench::Mode::RoughSketch,
                           .role = spatial::workbench::PenRole::Draws,
                           .menu_order = 200,
                           .key = '7',
                           .glyph = circle_tool::glyph(),
                           .cancel = nullptr})
