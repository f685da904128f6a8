#pragma once
// The workbench: what the tools share.
//
// - Workbench (resource): the designer's current choices: mode (Rough Sketch
//   or Clean Up), tool, pencil colour and width, layer, mirror, snapping.
// - Outboxes: tools never change the document while the frame runs (the
//   registry is locked, and every change must be undoable); each tool queues
//   document commands in its own outbox resource (a CommandOutbox, registered
//   with SPATIAL_REGISTER_OUTBOX, so no two tools write one resource), and
//   Session::apply() executes them after the frame, outbox by outbox in name
//   order, each command one undo step (or merged by merge_key). CommandQueue
//   is the application's own outbox (menu, 3D mouse buttons, scripts).
// - Session (session.h, the application's, never a tool's): the document on
//   the frame's registry, its Editor, the drawables of the objects each
//   command changed, and the outboxes applied between frames.
// - Previews: a tool shows what it is doing (the line being drawn, the eraser)
//   through its own component type and a registered adapter that turns it into
//   drawables; one system (workbench.previews, modeling phase) runs every
//   adapter, so tools never contend for writing render::LineDrawable.
//
//   SPATIAL_REGISTER_PREVIEW("line_sketch", LiveStroke, show_live_stroke);
//   void show_live_stroke(PreviewContext& p) {
//     p.view<LiveStroke>().each([&](ecs::Entity e, const LiveStroke& s) { p.line(e, ...); });
//   }
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/static_registry.h"
#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "engine/render/drawables.h"
#include "game/document/document.h"
#include "game/document/drawing_commands.h"
#include "game/workbench/car_package.h"
#include "game/workbench/pen_tools.h"

