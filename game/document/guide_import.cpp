#include "game/document/guide_import.h"

#include <algorithm>
#include <optional>
#include <tuple>
#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <glm/common.hpp>
#include <glm/vec2.hpp>

#include "game/document/editor.h"

namespace spatial::document {
namespace {

// Coordinates beyond this (in the file's units) are refused: squared
// distances of snapping and drawing must stay finite after any --guide-scale.
constexpr double kMaxCoordinate = 1e9;

std::string quoted(std::string_view text) {
  constexpr std::size_t kShown = 60;
  std::string s(text.substr(0, kShown));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) == 0x7f) c = '?';
  return "'" + s + (text.size() > kShown ? "...'" : "'");
}

bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\v' || c == '\f'; }

// The line's tokens (blank-separated), up to a '#' comment.
void split_tokens(std::string_view line, std::vector<std::string_view>& out) {
  out.clear();
  if (const auto hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && is_blank(line[i])) ++i;
    const std::size_t start = i;
    while (i < line.size() && !is_blank(line[i])) ++i;
    if (i > start) out.push_back(line.substr(start, i - start));
  }
}

// A decimal number, the whole token (no hex, no inf/nan: they are not finite).
bool parse_number(std::string_view token, double& out) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  if (token.empty() || token.front() == '+') return false;
  const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), out, std::chars_format::general);
  return ec == std::errc() && end == token.data() + token.size() && std::isfinite(out);
}

// An integer with an optional '-'; beyond 10^18 it saturates there (a reference
// that large is out of range anyway), so nothing overflows.
bool parse_integer(std::string_view token, std::int64_t& out) {
  constexpr std::int64_t kSaturated = 1'000'000'000'000'000'000;
  bool negative = false;
  if (!token.empty() && token.front() == '-') {
    negative = true;
    token.remove_prefix(1);
  }
  if (token.empty()) return false;
  std::int64_t v = 0;
  for (char c : token) {
    if (c < '0' || c > '9') return false;
    v = v >= kSaturated / 10 ? kSaturated : 10 * v + (c - '0');
  }
  out = negative ? -v : v;
  return true;
}

// `i`, `i/t`, `i//n` or `i/t/n`: the vertex reference i (t and n must be integers too).
bool parse_reference(std::string_view token, std::int64_t& vertex) {
  const std::size_t slash = token.find('/');
  if (!parse_integer(token.substr(0, slash), vertex)) return false;
  if (slash == std::string_view::npos) return true;
  std::string_view rest = token.substr(slash + 1);
  const std::size_t slash2 = rest.find('/');
  std::int64_t ignored = 0;
  const std::string_view texture = rest.substr(0, slash2);
  if (slash2 == std::string_view::npos) return parse_integer(texture, ignored);  // i/t
  if (!texture.empty() && !parse_integer(texture, ignored)) return false;        // i//n or i/t/n
  return parse_integer(rest.substr(slash2 + 1), ignored);
}

