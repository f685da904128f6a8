#include "game/document/iges_export.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <map>
#include <variant>

#include "game/document/object_kind.h"

namespace spatial::document {

namespace {

using nlohmann::json;

// IGES real: C locale, round-trip precision, always with a '.' or an exponent.
std::string real(double v) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17G", v);
  std::string s = buf;
  if (s.find_first_of(".EN") == std::string::npos) s += ".0";
  return s;
}

std::string hollerith(const std::string& s) { return std::to_string(s.size()) + "H" + s; }

// Lays parameters out in `width`-column records, never splitting one
// parameter (a Hollerith string longer than a line is split, as allowed).
std::vector<std::string> layout(const std::vector<std::string>& params, std::size_t width) {
  std::vector<std::string> lines;
  std::string line;
  for (std::size_t k = 0; k < params.size(); ++k) {
    const std::string item = params[k] + (k + 1 == params.size() ? ";" : ",");
    if (line.size() + item.size() > width && !line.empty()) {
      lines.push_back(line);
      line.clear();
    }
    if (item.size() > width) {  // only long strings
      for (std::size_t at = 0; at < item.size(); at += width) lines.push_back(item.substr(at, width));
      continue;
    }
    line += item;
  }
  if (!line.empty()) lines.push_back(line);
  return lines;
}

std::string field8(const std::string& s) {
  std::string out(8 - std::min<std::size_t>(8, s.size()), ' ');
  return out + s.substr(0, 8);
}
std::string field8(long v) { return field8(std::to_string(v)); }

std::string record(const std::string& data, char section, int seq, std::size_t width = 72) {
  std::string line = data;
  line.resize(width, ' ');
  char tail[16];
  std::snprintf(tail, sizeof tail, "%c%7d", section, seq);
  return line + tail + "\n";
}

struct Entity {
  int type = 0, form = 0, level = 0;
  long colour = 0;  // negative: pointer to a 314 entity's DE
  std::string label;
  std::vector<std::string> params;  // type first
  std::vector<int> properties;      // DE indices (0-based entity indices, resolved later)
};

void add_curve_params(Entity& e, const geom::NurbsCurve& c) {
  const int n = c.count() - 1;
  bool polynomial = true;
  for (int i = 0; i < c.count(); ++i) polynomial = polynomial && c.weight(i) == c.weight(0);
  e.params = {"126", std::to_string(n), std::to_string(c.degree), "0", "0", polynomial ? "1" : "0", "0"};
  for (double k : c.knots) e.params.push_back(real(k));
  for (int i = 0; i < c.count(); ++i) e.params.push_back(real(c.weight(i)));
  for (const geom::Vec3& p : c.points) e.params.insert(e.params.end(), {real(p.x), real(p.y), real(p.z)});
  const geom::Domain d = c.domain();
  e.params.insert(e.params.end(), {real(d.lo), real(d.hi), real(0.0), real(0.0), real(0.0)});
}

void add_surface_params(Entity& e, const geom::NurbsSurface& s) {
  bool polynomial = true;
  for (double w : s.weights) polynomial = polynomial && w == s.weights.front();
  e.params = {"128",
              std::to_string(s.count_u - 1),
              std::to_string(s.count_v - 1),
              std::to_string(s.degree_u),
              std::to_string(s.degree_v),
              "0",
              "0",
              polynomial ? "1" : "0",
              "0",
              "0"};
  for (double k : s.knots_u) e.params.push_back(real(k));
  for (double k : s.knots_v) e.params.push_back(real(k));
  // IGES order: the first (u) index varies fastest.
  for (int j = 0; j < s.count_v; ++j)
    for (int i = 0; i < s.count_u; ++i) e.params.push_back(real(s.weight(i, j)));
  for (int j = 0; j < s.count_v; ++j)
    for (int i = 0; i < s.count_u; ++i) {
      const geom::Vec3& p = s.point(i, j);
      e.params.insert(e.params.end(), {real(p.x), real(p.y), real(p.z)});
    }
  const geom::Domain du = s.domain_u(), dv = s.domain_v();
  e.params.insert(e.params.end(), {real(du.lo), real(du.hi), real(dv.lo), real(dv.hi)});
}

std::string now_stamp() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y%m%d.%H%M%S", &tm);
  return buf;
}

}  // namespace

