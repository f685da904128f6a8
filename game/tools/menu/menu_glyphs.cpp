#include "game/tools/menu/menu_glyphs.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <glm/geometric.hpp>
#include <string>
#include <string_view>

#include "engine/core/assert.h"

namespace spatial::tools::menu {

bool Glyph::empty() const {
  if (!stroke.points_mm.empty()) return false;
  return std::all_of(dots.begin(), dots.end(), [](const render::PointsDrawable& d) { return d.points_mm.empty(); });
}

namespace {

using glm::vec2;
using Curve = std::vector<vec2>;  // a polyline in glyph coordinates

// Sizes, as fractions of the icon's size.
constexpr float kLine = 0.065f;      // a glyph's stroke
constexpr float kThinLine = 0.045f;  // ... where it has many lines
constexpr float kPoint = 0.11f;      // points (control points, the pen's tip)
constexpr float kDot = 0.045f;       // the dots of a dotted line
// How far apart the dots of a line are, in diameters.
constexpr float kSolid = 0.4f;   // overlapping: reads as a line
constexpr float kDotted = 2.0f;  // a dotted line
constexpr float kPi = 3.14159265f;

// --- curves -------------------------------------------------------------------

vec2 bezier_point(vec2 a, vec2 b, vec2 c, vec2 d, float t) {
  const float s = 1.0f - t;
  return s * s * s * a + 3.0f * s * s * t * b + 3.0f * s * t * t * c + t * t * t * d;
}

Curve bezier(vec2 a, vec2 b, vec2 c, vec2 d, int n = 16) {
  Curve out;
  for (int i = 0; i <= n; ++i) out.push_back(bezier_point(a, b, c, d, static_cast<float>(i) / static_cast<float>(n)));
  return out;
}

// An ellipse about `centre`, its u radius turned by `tilt_deg`, closed, from and back to the angle `start_deg`.
Curve ellipse(vec2 centre, vec2 radii, float tilt_deg = 0.0f, float start_deg = 0.0f, int n = 32) {
  const float tilt = tilt_deg * kPi / 180.0f, start = start_deg * kPi / 180.0f;
  const vec2 x(std::cos(tilt), std::sin(tilt)), y(-x.y, x.x);
  Curve out;
  for (int i = 0; i <= n; ++i) {
    const float a = start + 2.0f * kPi * static_cast<float>(i) / static_cast<float>(n);
    out.push_back(centre + radii.x * std::cos(a) * x + radii.y * std::sin(a) * y);
  }
  out.back() = out.front();
  return out;
}

// An arc of a circle from `from_deg` to `to_deg` (counter-clockwise when to > from).
Curve arc(vec2 centre, float radius, float from_deg, float to_deg, int n = 12) {
  Curve out;
  for (int i = 0; i <= n; ++i) {
    const float a = (from_deg + (to_deg - from_deg) * static_cast<float>(i) / static_cast<float>(n)) * kPi / 180.0f;
    out.push_back(centre + radius * vec2(std::cos(a), std::sin(a)));
  }
  return out;
}

Curve mirrored(Curve c) {  // about the box's vertical axis
  for (vec2& p : c) p.x = -p.x;
  return c;
}

Curve shifted(Curve c, vec2 by) {
  for (vec2& p : c) p += by;
  return c;
}

Curve closed(Curve c) {
  c.push_back(c.front());
  return c;
}

// --- Sketch: a glyph's lines and dots in glyph coordinates ----------------------

class Sketch {
 public:
  explicit Sketch(const GlyphBox& box) : box_(box) {}

  // A line of the stroke. Lines are joined where they meet at their ends
  // (never in their middles: split a line where another begins).
  Sketch& line(Curve c) {
    SPATIAL_ASSERT(!c.empty(), "a menu glyph's line has no points");
    lines_.push_back(std::move(c));
    return *this;
  }
  // Dots at the points.
  Sketch& dots(const Curve& at, float diameter, glm::vec4 colour) {
    DotSet& set = dot_set(diameter, colour);
    set.at.insert(set.at.end(), at.begin(), at.end());
    return *this;
  }
  // Dots along a polyline, `pitch` diameters apart, both ends included.
  Sketch& dotted(const Curve& c, float diameter, float pitch, glm::vec4 colour) {
    const float step = pitch * diameter * box_.icon_mm / box_.half_mm;  // in glyph units
    float length = 0.0f;
    for (std::size_t k = 1; k < c.size(); ++k) length += glm::distance(c[k - 1], c[k]);
    const int n = std::max(1, static_cast<int>(std::lround(length / step)));
    Curve at;
    std::size_t k = 0;
    float before = 0.0f;  // the length up to c[k]
    for (int i = 0; i <= n; ++i) {
      const float s = length * static_cast<float>(i) / static_cast<float>(n);
      while (k + 2 < c.size() && before + glm::distance(c[k], c[k + 1]) < s) {
        before += glm::distance(c[k], c[k + 1]);
        ++k;
      }
      const float span = k + 1 < c.size() ? glm::distance(c[k], c[k + 1]) : 0.0f;
      at.push_back(span > 0.0f ? glm::mix(c[k], c[k + 1], std::clamp((s - before) / span, 0.0f, 1.0f)) : c[k]);
    }
    return dots(at, diameter, colour);
  }