double cross2(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// p in the closed triangle abc (counter-clockwise).
bool in_triangle(const glm::dvec2& p, const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c) {
  return cross2(a, b, p) >= 0.0 && cross2(b, c, p) >= 0.0 && cross2(c, a, p) >= 0.0;
}

void fan(std::size_t first, const std::vector<std::uint32_t>& order, std::vector<std::uint32_t>& out) {
  for (std::size_t k = first + 1; k + 1 < order.size(); ++k)
    out.insert(out.end(), {order[first], order[k], order[k + 1]});
}

// The reflex corners of a polygon in a 2D tree (median splits, leaves of up to
// kLeaf points), each node with its box and how many of its points are still
// there: a triangle's query visits the nodes its outline crosses, not the
// polygon. Points leave it when they are clipped or turn convex.
class ReflexTree {
 public:
  ReflexTree(const std::vector<glm::dvec2>& q, std::vector<std::uint32_t> points)
      : q_(&q), idx_(std::move(points)), pos_(q.size(), kAbsent) {
    if (!idx_.empty()) build(0, 0, idx_.size());
    for (std::size_t k = 0; k < idx_.size(); ++k) pos_[idx_[k]] = static_cast<std::uint32_t>(k);
  }

  bool contains(std::uint32_t point) const { return pos_[point] != kAbsent; }

  void remove(std::uint32_t point) {
    const std::size_t p = pos_[point];
    if (p == kAbsent) return;
    pos_[point] = kAbsent;
    std::size_t k = 0, b = 0, e = idx_.size();
    while (true) {
      --nodes_[k].alive;
      if (e - b <= kLeaf) break;
      const std::size_t m = (b + e) / 2;
      if (p < m) {
        k = 2 * k + 1, e = m;
      } else {
        k = 2 * k + 2, b = m;
      }
    }
  }

  // Whether `hit` is true for a point still in the tree that may lie in the closed
  // counter-clockwise triangle abc; `work` counts the nodes and points looked at.
  template <class Hit>
  bool any_in(const glm::dvec2& a, const glm::dvec2& b, const glm::dvec2& c, Hit&& hit, std::size_t& work) const {
    if (idx_.empty()) return false;
    const glm::dvec2 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
    struct Item {
      std::size_t k, b, e;
    };
    Item stack[64];
    int top = 0;
    stack[top++] = {0, 0, idx_.size()};
    while (top > 0) {
      const Item it = stack[--top];
      const Node& n = nodes_[it.k];
      ++work;
      if (n.alive == 0 || n.hi.x < lo.x || n.lo.x > hi.x || n.hi.y < lo.y || n.lo.y > hi.y) continue;
      if (outside(n, a, b) || outside(n, b, c) || outside(n, c, a)) continue;
      if (it.e - it.b <= kLeaf) {
        for (std::size_t k = it.b; k < it.e; ++k) {
          const std::uint32_t r = idx_[k];
          ++work;
          if (pos_[r] != kAbsent && hit(r)) return true;
        }
        continue;
      }
      const std::size_t m = (it.b + it.e) / 2;
      stack[top++] = {2 * it.k + 1, it.b, m};
      stack[top++] = {2 * it.k + 2, m, it.e};
    }
    return false;
  }

 private:
  static constexpr std::uint32_t kAbsent = 0xffffffffu;
  static constexpr std::size_t kLeaf = 8;
  struct Node {
    glm::dvec2 lo{0.0}, hi{0.0};
    std::uint32_t alive = 0;
  };

  // The whole box strictly right of the directed edge ab: outside the triangle.
  static bool outside(const Node& n, const glm::dvec2& a, const glm::dvec2& b) {
    return cross2(a, b, n.lo) < 0.0 && cross2(a, b, n.hi) < 0.0 && cross2(a, b, {n.lo.x, n.hi.y}) < 0.0 &&
           cross2(a, b, {n.hi.x, n.lo.y}) < 0.0;
  }

  void build(std::size_t k, std::size_t b, std::size_t e) {
    if (nodes_.size() <= k) nodes_.resize(2 * k + 2);
    const auto& q = *q_;
    Node& n = nodes_[k];
    n.lo = n.hi = q[idx_[b]];
    for (std::size_t i = b; i < e; ++i) n.lo = glm::min(n.lo, q[idx_[i]]), n.hi = glm::max(n.hi, q[idx_[i]]);
    n.alive = static_cast<std::uint32_t>(e - b);
    if (e - b <= kLeaf) return;
    const int axis = n.hi.x - n.lo.x >= n.hi.y - n.lo.y ? 0 : 1;
    const std::size_t m = (b + e) / 2;
    std::nth_element(idx_.begin() + static_cast<std::ptrdiff_t>(b), idx_.begin() + static_cast<std::ptrdiff_t>(m),
                     idx_.begin() + static_cast<std::ptrdiff_t>(e),
                     [&](std::uint32_t u, std::uint32_t v) { return q[u][axis] < q[v][axis]; });
    build(2 * k + 1, b, m);
    build(2 * k + 2, m, e);
  }

  const std::vector<glm::dvec2>* q_;
  std::vector<std::uint32_t> idx_, pos_;
  std::vector<Node> nodes_;
};

// Ear clipping of a counter-clockwise 2D polygon (see the header for what is bounded).
class EarClipper {
 public:
  EarClipper(std::vector<glm::dvec2> q, std::size_t work_limit)
      : q_(std::move(q)), prev_(q_.size()), next_(q_.size()), tree_(q_, reflexes()), work_limit_(work_limit) {}

  bool run(std::vector<std::uint32_t>& out) {
    std::size_t remaining = q_.size();
    std::uint32_t cur = 0;
    std::size_t misses = 0;
    while (remaining > 3) {
      if (++work_ > work_limit_) return false;
      if (is_ear(cur)) {
        out.insert(out.end(), {prev_[cur], cur, next_[cur]});
        const std::uint32_t after = next_[cur];
        remove(cur);
        --remaining;
        cur = after;
        misses = 0;
        continue;
      }
      cur = next_[cur];
      if (++misses < remaining) continue;
      // A whole turn without an ear: a degenerate or self-intersecting
      // polygon. Drop a collinear corner, else clip a convex one regardless,
      // else fan what is left.
      misses = 0;
      work_ += remaining;
      std::uint32_t flat = kNone, convex = kNone, v = cur;
      for (std::size_t k = 0; k < remaining; ++k, v = next_[v]) {
        const double c = cross2(q_[prev_[v]], q_[v], q_[next_[v]]);
        if (c == 0.0 && flat == kNone) flat = v;
        if (c > 0.0 && convex == kNone) convex = v;
      }
      if (flat != kNone) {
        cur = next_[flat];
        remove(flat);
        --remaining;
      } else if (convex != kNone) {
        out.insert(out.end(), {prev_[convex], convex, next_[convex]});
        cur = next_[convex];
        remove(convex);
        --remaining;
      } else {
        std::vector<std::uint32_t> rest;
        for (std::size_t k = 0; k < remaining; ++k, v = next_[v]) rest.push_back(v);
        fan(0, rest, out);
        return true;
      }
    }
    if (remaining == 3 && cross2(q_[prev_[cur]], q_[cur], q_[next_[cur]]) != 0.0)
      out.insert(out.end(), {prev_[cur], cur, next_[cur]});
    return true;
  }

 private:
  static constexpr std::uint32_t kNone = 0xffffffffu;

  bool reflex(std::uint32_t i) const { return cross2(q_[prev_[i]], q_[i], q_[next_[i]]) <= 0.0; }

  // Links the corners in a ring and lists the reflex ones: only they can lie
  // inside an ear, and clipping never turns a convex corner reflex.
  std::vector<std::uint32_t> reflexes() {
    const std::size_t n = q_.size();
    for (std::size_t i = 0; i < n; ++i) {
      prev_[i] = static_cast<std::uint32_t>((i + n - 1) % n);
      next_[i] = static_cast<std::uint32_t>((i + 1) % n);
    }
    std::vector<std::uint32_t> out;
    for (std::uint32_t i = 0; i < n; ++i)
      if (reflex(i)) out.push_back(i);
    return out;
  }

  bool is_ear(std::uint32_t b) {
    const std::uint32_t a = prev_[b], c = next_[b];
    const glm::dvec2 &pa = q_[a], &pb = q_[b], &pc = q_[c];
    if (cross2(pa, pb, pc) <= 0.0) return false;
    return !tree_.any_in(
        pa, pb, pc,
        [&](std::uint32_t r) {
          if (r == a || r == b || r == c) return false;
          const glm::dvec2& p = q_[r];
          if (p == pa || p == pb || p == pc) return false;  // a corner touching the ear's corner
          return in_triangle(p, pa, pb, pc) && reflex(r);
        },
        work_);
  }

  // Unlinks corner i; its neighbours leave the tree once they are convex.
  void remove(std::uint32_t i) {
    tree_.remove(i);
    const std::uint32_t a = prev_[i], c = next_[i];
    next_[a] = c;
    prev_[c] = a;
    if (tree_.contains(a) && !reflex(a)) tree_.remove(a);
    if (tree_.contains(c) && !reflex(c)) tree_.remove(c);
  }

  std::vector<glm::dvec2> q_;
  std::vector<std::uint32_t> prev_, next_;
  ReflexTree tree_;
  std::size_t work_ = 0, work_limit_;
};

}  // namespace