namespace spatial::workbench {

// The chosen pen tool: a PenToolDescriptor's id (pen_tools.h).
using ToolId = std::string;

struct Workbench {
  static constexpr std::string_view kTypeName = "workbench.Workbench";
  Mode mode = Mode::RoughSketch;
  ToolId tool = "line";
  glm::vec4 colour{0.1f, 0.1f, 0.1f, 1.0f};
  double width_mm = 2.0;
  document::ObjectId layer = 0;  // 0: the document's active layer
  bool mirror = false;
  glm::dvec4 mirror_plane = CarPackage{}.centre_plane();  // n.x = d: the car's centre plane
  bool left_handed = false;  // the pen in the left hand: command switching swaps the shoulders
  bool snapping = false;
  double snap_mm = 10.0;  // how near a guide a point must be to snap onto it
  double eraser_radius_mm = 8.0;
  double pick_radius_mm = 12.0;  // Clean Up: how near the pen must be to click an object
  double point_grab_mm = 6.0;    // ... and to grab a passage or control point
  // How a press finds what it points at (workbench/picking.h, menu.h). At the
  // wall the pen tip's 3D distance (Proximity, as the paper has it); at the
  // desktop the ray from the eye through the pen tip (ViewRay: what is under
  // the cursor, at any pen depth), an object hit within `pixels` of the cursor
  // on a screen of `screen_mm_per_pixel` (view_ray_tolerance), menu icons where
  // the ray passes through their square.
  struct Picking {
    enum class Mode : std::uint8_t { Proximity, ViewRay };
    Mode mode = Mode::Proximity;
    double pixels = 5.0;
    double screen_mm_per_pixel = 0.5;
  } picking;
  // The current press was taken by command switching (a shoulder click, a
  // Clean Up click): drawing tools ignore it until the button is released.
  bool pen_consumed = false;
  double fit_tolerance_mm = 0.5;
  // Surface Sketch: the ribbon's width from the pen's speed v (mm/s):
  // min + v * per_speed, at most max, smoothed over about 0.15 s
  // (tools/ribbon_sketch/ribbon_sketch.h).
  double ribbon_min_width_mm = 6.0;
  double ribbon_width_per_speed_s = 0.08;
  double ribbon_max_width_mm = 80.0;
  // What the view shows besides the design (the menu's view icons, keys).
  struct ViewCues {
    bool floor_grid = true;       // a grid on the car's ground plane
    bool pen_shadow = true;       // a drop line and a shadow on the floor under the pen tip
    bool mirror_plane = true;     // the mirror plane, faintly, while mirror drawing is on
    bool zebra = false;           // surfaces with reflection lines instead of the studio
    double zebra_stripes = 14.0;  // stripes over the half circle of reflected elevations
    friend bool operator==(const ViewCues&, const ViewCues&) = default;
  } view;
  // A view change only the application can make (it knows the screen and the
  // head): set by the menu's icons and the 3D mouse's buttons, done and reset
  // to None by the application after the frame.
  enum class ViewRequest : std::uint8_t { None, FrameAll, ResetView };
  ViewRequest view_request = ViewRequest::None;
};

// The workspace transform (document -> screen frame), mirrored from the
// document's settings by the Session and changed by the workspace tool (3D
// mouse). Tools store what they draw in document coordinates: every pen
// position goes through to_document.
struct Workspace {
  static constexpr std::string_view kTypeName = "workbench.Workspace";
  glm::dmat4 to_screen{1.0};
  glm::dmat4 to_document{1.0};
  double scale = 1.0;  // screen mm per document mm
  [[nodiscard]] glm::dvec3 document_point(const glm::dvec3& screen) const {
    return glm::dvec3(to_document * glm::dvec4(screen, 1.0));
  }
  [[nodiscard]] glm::dvec3 document_vector(const glm::dvec3& screen) const {
    return glm::dvec3(to_document * glm::dvec4(screen, 0.0));
  }
  [[nodiscard]] glm::dvec3 screen_point(const glm::dvec3& doc) const {
    return glm::dvec3(to_screen * glm::dvec4(doc, 1.0));
  }
  // The rotation part of to_document (for pen orientations).
  [[nodiscard]] glm::dquat document_rotation() const;
  void set(const glm::dmat4& m);
};

// What the workspace turns and scales about: the selected object, or 0 for
// the whole design. Written in the modeling phase by the select tool, read by
// the workspace tool when a movement starts (the next frame's interaction).
struct NavigationFocus {
  static constexpr std::string_view kTypeName = "workbench.NavigationFocus";
  document::ObjectId object = 0;
};

// The document's layers as the menu needs them, mirrored by the Session.
struct LayerState {
  static constexpr std::string_view kTypeName = "workbench.LayerState";
  struct Entry {
    document::ObjectId id = 0;
    std::string name;
    bool visible = true, locked = false;
  };
  std::vector<Entry> layers;  // in id order
  document::ObjectId active = 0;
  [[nodiscard]] const Entry* find(document::ObjectId id) const {
    for (const Entry& e : layers)
      if (e.id == id) return &e;
    return nullptr;
  }
  // Whether the designer sees what is on a layer (picking), and may also change it (the eraser).
  [[nodiscard]] bool shows(document::ObjectId id) const {
    const Entry* e = find(id);
    return !e || e->visible;
  }
  [[nodiscard]] bool editable(document::ObjectId id) const {
    const Entry* e = find(id);
    return !e || (e->visible && !e->locked);
  }
};

// Why the pen may not draw on the layer new objects go to (the workbench's
// layer, or the document's active one), or empty: a locked layer refuses
// changes, and a hidden one would make objects the designer cannot see. The
// drawing tools refuse to start a stroke there and say this on the HUD; the
// document's commands refuse only locked layers (a script may fill a hidden
// layer). docs/ARCHITECTURE.md, "Layers".
std::string drawing_refusal(const Workbench& bench, const LayerState& layers);

// The pen draws with `tool`: that tool chosen (in Rough Sketch), the primary
// button held on a tracked pen, and the press not taken by the menu or a
// command (pen_tools.h: who gets a press).
[[nodiscard]] inline bool drawing_with(const Workbench& bench, std::string_view tool, const input::PenState& pen) {
  return bench.mode == Mode::RoughSketch && bench.tool == tool && pen.tracked && pen.pressed(input::kPenPrimary) &&
         !bench.pen_consumed;
}
// Whether `tool` is the chosen one, in the mode the workbench is in.
[[nodiscard]] inline bool tool_chosen(const Workbench& bench, std::string_view tool, Mode mode = Mode::RoughSketch) {
  return bench.mode == mode && bench.tool == tool;
}
// Chooses a pen tool: the workbench's tool and its mode. False (nothing
// changed) for an id no tool registered.
bool choose_tool(Workbench& bench, std::string_view id);

struct CommandRequest {
  std::string command;
  nlohmann::json params = nlohmann::json::object();
  std::string merge_key;
  double time_s = 0.0;
  // Mirror drawing: every object the command creates gets a linked mirror
  // twin (object.mirror about Workbench::mirror_plane) in the same undo step
  // (Editor::execute's mirror_plane).
  bool mirror = false;
};

struct CommandOutbox {
  std::vector<CommandRequest> requests;
  // What the designer should be told (on the HUD for a few seconds, and in the
  // log): a refusal the tool made itself, a gesture that fell back to a move.
  // Session::apply() collects them into Applied::notices.
  std::vector<std::string> notices;
  void push(std::string command, nlohmann::json params, std::string merge_key = {}, double time_s = 0.0,
            bool mirror = false) {
    requests.push_back({std::move(command), std::move(params), std::move(merge_key), time_s, mirror});
  }
  void notify(std::string text) { notices.push_back(std::move(text)); }
  // A typed command (a parameter struct naming its command in kCommand:
  // game/document/drawing_commands.h), encoded as its command decodes it.
  template <class P>
  void submit(const P& params, double time_s = 0.0, bool mirror = false, std::string merge_key = {}) {
    push(std::string(P::kCommand), document::param::encode_params(params), std::move(merge_key), time_s, mirror);
  }
};

// One step of a `compound` (several commands as one undo step), typed.
template <class P>
nlohmann::json command_step(const P& params) {
  return {{"command", std::string(P::kCommand)}, {"params", document::param::encode_params(params)}};
}

struct CommandQueue : CommandOutbox {
  static constexpr std::string_view kTypeName = "workbench.CommandQueue";
};

struct OutboxInfo {
  std::string_view name;
  CommandOutbox* (*find)(frame::Resources& resources);
};
using OutboxRegistry = core::StaticRegistry<OutboxInfo>;

// Emplaces each resource type the world does not have yet (tools' install functions).
template <class... T>
void ensure_resources(frame::Resources& resources) {
  ((resources.has<T>() ? void() : void(resources.emplace<T>())), ...);
}

// The style fields of a drawing command from the workbench's choices.
// Widths: the designer chooses the width as drawn (what WIDTH 2 MM looks like
// now, at the workspace's scale); the document stores it in document mm
// (width / scale) and the view draws stored x scale, so a line keeps its
// thickness on the model when the workspace is scaled (docs/ARCHITECTURE.md).
nlohmann::json style_params(const Workbench& bench, double workspace_scale = 1.0);
// The same into a typed command's fields (colour, width_mm, layer).
void apply_style(const Workbench& bench, double workspace_scale, document::NewObject& out);

// --- previews -----------------------------------------------------------------

class PreviewContext {
 public:
  explicit PreviewContext(frame::SystemContext& ctx) : ctx_(&ctx) {}
  template <class T>
  ecs::View<const T> view() {
    return ctx_->view<const T>();
  }
  void line(ecs::Entity e, render::LineDrawable d);
  void points(ecs::Entity e, render::PointsDrawable d);
  void mesh(ecs::Entity e, render::MeshDrawable d);
  void label(ecs::Entity e, render::LabelDrawable d);
  // The workbench's current choices (for highlights).
  const Workbench& workbench() { return ctx_->resource<const Workbench>(); }
  const LayerState& layers() { return ctx_->resource<const LayerState>(); }
  const Workspace& workspace() { return ctx_->resource<const Workspace>(); }