  // The glyph: the lines as one polyline of `width`, and the dots.
  [[nodiscard]] Glyph done(float width, glm::vec4 colour = kPalette.ink) const {
    Glyph g;
    for (const vec2& p : walk()) g.stroke.points_mm.push_back(box_.at(p));
    g.stroke.width_mm = width * box_.icon_mm;
    g.stroke.color = colour;
    g.stroke.flat = true;
    g.stroke.layer = render::DrawLayer::Overlay;
    for (const DotSet& set : dots_) {
      render::PointsDrawable d;
      for (const vec2& p : set.at) d.points_mm.push_back(box_.at(p));
      d.diameter_mm = set.diameter * box_.icon_mm;
      d.color = set.colour;
      d.layer = render::DrawLayer::Overlay;
      g.dots.push_back(std::move(d));
    }
    return g;
  }

 private:
  struct DotSet {
    float diameter;
    glm::vec4 colour;
    Curve at;
  };
  DotSet& dot_set(float diameter, glm::vec4 colour) {
    for (DotSet& s : dots_)
      if (s.diameter == diameter && s.colour == colour) return s;
    dots_.push_back({diameter, colour, {}});
    return dots_.back();
  }

  // The lines as one polyline: a walk from the first line's start that goes
  // along every line, and back along it where it must return to reach the
  // next one (depth first over the lines, their ends the junctions); what it
  // goes over twice is drawn twice, in the same place.
  [[nodiscard]] Curve walk() const {
    if (lines_.empty()) return {};
    std::vector<vec2> junctions;
    auto junction = [&](vec2 p) {
      for (std::size_t i = 0; i < junctions.size(); ++i)
        if (glm::distance(junctions[i], p) < 1e-4f) return i;
      junctions.push_back(p);
      return junctions.size() - 1;
    };
    struct Edge {
      std::size_t a, b;
      const Curve* points;
      bool walked = false;
    };
    std::vector<Edge> edges;
    for (const Curve& c : lines_) edges.push_back({junction(c.front()), junction(c.back()), &c});
    std::vector<std::vector<std::size_t>> at(junctions.size());
    for (std::size_t i = 0; i < edges.size(); ++i) {
      at[edges[i].a].push_back(i);
      if (edges[i].b != edges[i].a) at[edges[i].b].push_back(i);
    }
    std::vector<bool> reached(junctions.size(), false);
    Curve out{junctions[edges[0].a]};
    std::vector<bool> fresh{true};  // whether the walk's step to out[i] draws something new
    auto along = [&](const Curve& c, bool forward, bool is_fresh) {
      for (std::size_t k = 1; k < c.size(); ++k) {
        const vec2 p = forward ? c[k] : c[c.size() - 1 - k];
        if (p == out.back()) continue;  // no segments of no length
        out.push_back(p);
        fresh.push_back(is_fresh);
      }
    };
    std::function<void(std::size_t)> visit = [&](std::size_t j) {
      reached[j] = true;
      for (std::size_t i : at[j]) {
        Edge& e = edges[i];
        if (e.walked) continue;
        e.walked = true;
        const bool forward = e.a == j;
        const std::size_t next = forward ? e.b : e.a;
        along(*e.points, forward, true);
        if (next == j) continue;  // a closed line ends where it began
        if (!reached[next]) visit(next);
        along(*e.points, !forward, false);  // back to j
      }
    };
    visit(edges[0].a);
    for (const Edge& e : edges) SPATIAL_ASSERT(e.walked, "a menu glyph's lines do not all meet at their ends");
    while (out.size() > 1 && !fresh.back()) {  // the way back from the last line draws nothing
      out.pop_back();
      fresh.pop_back();
    }
    return out;
  }