Result<std::vector<std::uint32_t>> triangulate_polygon(std::span<const geom::Vec3> polygon,
                                                       std::size_t work_per_vertex) {
  const std::size_t n = polygon.size();
  std::vector<std::uint32_t> out;
  if (n < 3) return out;
  std::vector<std::uint32_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = static_cast<std::uint32_t>(i);
  if (n == 3) return order;
  out.reserve(3 * (n - 2));
  // Newell's normal, about the first corner (for precision far from the origin).
  const geom::Vec3 origin = polygon[0];
  geom::Vec3 normal(0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const geom::Vec3 a = polygon[i] - origin, b = polygon[(i + 1) % n] - origin;
    normal += geom::Vec3((a.y - b.y) * (a.z + b.z), (a.z - b.z) * (a.x + b.x), (a.x - b.x) * (a.y + b.y));
  }
  const geom::Vec3 m = glm::abs(normal);
  if (!(m.x + m.y + m.z > 0.0) || !std::isfinite(m.x + m.y + m.z)) {  // no area: nothing better than a fan
    fan(0, order, out);
    return out;
  }
  // Drop the normal's largest axis; (u, v, axis) right-handed, swapped when the normal points
  // down that axis, so the polygon is counter-clockwise in (u, v).
  const int axis = m.x >= m.y && m.x >= m.z ? 0 : (m.y >= m.z ? 1 : 2);
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  if (normal[axis] < 0.0) std::swap(u, v);
  std::vector<glm::dvec2> q(n);
  for (std::size_t i = 0; i < n; ++i) {
    const geom::Vec3 p = polygon[i] - origin;
    q[i] = {p[u], p[v]};
  }
  bool convex = true;
  for (std::size_t i = 0; i < n && convex; ++i) convex = cross2(q[(i + n - 1) % n], q[i], q[(i + 1) % n]) >= 0.0;
  if (convex) {
    fan(0, order, out);
    return out;
  }
  EarClipper clipper(std::move(q), work_per_vertex * n + 1000);
  if (!clipper.run(out))
    return make_error("a polygon of " + std::to_string(n) + " corners is too intricate to triangulate (over " +
                      std::to_string(work_per_vertex) + " steps per corner): split it into smaller faces");
  return out;
}

