#include "game/workbench/workbench.h"

#include <algorithm>
#include <cmath>
#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

namespace spatial::workbench {

const char* to_string(Mode mode) { return mode == Mode::RoughSketch ? "ROUGH SKETCH" : "CLEAN UP"; }
bool choose_tool(Workbench& bench, std::string_view id) {
  const PenToolDescriptor* tool = find_pen_tool(id);
  if (!tool) return false;
  bench.tool = std::string(tool->id);
  bench.mode = tool->mode;
  return true;
}

void Workspace::set(const glm::dmat4& m) {
  to_screen = m;
  to_document = glm::inverse(m);
  scale = std::cbrt(std::abs(glm::determinant(glm::dmat3(m))));
}

glm::dquat Workspace::document_rotation() const {
  return glm::normalize(glm::quat_cast(glm::dmat3(to_document) * scale));
}

nlohmann::json style_params(const Workbench& bench, double workspace_scale) {
  const double scale = workspace_scale > 0.0 ? workspace_scale : 1.0;
  nlohmann::json p = {{"colour", {bench.colour.r, bench.colour.g, bench.colour.b, bench.colour.a}},
                      {"width_mm", bench.width_mm / scale}};
  if (bench.layer != 0) p["layer"] = bench.layer;
  return p;
}

void apply_style(const Workbench& bench, double workspace_scale, document::NewObject& out) {
  const double scale = workspace_scale > 0.0 ? workspace_scale : 1.0;
  out.colour = document::param::Rgba{bench.colour.r, bench.colour.g, bench.colour.b, bench.colour.a};
  out.width_mm = bench.width_mm / scale;
  out.layer = bench.layer;
}

std::string drawing_refusal(const Workbench& bench, const LayerState& layers) {
  const document::ObjectId id = bench.layer != 0 ? bench.layer : layers.active;
  const LayerState::Entry* e = layers.find(id);
  if (!e) return {};
  if (e->locked) return "layer '" + e->name + "' is locked: unlock it to draw";
  if (!e->visible) return "layer '" + e->name + "' is hidden: show it to draw";
  return {};
}


template <class D>
void PreviewContext::put(ecs::Entity e, D d) {
  const D* existing = ctx_->try_get<const D>(e);
  if (existing) {
    d.revision = existing->revision;
    if (*existing == d) return;  // unchanged: nothing re-tessellated or re-uploaded
    d.revision = existing->revision + 1;
  } else {
    d.revision = 1;
  }
  ctx_->commands().emplace(e, std::move(d));
}
void PreviewContext::line(ecs::Entity e, render::LineDrawable d) { put(e, std::move(d)); }
void PreviewContext::points(ecs::Entity e, render::PointsDrawable d) { put(e, std::move(d)); }
void PreviewContext::mesh(ecs::Entity e, render::MeshDrawable d) { put(e, std::move(d)); }
void PreviewContext::label(ecs::Entity e, render::LabelDrawable d) { put(e, std::move(d)); }

SPATIAL_REGISTER_OUTBOX("workbench", CommandQueue)

void install_workbench(frame::FrameGraphBuilder& graph, frame::Resources& resources) {
  if (!resources.has<Workbench>()) resources.emplace<Workbench>();
  if (!resources.has<CommandQueue>()) resources.emplace<CommandQueue>();
  if (!resources.has<Workspace>()) resources.emplace<Workspace>();
  if (!resources.has<LayerState>()) resources.emplace<LayerState>();
  frame::SystemDesc desc;
  desc.name = "workbench.previews";
  desc.phase = frame::Phase::Modeling;
  std::vector<const PreviewInfo*> previews;
  for (const PreviewInfo& p : PreviewRegistry::entries()) {
    previews.push_back(&p);
    desc.reads.push_back(p.reads());
  }
  desc.writes.push_back(frame::access_entry<render::LineDrawable>());
  desc.writes.push_back(frame::access_entry<render::PointsDrawable>());
  desc.writes.push_back(frame::access_entry<render::MeshDrawable>());
  desc.writes.push_back(frame::access_entry<render::LabelDrawable>());
  desc.reads.push_back(frame::access_entry<const Workbench>());
  desc.reads.push_back(frame::access_entry<const LayerState>());
  desc.reads.push_back(frame::access_entry<const Workspace>());
  graph.add(std::move(desc), [previews](frame::SystemContext& ctx) {
    PreviewContext preview(ctx);
    for (const PreviewInfo* p : previews) p->show(preview);
  });
}

}  // namespace spatial::workbench