  const GlyphBox& box_;
  std::vector<Curve> lines_;
  std::vector<DotSet> dots_;
};

// A layer: a slab seen from above, its top face a rhombus about `top`
// (half width w, half depth h), `thick` deep. Returns its top face's front corner.
vec2 slab(Sketch& s, vec2 top, float w, float h, float thick) {
  const vec2 l = top - vec2(w, 0.0f), f = top - vec2(0.0f, h), r = top + vec2(w, 0.0f), b = top + vec2(0.0f, h);
  const vec2 down(0.0f, -thick);
  s.line({l, f}).line({f, r}).line({r, b}).line({b, l});          // the top face
  s.line({l, l + down}).line({f, f + down}).line({r, r + down});  // the edges down
  s.line({l + down, f + down}).line({f + down, r + down});        // the front of the bottom face
  return f;
}

// An arrow as a solid row of dots, its head at `to`.
void arrow(Sketch& s, vec2 from, vec2 to, float head, glm::vec4 colour) {
  const vec2 back = glm::normalize(from - to) * head, side(-back.y, back.x);
  s.dotted({from, to}, 0.07f, kSolid, colour);
  s.dotted({to, to + back + 0.6f * side}, 0.07f, kSolid, colour);
  s.dotted({to, to + back - 0.6f * side}, 0.07f, kSolid, colour);
}

// A disc seen as a reflecting ball: its outline and `stripes` curved bands across it.
Glyph striped_ball(const GlyphBox& box, int stripes, float width) {
  Sketch s(box);
  const float r = 0.9f;
  std::vector<float> angles;  // where the stripes meet the outline, counter-clockwise from the right
  for (int i = 0; i < stripes; ++i) {
    const float v = r * (2.0f * static_cast<float>(i + 1) / static_cast<float>(stripes + 1) - 1.0f);
    const float a = std::asin(v / r) * 180.0f / kPi;
    angles.push_back(a);
    angles.push_back(180.0f - a);
  }
  std::sort(angles.begin(), angles.end());
  for (std::size_t i = 0; i < angles.size(); ++i) {  // the outline, in arcs from stripe end to stripe end
    const float from = angles[i], to = i + 1 < angles.size() ? angles[i + 1] : angles[0] + 360.0f;
    Curve a = arc(vec2(0.0f), r, from, to, std::max(2, static_cast<int>((to - from) / 10.0f)));
    s.line(std::move(a));
  }
  for (std::size_t i = 0; i < angles.size(); ++i) {  // each stripe joins the ends at the same height
    const float a = angles[i];
    if (a > 90.0f) continue;
    const float a_rad = a * kPi / 180.0f, b_rad = (180.0f - a) * kPi / 180.0f;
    const vec2 right = r * vec2(std::cos(a_rad), std::sin(a_rad)), left = r * vec2(std::cos(b_rad), std::sin(b_rad));
    const vec2 sag(0.0f, -0.22f * std::sqrt(std::max(0.0f, 1.0f - right.y * right.y / (r * r))));
    s.line(bezier(left, left + vec2(0.4f, 0.0f) + sag, right - vec2(0.4f, 0.0f) + sag, right));
  }
  return s.done(width);  // arcs and stripes end at points made from the same angles: they meet
}

// --- the glyphs -----------------------------------------------------------------

// Tools.

Glyph line_tool(const workbench::MenuIcon&, const GlyphBox& box) {  // a curved stroke, the pen at its end
  Sketch s(box);
  s.line(bezier({-0.95f, -0.55f}, {-0.35f, 1.25f}, {0.35f, -1.25f}, {0.95f, 0.55f}));
  s.dots({{0.95f, 0.55f}}, kPoint, kPalette.accent);
  return s.done(kLine);
}

Glyph ribbon_tool(const workbench::MenuIcon&, const GlyphBox& box) {  // a band
  Sketch s(box);
  s.line(bezier({-0.9f, -0.35f}, {-0.35f, 0.55f}, {0.35f, -0.55f}, {0.9f, 0.35f}));
  return s.done(0.2f);
}

Glyph eraser_tool(const workbench::MenuIcon&, const GlyphBox& box) {  // a block and what it rubbed off
  Sketch s(box);
  s.line({{-0.3f, 0.0f}, {0.3f, 0.38f}});
  s.dots({{-0.6f, -0.65f}, {-0.25f, -0.8f}, {0.15f, -0.68f}, {0.5f, -0.82f}}, 0.06f, kPalette.muted);
  return s.done(0.26f);
}

Glyph select_tool(const workbench::MenuIcon&, const GlyphBox& box) {  // a curve, its control polygon and points
  Sketch s(box);
  const vec2 p0(-0.95f, -0.55f), p1(-0.45f, 0.8f), p2(0.45f, 0.8f), p3(0.95f, -0.55f);
  s.line(bezier(p0, p1, p2, p3));
  s.dotted({p0, p1, p2, p3}, kDot, kDotted, kPalette.muted);
  s.dots({p0, p1, p2, p3}, kPoint, kPalette.accent);
  return s.done(kLine);
}

// Style.

Glyph colour_swatch(const workbench::MenuIcon& icon, const GlyphBox& box) {  // a disc of the colour, ringed
  glm::vec4 colour = icon.colour;
  const auto& v = icon.value;
  if (v.is_array() && v.size() == 4 && std::all_of(v.begin(), v.end(), [](const auto& x) { return x.is_number(); }))
    colour = {v[0].get<float>(), v[1].get<float>(), v[2].get<float>(), v[3].get<float>()};
  Sketch s(box);
  constexpr float kDisc = 0.56f, kRing = 0.035f;
  s.line({{0.0f, 0.0f}});  // one point: a disc as wide as the line
  const float ring = (0.5f * kDisc + 0.02f + 0.5f * kRing) * box.icon_mm / box.half_mm;
  s.dotted(ellipse({0.0f, 0.0f}, {ring, ring}, 0.0f, 0.0f, 48), kRing, 0.5f, kPalette.muted);  // dark colours show too
  return s.done(kDisc, colour);
}

Glyph width_stroke(const workbench::MenuIcon& icon, const GlyphBox& box) {  // a line as wide as the icon's width
  const double mm = icon.value.is_number() && icon.value.get<double>() > 0.0 ? icon.value.get<double>() : 1.0;
  // Doubling the width adds the same amount: 1, 2, 4, 8 mm read apart at any icon size.
  const float width = std::clamp(0.06f * (1.0f + static_cast<float>(std::log2(mm))), 0.03f, 0.26f);
  const float end = 1.25f - 0.5f * width * box.icon_mm / box.half_mm;  // the round ends inside the box
  Sketch s(box);
  s.line({{-end, 0.0f}, {end, 0.0f}});
  return s.done(width);
}

// Layers.

Glyph new_layer(const workbench::MenuIcon&, const GlyphBox& box) {  // a layer and a plus
  Sketch s(box);
  slab(s, {-0.25f, 0.05f}, 0.75f, 0.35f, 0.3f);
  s.dotted({{0.52f, 0.6f}, {1.08f, 0.6f}}, 0.075f, kSolid, kPalette.accent);
  s.dotted({{0.8f, 0.32f}, {0.8f, 0.88f}}, 0.075f, kSolid, kPalette.accent);
  return s.done(kLine);
}

Glyph next_layer(const workbench::MenuIcon&, const GlyphBox& box) {  // a layer and an arrow to the next
  Sketch s(box);
  slab(s, {-0.3f, 0.05f}, 0.7f, 0.35f, 0.3f);
  arrow(s, {0.5f, 0.62f}, {1.12f, 0.62f}, 0.22f, kPalette.accent);
  return s.done(kLine);
}

Glyph hide_layer(const workbench::MenuIcon&, const GlyphBox& box) {  // an eye, struck through
  Sketch s(box);
  const vec2 l(-0.95f, 0.0f), r(0.95f, 0.0f);
  s.line(bezier(l, {-0.4f, 0.75f}, {0.4f, 0.75f}, r)).line(bezier(r, {0.4f, -0.75f}, {-0.4f, -0.75f}, l));
  s.dots({{0.0f, 0.0f}}, 0.2f, kPalette.ink);
  s.dotted({{-0.72f, -0.8f}, {0.72f, 0.8f}}, 0.06f, kSolid, kPalette.accent);
  return s.done(kLine);
}

Glyph lock_layer(const workbench::MenuIcon&, const GlyphBox& box) {  // a padlock
  Sketch s(box);
  const vec2 a(-0.38f, 0.05f), b(0.38f, 0.05f);
  Curve shackle{a, {-0.38f, 0.4f}};
  for (const vec2& p : arc({0.0f, 0.4f}, 0.38f, 180.0f, 0.0f)) shackle.push_back(p);
  shackle.push_back(b);
  s.line(std::move(shackle));
  s.line({a, {-0.62f, 0.05f}, {-0.62f, -0.85f}, {0.62f, -0.85f}, {0.62f, 0.05f}, b}).line({a, b});
  s.dots({{0.0f, -0.3f}}, 0.1f, kPalette.accent);
  s.dotted({{0.0f, -0.3f}, {0.0f, -0.58f}}, 0.05f, kSolid, kPalette.accent);
  return s.done(kLine);
}

Glyph to_layer(const workbench::MenuIcon&, const GlyphBox& box) {  // an arrow down onto a layer
  Sketch s(box);
  const vec2 front = slab(s, {0.0f, -0.2f}, 0.85f, 0.3f, 0.25f);
  arrow(s, {0.0f, 0.85f}, front + vec2(0.0f, 0.35f), 0.25f, kPalette.accent);
  return s.done(kLine);
}

// Mirror, snapping, guides, scale.

Glyph mirror(const workbench::MenuIcon&, const GlyphBox& box) {  // two symmetric strokes about a dashed axis
  Sketch s(box);
  const Curve left = bezier({0.0f, 0.3f}, {-0.25f, 0.95f}, {-0.6f, -0.7f}, {-1.0f, 0.1f});
  s.line(left).line(mirrored(left));
  s.dotted({{0.0f, -1.0f}, {0.0f, 1.0f}}, 0.06f, kDotted, kPalette.accent);
  return s.done(kLine);
}

Glyph unlink_mirror(const workbench::MenuIcon&, const GlyphBox& box) {  // a chain's two links, struck through
  Sketch s(box);
  const vec2 c(0.42f, 0.2f);
  const float a = glm::length(c), tilt = std::atan2(c.y, c.x) * 180.0f / kPi;
  Curve left = ellipse(-c, {a, 0.26f}, tilt, 0.0f), right = ellipse(c, {a, 0.26f}, tilt, 180.0f);
  left.front() = left.back() = right.front() = right.back() = vec2(0.0f);  // the links touch there
  s.line(std::move(left)).line(std::move(right));
  s.dotted({{-0.72f, 0.78f}, {0.72f, -0.78f}}, 0.06f, kSolid, kPalette.accent);
  return s.done(kLine);
}

Glyph snap(const workbench::MenuIcon&, const GlyphBox& box) {  // a magnet over a guide line, a point snapped onto it
  Sketch s(box);
  Curve magnet{{-0.45f, -0.05f}, {-0.45f, 0.35f}};
  for (const vec2& p : arc({0.0f, 0.35f}, 0.45f, 180.0f, 0.0f)) magnet.push_back(p);
  magnet.push_back({0.45f, -0.05f});
  s.line(std::move(magnet));
  for (float u : {-0.45f, 0.45f}) s.dotted({{u, -0.3f}, {u, -0.42f}}, 0.11f, kSolid, kPalette.accent);  // the poles
  s.dotted({{-1.1f, -0.85f}, {1.1f, -0.85f}}, kDot, kDotted, kPalette.muted);
  s.dots({{0.0f, -0.85f}}, 0.1f, kPalette.accent);
  return s.done(0.11f);
}

Glyph car_guides(const workbench::MenuIcon&, const GlyphBox& box) {  // the ground and two wheels, the body dotted
  Sketch s(box);
  const float ground = -0.75f, radius = 0.27f;
  const vec2 rear(-0.55f, ground + radius), front(0.6f, ground + radius);
  s.line({{-1.15f, ground}, {rear.x, ground}})
      .line({{rear.x, ground}, {front.x, ground}})
      .line({{front.x, ground}, {1.15f, ground}});
  s.line(ellipse(rear, {radius, radius}, 0.0f, -90.0f, 24)).line(ellipse(front, {radius, radius}, 0.0f, -90.0f, 24));
  s.dotted(bezier({-1.1f, -0.45f}, {-0.7f, 0.7f}, {0.4f, 0.8f}, {1.1f, -0.35f}), kDot, 1.8f, kPalette.muted);
  s.dots({rear, front}, 0.07f, kPalette.accent);
  return s.done(kThinLine);
}

Glyph workspace_scale(const workbench::MenuIcon& icon,
                      const GlyphBox& box) {  // the workspace, and the other scale dotted
  const double scale = icon.value.is_number() ? icon.value.get<double>() : 1.0;
  const vec2 corner(-0.8f, -0.85f);
  const Curve full = closed({corner, corner + vec2(1.6f, 0.0f), corner + vec2(1.6f, 1.6f), corner + vec2(0.0f, 1.6f)});
  const Curve half = closed({corner, corner + vec2(0.8f, 0.0f), corner + vec2(0.8f, 0.8f), corner + vec2(0.0f, 0.8f)});
  Sketch s(box);
  s.line(scale < 1.0 ? half : full);
  s.dotted(scale < 1.0 ? full : half, kDot, kDotted, kPalette.muted);
  return s.done(kLine);
}

// Surfaces.

Glyph ruled(const workbench::MenuIcon&, const GlyphBox& box) {  // two curves joined by straight rulings
  Sketch s(box);
  const vec2 a[] = {{-0.95f, 0.5f}, {-0.3f, 0.95f}, {0.3f, 0.15f}, {0.95f, 0.6f}};
  const vec2 b[] = {{-0.95f, -0.65f}, {-0.3f, -0.2f}, {0.3f, -1.0f}, {0.95f, -0.55f}};
  s.line(bezier(a[0], a[1], a[2], a[3])).line(bezier(b[0], b[1], b[2], b[3]));
  s.line({a[0], b[0]}).line({a[3], b[3]});
  for (float t : {0.2f, 0.4f, 0.6f, 0.8f})
    s.dotted({bezier_point(a[0], a[1], a[2], a[3], t), bezier_point(b[0], b[1], b[2], b[3], t)}, 0.035f, kSolid,
             kPalette.muted);
  return s.done(kLine);
}

Glyph t_type(const workbench::MenuIcon&, const GlyphBox& box) {  // a cross-section on a curve, the surface dotted
  Sketch s(box);
  const vec2 middle(0.0f, 0.62f), end(0.05f, -0.75f);
  const Curve left = bezier({-0.95f, 0.42f}, {-0.65f, 0.6f}, {-0.35f, 0.62f}, middle);
  s.line(left).line(mirrored(left));
  s.line(bezier(middle, {0.15f, 0.2f}, {-0.15f, -0.3f}, end));
  const vec2 down = end - middle;
  s.dotted(shifted(left, down), kDot, kDotted, kPalette.muted)
      .dotted(shifted(mirrored(left), down), kDot, kDotted, kPalette.muted);
  s.dotted({left.front(), left.front() + down}, kDot, kDotted, kPalette.muted);
  s.dotted({mirrored(left).front(), mirrored(left).front() + down}, kDot, kDotted, kPalette.muted);
  return s.done(kLine);
}

Glyph sweep(const workbench::MenuIcon&, const GlyphBox& box) {  // a profile swept along a path
  Sketch s(box);
  const vec2 p[] = {{-0.62f, -0.2f}, {-0.1f, -0.95f}, {0.35f, 0.35f}, {0.95f, -0.25f}};
  const vec2 radii(0.2f, 0.45f), up(0.0f, 0.45f);
  s.line(ellipse(p[0] + up, radii, 0.0f, -90.0f, 24));
  s.line(bezier(p[0], p[1], p[2], p[3]));
  for (float t : {0.5f, 1.0f})
    s.dotted(ellipse(bezier_point(p[0], p[1], p[2], p[3], t) + up, radii, 0.0f, -90.0f, 24), kDot, 1.6f,
             kPalette.muted);
  return s.done(kLine);
}

Glyph loft(const workbench::MenuIcon&, const GlyphBox& box) {  // a skin through three sections
  Sketch s(box);
  const float u[] = {-0.75f, 0.0f, 0.75f}, h[] = {0.4f, 0.7f, 0.5f};
  for (int k = 0; k < 3; ++k)
    s.line(bezier({u[k], -h[k]}, {u[k] + 0.28f, -0.5f * h[k]}, {u[k] + 0.28f, 0.5f * h[k]}, {u[k], h[k]}));
  for (int k = 0; k < 2; ++k) s.line({{u[k], h[k]}, {u[k + 1], h[k + 1]}}).line({{u[k], -h[k]}, {u[k + 1], -h[k + 1]}});
  return s.done(kLine);
}

Glyph coons(const workbench::MenuIcon&, const GlyphBox& box) {  // four boundary curves, corners marked
  Sketch s(box);
  const vec2 c0(-0.9f, -0.75f), c1(0.85f, -0.6f), c2(0.8f, 0.72f), c3(-0.85f, 0.6f);
  s.line(bezier(c0, c0 + vec2(0.6f, -0.25f), c1 + vec2(-0.6f, -0.15f), c1));
  s.line(bezier(c1, c1 + vec2(0.2f, 0.45f), c2 + vec2(0.2f, -0.45f), c2));
  s.line(bezier(c2, c2 + vec2(-0.6f, 0.2f), c3 + vec2(0.6f, 0.22f), c3));
  s.line(bezier(c3, c3 + vec2(-0.2f, -0.45f), c0 + vec2(-0.15f, 0.45f), c0));
  s.dotted({0.5f * (c0 + c1) + vec2(0.0f, -0.15f), 0.5f * (c2 + c3) + vec2(0.0f, 0.15f)}, kDot, kDotted,
           kPalette.muted);
  s.dotted({0.5f * (c3 + c0) + vec2(-0.12f, 0.0f), 0.5f * (c1 + c2) + vec2(0.12f, 0.0f)}, kDot, kDotted,
           kPalette.muted);
  s.dots({c0, c1, c2, c3}, 0.1f, kPalette.accent);
  return s.done(kLine);
}

// What the view shows.

Glyph floor_grid(const workbench::MenuIcon&, const GlyphBox& box) {  // a grid on the floor, in perspective
  Sketch s(box);
  constexpr int kRows = 4, kColumns = 5;
  const float horizon = 0.75f;
  auto at = [&](int row, int column) {
    const float v = horizon - 1.6f / (1.0f + 0.7f * static_cast<float>(row));
    const float u = 0.6f * static_cast<float>(column - kColumns / 2) * (horizon - v) / 1.6f;
    return vec2(u, v);
  };
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kColumns; ++c) {
      if (c + 1 < kColumns) s.line({at(r, c), at(r, c + 1)});
      if (r + 1 < kRows) s.line({at(r, c), at(r + 1, c)});
    }
  return s.done(kThinLine);
}

Glyph pen_shadow(const workbench::MenuIcon&, const GlyphBox& box) {  // the pen's tip, its drop line and shadow
  Sketch s(box);
  s.line(ellipse({0.0f, -0.65f}, {0.55f, 0.17f}));
  s.dotted({{0.0f, 0.38f}, {0.0f, -0.62f}}, kDot, kDotted, kPalette.ink);
  s.dots({{0.0f, 0.55f}}, 0.16f, kPalette.accent);
  return s.done(kThinLine);
}

Glyph mirror_plane(const workbench::MenuIcon&, const GlyphBox& box) {  // a plane seen at an angle, two mirrored points
  Sketch s(box);
  s.line(closed({{-0.4f, -0.85f}, {0.4f, -0.55f}, {0.4f, 0.88f}, {-0.4f, 0.6f}}));
  s.dots({{-0.9f, 0.05f}, {0.9f, 0.05f}}, 0.1f, kPalette.accent);
  return s.done(kLine);
}

Glyph zebra(const workbench::MenuIcon&, const GlyphBox& box) { return striped_ball(box, 3, 0.075f); }

Glyph zebra_density(const workbench::MenuIcon&, const GlyphBox& box) { return striped_ball(box, 5, 0.05f); }

// Framing and the undo tree.

Glyph frame_all(const workbench::MenuIcon&, const GlyphBox& box) {  // a car's profile in the corners of a frame
  Sketch s(box);
  s.line(bezier({-0.7f, -0.35f}, {-0.45f, 0.55f}, {0.35f, 0.6f}, {0.7f, -0.2f})).line({{0.7f, -0.2f}, {-0.7f, -0.35f}});
  const float a = 1.05f, b = 0.6f;  // the corners' reach and the brackets' length
  for (const vec2 c : {vec2(-a, a), vec2(a, a), vec2(a, -a), vec2(-a, -a)}) {
    const vec2 along_u(c.x > 0.0f ? -b : b, 0.0f), along_v(0.0f, c.y > 0.0f ? -b : b);
    s.dotted({c + along_u, c, c + along_v}, 0.06f, kSolid, kPalette.accent);
  }
  return s.done(kLine);
}

Glyph reset_view(const workbench::MenuIcon&, const GlyphBox& box) {  // a turning arrow round the viewer's eye
  Sketch s(box);
  const float r = 0.8f;
  s.line(arc({0.0f, 0.0f}, r, 100.0f, 400.0f, 24));
  const float end = 40.0f * kPi / 180.0f;  // where the arc ends (400 degrees)
  const vec2 tip = r * vec2(std::cos(end), std::sin(end)), back = vec2(std::sin(end), -std::cos(end)) * 0.35f;
  const vec2 side = vec2(std::cos(end), std::sin(end)) * 0.25f;
  s.dotted({tip + back + side, tip, tip + back - side}, 0.07f, kSolid, kPalette.accent);  // its head
  s.dots({{0.0f, 0.0f}}, 0.16f, kPalette.accent);
  return s.done(kLine);
}

// The undo tree forks; the dot marks the alternative the icon steps to (left: previous, right: next).
Glyph history_alternative(const workbench::MenuIcon& icon, const GlyphBox& box) {
  const float side = icon.action == "history.next" ? 1.0f : -1.0f;
  Sketch s(box);
  const vec2 root(0.0f, -0.9f), fork(0.0f, -0.15f), left(-0.75f, 0.55f), right(0.75f, 0.55f);
  s.line({root, fork}).line({fork, left}).line({fork, right});
  s.dots({root, fork}, 0.1f, kPalette.ink);
  s.dots({vec2(-side * 0.75f, 0.55f)}, 0.1f, kPalette.muted);
  s.dots({vec2(side * 0.75f, 0.55f)}, 0.15f, kPalette.accent);
  arrow(s, {-side * 0.3f, 0.9f}, {side * 0.35f, 0.9f}, 0.22f, kPalette.accent);
  return s.done(kLine);
}

// The custom colour's strips: a band of colours over the part of the icon's
// width that workbench::strip_value reads, in a thin frame.
Glyph colour_strip(const GlyphBox& box, int steps, glm::vec3 (*hsl_at)(float value)) {
  Sketch s(box);
  const float half = static_cast<float>(workbench::kStripSpan) * 0.5f * box.icon_mm / box.half_mm;  // glyph units
  const float pad = 0.12f, tall = 0.52f;
  s.line(closed({{-half - pad, -tall}, {half + pad, -tall}, {half + pad, tall}, {-half - pad, tall}}));
  for (int i = 0; i < steps; ++i) {
    const float value = (static_cast<float>(i) + 0.5f) / static_cast<float>(steps);
    const float u = (2.0f * value - 1.0f) * half;
    s.dots({{u, -0.3f}, {u, -0.15f}, {u, 0.0f}, {u, 0.15f}, {u, 0.3f}}, 0.1f,
           glm::vec4(workbench::hsl_to_rgb(hsl_at(value)), 1.0f));
  }
  return s.done(kThinLine, kPalette.muted);
}

Glyph hue_strip(const workbench::MenuIcon&, const GlyphBox& box) {
  return colour_strip(box, 16, [](float v) { return glm::vec3(v, 0.8f, 0.5f); });
}
Glyph lightness_strip(const workbench::MenuIcon&, const GlyphBox& box) {
  return colour_strip(box, 10, [](float v) { return glm::vec3(0.0f, 0.0f, v); });
}
Glyph saturation_strip(const workbench::MenuIcon&, const GlyphBox& box) {
  return colour_strip(box, 10, [](float v) { return glm::vec3(0.58f, v, 0.5f); });
}

// --- the table: action (and value) -> glyph ---------------------------------------

struct GlyphEntry {
  std::string_view action;
  std::string_view value;  // empty: any
  GlyphFunction draw;
};

constexpr GlyphEntry kGlyphs[] = {
    {"tool", "line", line_tool},
    {"tool", "ribbon", ribbon_tool},
    {"tool", "eraser", eraser_tool},
    {"tool", "select", select_tool},
    {"colour", "", colour_swatch},
    {"width", "", width_stroke},
    {"layer.new", "", new_layer},
    {"layer.next", "", next_layer},
    {"layer.hide", "", hide_layer},
    {"layer.lock", "", lock_layer},
    {"object.to_layer", "", to_layer},
    {"mirror", "", mirror},
    {"mirror.unlink", "", unlink_mirror},
    {"snap", "", snap},
    {"guides.car", "", car_guides},
    {"workspace.scale", "", workspace_scale},
    {"surface", "ruled", ruled},
    {"surface", "t_type", t_type},
    {"surface", "sweep", sweep},
    {"surface", "loft", loft},
    {"surface", "coons", coons},
    {"view.grid", "", floor_grid},
    {"view.shadow", "", pen_shadow},
    {"view.mirror_plane", "", mirror_plane},
    {"view.zebra", "", zebra},
    {"view.zebra_density", "", zebra_density},
    {"view.frame_all", "", frame_all},
    {"view.reset", "", reset_view},
    {"history.previous", "", history_alternative},
    {"history.next", "", history_alternative},
    {"colour.hue", "", hue_strip},
    {"colour.lightness", "", lightness_strip},
    {"colour.saturation", "", saturation_strip},
};

// A pen tool's own drawing (PenToolDescriptor::glyph): its lines in ink, its dots in the accent.
Glyph described_tool(const workbench::MenuIcon& icon, const GlyphBox& box) {
  const auto* tool = workbench::find_pen_tool(icon.value.get<std::string>());
  Sketch s(box);
  // The first line and those that meet it at their ends, through others (a glyph is one connected
  // drawing; a line that meets none would be a jump the stroke cannot make, so it is left out).
  std::vector<const std::vector<glm::vec2>*> lines;
  for (const auto& line : tool->glyph.lines)
    if (line.size() >= 2) lines.push_back(&line);
  std::vector<bool> taken(lines.size(), false);
  std::vector<vec2> ends;
  auto meets = [&](vec2 p) {
    return std::any_of(ends.begin(), ends.end(), [&](vec2 q) { return glm::distance(p, q) < 1e-4f; });
  };
  for (bool grew = true; grew;) {
    grew = false;
    for (std::size_t i = 0; i < lines.size(); ++i) {
      if (taken[i] || !(ends.empty() || meets(lines[i]->front()) || meets(lines[i]->back()))) continue;
      taken[i] = grew = true;
      ends.push_back(lines[i]->front());
      ends.push_back(lines[i]->back());
      s.line(Curve(lines[i]->begin(), lines[i]->end()));
    }
  }
  if (!tool->glyph.dots.empty()) s.dots(tool->glyph.dots, 0.12f, kPalette.accent);
  return s.done(kLine);
}

}  // namespace

GlyphFunction glyph_function(const workbench::MenuIcon& icon) {
  const std::string value = icon.value.is_string() ? icon.value.get<std::string>() : std::string();
  for (const GlyphEntry& g : kGlyphs)
    if (g.action == icon.action && (g.value.empty() || g.value == value)) return g.draw;
  if (icon.action == "tool")
    if (const auto* tool = workbench::find_pen_tool(value); tool && !tool->glyph.empty()) return described_tool;
  return nullptr;
}

Glyph icon_glyph(const workbench::MenuIcon& icon, const GlyphBox& box) {
  const GlyphFunction draw = glyph_function(icon);
  return draw ? draw(icon, box) : Glyph{};
}

}  // namespace spatial::tools::menu