Result<std::vector<geom::Vec3>> parse_obj_triangles(std::string_view text, const std::string& name,
                                                    const ObjLimits& limits) {
  auto bad = [&](std::size_t line, const std::string& what) {
    return make_error("guide " + name + ", line " + std::to_string(line) + ": " + what);
  };
  if (text.size() > limits.max_bytes)
    return make_error("guide " + name + " is " + std::to_string(text.size()) + " bytes, more than the " +
                      std::to_string(limits.max_bytes) + " a guide may have");
  struct Face {
    std::size_t first, count, line;
  };
  std::vector<geom::Vec3> vertices;
  std::vector<std::uint64_t> refs;  // 0-based; positive references are checked once every vertex is known
  std::vector<Face> faces;
  std::uint64_t highest_ref = 0;  // the largest positive reference (1-based) and its line
  std::size_t highest_line = 0, triangles = 0;
  std::vector<std::string_view> tokens;
  std::size_t line_no = 0, pos = 0;
  while (pos < text.size()) {
    // Lines end at "\n", "\r\n" or a lone "\r".
    std::size_t end = pos;
    while (end < text.size() && text[end] != '\n' && text[end] != '\r') ++end;
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + (end + 1 < text.size() && text[end] == '\r' && text[end + 1] == '\n' ? 2 : 1);
    ++line_no;
    split_tokens(line, tokens);
    if (tokens.empty()) continue;
    if (tokens[0] == "v") {
      if (tokens.size() < 4 || tokens.size() > 8)
        return bad(line_no, quoted(line) + ": a vertex needs x y z (and optionally w, or r g b)");
      double c[3];
      for (std::size_t k = 1; k < tokens.size(); ++k) {
        double value = 0.0;
        if (!parse_number(tokens[k], value))
          return bad(line_no, quoted(line) + ": " + quoted(tokens[k]) + " is not a finite number");
        if (k <= 3) {
          if (std::abs(value) > kMaxCoordinate)
            return bad(line_no, quoted(line) + ": " + quoted(tokens[k]) + " is out of range (at most 1e9 either way)");
          c[k - 1] = value;
        }
      }
      if (vertices.size() >= limits.max_vertices)
        return bad(line_no,
                   "more than " + std::to_string(limits.max_vertices) + " vertices, the most a guide may have");
      vertices.emplace_back(c[0], c[1], c[2]);
    } else if (tokens[0] == "f") {
      const std::size_t count = tokens.size() - 1;
      if (count < 3) return bad(line_no, quoted(line) + ": a face needs at least 3 vertices");
      if (count > limits.max_face_vertices)
        return bad(line_no, "a face of " + std::to_string(count) + " vertices; a guide's faces may have at most " +
                                std::to_string(limits.max_face_vertices));
      triangles += count - 2;
      if (triangles > limits.max_triangles)
        return bad(line_no, "more than " + std::to_string(limits.max_triangles) +
                                " triangles, the most a guide may have: simplify the structure");
      faces.push_back({refs.size(), count, line_no});
      for (std::size_t k = 1; k < tokens.size(); ++k) {
        std::int64_t r = 0;
        if (!parse_reference(tokens[k], r))
          return bad(line_no, quoted(tokens[k]) + " is not a vertex reference (i, i/t, i//n or i/t/n)");
        const auto defined = static_cast<std::int64_t>(vertices.size());
        if (r == 0) return bad(line_no, "vertex reference 0 (they count from 1)");
        if (r < 0) {
          if (-r > defined)
            return bad(line_no, "vertex reference " + std::string(tokens[k]) + " is before the first vertex (" +
                                    std::to_string(defined) + " defined so far)");
          refs.push_back(static_cast<std::uint64_t>(defined + r));
        } else {
          if (static_cast<std::uint64_t>(r) > limits.max_vertices)
            return bad(line_no, "vertex reference " + std::string(tokens[k]) +
                                    " is out of range (a guide has at most " + std::to_string(limits.max_vertices) +
                                    " vertices)");
          if (static_cast<std::uint64_t>(r) > highest_ref)
            highest_ref = static_cast<std::uint64_t>(r), highest_line = line_no;
          refs.push_back(static_cast<std::uint64_t>(r - 1));
        }
      }
    }
  }
  if (highest_ref > vertices.size())
    return bad(highest_line, "vertex reference " + std::to_string(highest_ref) + " is out of range (the file has " +
                                 std::to_string(vertices.size()) + " vertices)");
  if (faces.empty()) return make_error("guide " + name + " has no faces");
  std::vector<geom::Vec3> out;
  out.reserve(3 * triangles);
  std::vector<geom::Vec3> polygon;
  for (const Face& f : faces) {
    polygon.clear();
    for (std::size_t k = 0; k < f.count; ++k) polygon.push_back(vertices[refs[f.first + k]]);
    auto tri = triangulate_polygon(polygon, limits.ear_clipping_work_per_vertex);
    if (!tri) return bad(f.line, tri.error().message);
    for (std::uint32_t i : *tri) out.push_back(polygon[i]);
  }
  if (out.empty()) return make_error("guide " + name + " has no faces with area");
  return out;
}

