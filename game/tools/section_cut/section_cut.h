#pragma once
// section_cut: a section plane through the model, and where every surface
// and curve crosses it, drawn live (pen tool "section", key 6, the menu's
// SECTION icon).
//
// Placing the plane, with the section tool chosen:
// - A click puts the plane through the pen tip across one of the car's axes:
//   the first click across its length (normal +Y, the classic section), each
//   further click across the next axis: width (+X, the centre-line section),
//   height (+Z, a waterline), length again.
// - Pressing and dragging holds the plane on the pen: through its tip, its
//   normal the pen's own axis (local +X: at the desktop, toward the viewer).
//   With snapping on, a normal within kAxisSnapDeg of a car axis is laid on it.
// - A double-click keeps the section lines as NURBS curves (`compound` of
//   `curve.create`, one undo step, in the pencil's colour and width), so a
//   section can be worked on like any curve.
// - Esc takes the plane away (the descriptor's cancel hook).
// The plane and its lines stay while other tools are chosen, and follow every
// change of the model (each frame compares the drawn meshes' revisions).
//
// What is cut: the drawn (tessellated) meshes of surfaces and ribbons, so a
// section line is where the designer sees the surface cross the plane (within
// the tessellation's tolerance of the exact NURBS), and the drawn polylines of
// curves and strokes, which cross it at points (drawn as dots). Work is in
// the screen frame, where the drawables are; the plane is kept in document
// coordinates, so it stays on the model when the workspace moves.
#include <cstdint>
#include <glm/vec3.hpp>
#include <span>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "engine/frame/frame_graph.h"
#include "engine/input/pen_state.h"
#include "engine/render/drawables.h"
#include "game/document/document.h"
#include "game/workbench/workbench.h"

namespace spatial::tools::section_cut {

inline constexpr double kClickTravelMm = 4.0;  // screen mm: a press that moves less is a click
inline constexpr double kDoubleClickS = 0.45;
inline constexpr double kAxisSnapDeg = 20.0;
inline constexpr std::size_t kMaxSectionLines = 64;  // drawn; the rest are counted in SectionPlane::lines
inline constexpr std::size_t kKeptCurvePoints = 48;  // passage points of a kept section curve, at most

struct Outbox : workbench::CommandOutbox {
  static constexpr std::string_view kTypeName = "section_cut.Outbox";
};

// The plane (a resource), in document coordinates: n . p = n . point.
struct SectionPlane {
  static constexpr std::string_view kTypeName = "section_cut.Plane";
  bool active = false;
  glm::dvec3 point_mm{0.0};
  glm::dvec3 normal{0.0, 1.0, 0.0};  // unit
  int next_axis = 1;                 // the axis the next click lays the plane across (0 X, 1 Y, 2 Z)
  // What the plane cuts now (screen frame): the section lines, and where curves cross it.
  std::vector<std::vector<glm::vec3>> lines_mm;
  std::vector<glm::vec3> crossings_mm;
};

// Where a triangle mesh crosses the plane n . p = d: its section as
// polylines, chained across shared edges (closed loops end where they start).
std::vector<std::vector<glm::vec3>> section_of_mesh(std::span<const glm::vec3> positions,
                                                    std::span<const std::uint32_t> indices, const glm::dvec3& n,
                                                    double d);
// Where a polyline crosses it.
std::vector<glm::vec3> crossings_of_polyline(std::span<const glm::vec3> points, const glm::dvec3& n, double d);
// At most `count` points along a polyline, evenly spaced by arc length, its ends kept.
std::vector<glm::dvec3> resample(std::span<const glm::vec3> points, std::size_t count);
// The car axis (unit, sign kept) within `degrees` of `normal`, or `normal`.
glm::dvec3 snap_normal(const glm::dvec3& normal, double degrees);

// Drawables of the plane: its square, its section lines' pool, its crossing dots.
struct SectionPreview {
  static constexpr std::string_view kTypeName = "section_cut.Preview";
  bool visible = false;
  glm::vec3 centre_mm{0.0f}, u{0.0f}, v{0.0f};  // the square: centre +- u +- v (screen frame)
  std::vector<glm::vec3> crossings_mm;
};
struct SectionLine {
  static constexpr std::string_view kTypeName = "section_cut.Line";
  std::size_t index = 0;
  std::vector<glm::vec3> points_mm;  // empty: not drawn
};

struct SectionCutSystem {
  static constexpr std::string_view kName = "section_cut.cut";
  static constexpr frame::Phase kPhase = frame::Phase::Interaction;
  using Reads = frame::TypeList<input::PenState, workbench::Workbench, workbench::Workspace, document::Surface,
                                document::Ribbon, document::Curve, document::Stroke, render::MeshDrawable,
                                render::LineDrawable>;
  using Writes = frame::TypeList<SectionPlane, SectionPreview, SectionLine, Outbox>;
  void run(frame::Context<SectionCutSystem>& ctx);

 private:
  void cut(frame::Context<SectionCutSystem>& ctx, SectionPlane& plane);
  void keep(frame::Context<SectionCutSystem>& ctx, const SectionPlane& plane, double time_s);
  bool entities_made_ = false;
  bool was_down_ = false;
  glm::dvec3 press_screen_mm_{0.0};
  double travel_mm_ = 0.0;
  double last_click_s_ = -1e9;
  // What the last cut saw: the plane and every cut drawable's (entity, revision), hashed.
  std::uint64_t cut_signature_ = 0;
};

// Esc: takes the plane away; "section removed", or null when there was none.
const char* remove_section(frame::Resources& resources);

void install_section_cut(frame::FrameGraphBuilder& graph, frame::Resources& resources);

}  // namespace spatial::tools::section_cut