 private:
  template <class D>
  void put(ecs::Entity e, D d);
  frame::SystemContext* ctx_;
};

struct PreviewInfo {
  std::string_view name;
  frame::AccessEntry (*reads)();
  void (*show)(PreviewContext& preview);
};
using PreviewRegistry = core::StaticRegistry<PreviewInfo>;

// Adds workbench.previews (and the workbench resources, unless present).
void install_workbench(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::workbench

#define SPATIAL_REGISTER_OUTBOX(name, Type)                                                                            \
  namespace {                                                                                                          \
  [[maybe_unused]] const bool SPATIAL_PREVIEW_CONCAT(spatial_outbox_registered_, __LINE__) =                           \
      ::spatial::workbench::OutboxRegistry::add(                                                                       \
          {name,                                                                                                       \
           [](::spatial::frame::Resources& r) -> ::spatial::workbench::CommandOutbox* { return r.try_get<Type>(); }}); \
  }

#define SPATIAL_PREVIEW_CONCAT_INNER(a, b) a##b
#define SPATIAL_PREVIEW_CONCAT(a, b) SPATIAL_PREVIEW_CONCAT_INNER(a, b)
#define SPATIAL_REGISTER_PREVIEW(name, Type, show_fn)                                                                \
  namespace {                                                                                                        \
  [[maybe_unused]] const bool SPATIAL_PREVIEW_CONCAT(spatial_preview_registered_, __LINE__) =                        \
      ::spatial::workbench::PreviewRegistry::add({name, [] { return ::spatial::frame::access_entry<const Type>(); }, \
                                                  show_fn});                                                         \
  }