Result<std::vector<geom::Vec3>> read_obj_triangles(const std::string& path, const ObjLimits& limits) {
  std::error_code ec;
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) return make_error("cannot read guide " + path + ": " + ec.message());
  if (size > limits.max_bytes)
    return make_error("guide " + path + " is " + std::to_string(size) + " bytes, more than the " +
                      std::to_string(limits.max_bytes) + " a guide may have");
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error("cannot read guide " + path);
  std::string text(static_cast<std::size_t>(size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(size));
  if (static_cast<std::uint64_t>(in.gcount()) != size) return make_error("cannot read guide " + path + ": read failed");
  return parse_obj_triangles(text, path, limits);
}

namespace {

// Where a guide may be put: within 1 km of the origin (the commands' bound),
// scaled by 1e-6 .. 1e6.
constexpr double kMaxGuideMm = 1e6;

struct GuideImport {
  std::string file;
  geom::Vec3 offset{0.0};
  double scale = 1.0;
  std::optional<std::string> name;
  std::optional<ObjectId> layer;
  static constexpr auto fields() {
    using P = GuideImport;
    return std::tuple{param::text("file", &P::file, "the OBJ file (triangles, mm)").required(),
                      param::point("offset", &P::offset, "where its origin goes, mm (default [0, 0, 0])"),
                      param::number("scale", &P::scale, "its scale (default 1)", 1e-6, 1e6),
                      param::text("name", &P::name, "its name, kept with the guide"),
                      param::id("layer", &P::layer, "the layer it goes on (default: the active layer)")};
  }
};

Status guide_import_obj(CommandContext& ctx, const GuideImport& p) {
  const geom::Vec3 offset = p.offset;
  const double scale = p.scale;
  ObjectId layer = ctx.doc.settings().active_layer;
  if (p.layer) {
    layer = *p.layer;
    const auto obj = ctx.doc.get(layer);
    if (!obj || (*obj)["kind"] != kLayer)
      return make_error("layer " + std::to_string(layer) + " is not a layer of this document");
  }
  auto triangles = read_obj_triangles(p.file);
  if (!triangles) return triangles.error();
  nlohmann::json points = nlohmann::json::array();
  points.get_ref<nlohmann::json::array_t&>().reserve(triangles->size());
  for (const geom::Vec3& v : *triangles) {
    const geom::Vec3 q = offset + scale * v;
    if (!(std::abs(q.x) <= kMaxGuideMm && std::abs(q.y) <= kMaxGuideMm && std::abs(q.z) <= kMaxGuideMm))
      return make_error("placed and scaled, the guide reaches (" + std::to_string(q.x) + ", " +
                        std::to_string(q.y) + ", " + std::to_string(q.z) + ") mm, beyond +-1e6 mm");
    points.push_back({q.x, q.y, q.z});
  }
  const ObjectId id = ctx.doc.allocate_id();
  ctx.created.push_back(id);
  nlohmann::json obj = {
      {"id", id}, {"kind", kGuide}, {"layer", layer}, {"shape", "mesh"}, {"points", std::move(points)}};
  if (p.name) obj["name"] = *p.name;
  return ctx.tx.put(obj);
}

}  // namespace
}  // namespace spatial::document

SPATIAL_REGISTER_TYPED_COMMAND("guide.import_obj", "A known structure (a package, a hard point) from an OBJ file",
                               spatial::document::GuideImport, spatial::document::guide_import_obj)