Result<std::string> export_iges(const Document& doc, const IgesOptions& options) {
  std::vector<Entity> entities;
  std::map<ObjectId, int> level_of;  // layer id -> level number
  int next_level = 1;
  std::map<std::array<int, 3>, int> colour_entity;  // rgb percent -> entity index
  double max_coordinate = 1.0;

  for (ObjectId id : doc.ids())
    if ((*doc.get(id))["kind"] == kLayer) level_of[id] = next_level++;

  for (ObjectId id : doc.ids()) {
    const std::vector<geom::Shape> shapes = export_shapes(doc, id);  // its kind's (object_kind.h)
    if (shapes.empty()) continue;
    const ObjectKind& kind = *kind_of(doc, id);
    const json o = *doc.get(id);
    std::string label = kind.iges_label;
    if (label.empty())
      for (char c : kind.name.substr(0, 4)) label += static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    for (std::size_t k = 0; k < shapes.size(); ++k) {
      const std::string what = kind.name + " " + std::to_string(id) + (shapes.size() > 1 ? "." + std::to_string(k) : "");
      // A component edited in place (Document::patch) is checked again here: CAD gets valid NURBS or nothing.
      if (Status valid = std::visit([&](const auto& g) { return geom::validate(g, what); }, shapes[k]); !valid)
        return make_error("IGES export refused: " + valid.error().message);
      Entity e;
      if (const auto* s = std::get_if<geom::NurbsSurface>(&shapes[k])) {
        add_surface_params(e, *s);
        for (const geom::Vec3& p : s->points)
          max_coordinate = std::max({max_coordinate, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
        e.type = 128;
      } else {
        const auto& c = std::get<geom::NurbsCurve>(shapes[k]);
        add_curve_params(e, c);
        for (const geom::Vec3& p : c.points)
          max_coordinate = std::max({max_coordinate, std::abs(p.x), std::abs(p.y), std::abs(p.z)});
        e.type = 126;
      }
      e.level =
          o.contains("layer") && level_of.contains(o["layer"].get<ObjectId>()) ? level_of[o["layer"].get<ObjectId>()] : 0;
      e.label = label + std::to_string(id % 10000);
      // Colour: one 314 per distinct colour.
      if (o.contains("style")) {
        const json& c = o["style"]["colour"];
        const std::array<int, 3> rgb = {static_cast<int>(std::lround(100.0 * c[0].get<double>())),
                                        static_cast<int>(std::lround(100.0 * c[1].get<double>())),
                                        static_cast<int>(std::lround(100.0 * c[2].get<double>()))};
        auto it = colour_entity.find(rgb);
        if (it == colour_entity.end()) {
          Entity col;
          col.type = 314;
          col.params = {"314", real(rgb[0]), real(rgb[1]), real(rgb[2])};
          entities.push_back(col);
          it = colour_entity.emplace(rgb, static_cast<int>(entities.size()) - 1).first;
        }
        e.colour = -(it->second + 1);  // resolved to a DE pointer below
      }
      // Name: a 406 form 15 property.
      Entity name;
      name.type = 406;
      name.form = 15;
      name.params = {"406", "1", hollerith(o.value("name", what))};
      entities.push_back(name);
      e.properties.push_back(static_cast<int>(entities.size()) - 1);
      entities.push_back(std::move(e));
    }
  }

  // DE sequence number of entity k is 2k + 1.
  auto de = [](int k) { return 2 * k + 1; };
  std::string out;
  int seq = 0;
  out += record("Spatial Sketch IGES 5.3: NURBS curves (126) and surfaces (128), mm.", 'S', ++seq);
  const int s_count = seq;
  const std::string stamp = options.timestamp.empty() ? now_stamp() : options.timestamp;
  const std::vector<std::string> global = {hollerith(","),
                                           hollerith(";"),
                                           hollerith("Spatial Sketch"),
                                           hollerith(options.file_name),
                                           hollerith("Spatial Sketch"),
                                           hollerith("1"),
                                           "32",
                                           "38",
                                           "6",
                                           "308",
                                           "15",
                                           hollerith("Spatial Sketch"),
                                           "1.0",
                                           "2",
                                           hollerith("MM"),
                                           "1",
                                           "1.0",
                                           hollerith(stamp),
                                           "1.0E-6",
                                           real(max_coordinate),
                                           hollerith(options.author),
                                           hollerith(options.organization),
                                           "11",
                                           "0",
                                           hollerith(stamp)};
  int g_count = 0;
  for (const std::string& line : layout(global, 72)) out += record(line, 'G', ++g_count);

  // Parameter data first (to know each entity's first line and line count).
  std::vector<int> pd_start(entities.size()), pd_lines(entities.size());
  std::string pd;
  int p_seq = 0;
  for (std::size_t k = 0; k < entities.size(); ++k) {
    std::vector<std::string> params = entities[k].params;
    if (!entities[k].properties.empty()) {
      params.push_back("0");
      params.push_back(std::to_string(entities[k].properties.size()));
      for (int p : entities[k].properties) params.push_back(std::to_string(de(p)));
    }
    const std::vector<std::string> lines = layout(params, 64);
    pd_start[k] = p_seq + 1;
    pd_lines[k] = static_cast<int>(lines.size());
    for (const std::string& l : lines) {
      std::string data = l;
      data.resize(64, ' ');
      data += field8(de(static_cast<int>(k)));
      pd += record(data, 'P', ++p_seq);
    }
  }
  int d_seq = 0;
  for (std::size_t k = 0; k < entities.size(); ++k) {
    const Entity& e = entities[k];
    // Status: 406 names are physically dependent on their entity; 314 colours are definitions.
    const std::string status = e.type == 406 ? "00010000" : e.type == 314 ? "00000200" : "00000000";
    const long colour = e.colour < 0 ? -de(static_cast<int>(-e.colour - 1)) : e.colour;
    out += record(field8(e.type) + field8(pd_start[k]) + field8(0) + field8(0) + field8(e.level) + field8(0) +
                      field8(0) + field8(0) + status,
                  'D', ++d_seq);
    out += record(field8(e.type) + field8(0) + field8(colour) + field8(pd_lines[k]) + field8(e.form) + field8("") +
                      field8("") + field8(e.label) + field8(0),
                  'D', ++d_seq);
  }
  out += pd;
  char term[80];
  std::snprintf(term, sizeof term, "S%7dG%7dD%7dP%7d", s_count, g_count, d_seq, p_seq);
  out += record(term, 'T', 1);
  return out;
}

}  // namespace spatial::document
