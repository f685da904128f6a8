// `spatial-sketch nurbs eval FILE.json`: evaluates curves and surfaces given
// as JSON, for checking the kernel against an independent implementation.
//
// Input:  {"curves":[{"degree":p,"knots":[...],"points":[[x,y,z],...],"weights":[...],"params":[u,...]}],
//          "surfaces":[{"degree_u":p,"degree_v":q,"knots_u":[...],"knots_v":[...],
//                       "points":[[[x,y,z],...],...],"weights":[[...],...],"params":[[u,v],...]}]}
// Output: {"curves":[{"points":[...],"d1":[...],"d2":[...]}],"surfaces":[{"points":[...],"du":[...],"dv":[...]}]}
// Every number is printed with %.17g (round trip). Bad input names the item
// (e.g. "curves[1].knots decrease at index 4") and exits with 1.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "engine/cli/subcommand.h"
#include "engine/core/json_text.h"
#include "engine/core/format.h"
#include "engine/geom/nurbs_curve.h"
#include "engine/geom/nurbs_surface.h"

namespace spatial::geom {
namespace {

using nlohmann::json;

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] void fail(const std::string& what) { throw InputError(what); }

double number(const json& j, const std::string& path) {
  if (j.is_number()) {
    const double v = j.get<double>();
    if (!std::isfinite(v)) fail(path + " is not a finite number");
    return v;
  }
  if (j.is_string()) fail(path + " is not a finite number (got the string \"" + j.get<std::string>() + "\")");
  fail(path + " must be a number, got " + std::string(j.type_name()));
}

const json& array(const json& j, const std::string& path, std::size_t exact = 0) {
  if (!j.is_array()) fail(path + " must be an array, got " + std::string(j.type_name()));
  if (exact != 0 && j.size() != exact)
    fail(path + " must have " + std::to_string(exact) + " entries, got " + std::to_string(j.size()));
  return j;
}

const json& member(const json& obj, const char* key, const std::string& path) {
  if (!obj.is_object()) fail(path + " must be an object");
  const auto it = obj.find(key);
  if (it == obj.end()) fail(path + "." + key + " is missing");
  return *it;
}

int degree(const json& obj, const char* key, const std::string& path) {
  const json& d = member(obj, key, path);
  if (!d.is_number_integer()) fail(path + "." + key + " must be an integer");
  const auto v = d.get<long long>();
  if (v < 1 || v > 15) fail(path + "." + key + " = " + std::to_string(v) + " is outside 1..15");
  return static_cast<int>(v);
}

std::vector<double> numbers(const json& j, const std::string& path) {
  std::vector<double> out;
  array(j, path);
  for (std::size_t i = 0; i < j.size(); ++i) out.push_back(number(j[i], path + "[" + std::to_string(i) + "]"));
  return out;
}

Vec3 point3(const json& j, const std::string& path) {
  array(j, path, 3);
  return {number(j[0], path + "[0]"), number(j[1], path + "[1]"), number(j[2], path + "[2]")};
}

std::vector<double> weights(const json& obj, std::size_t count, const std::string& path) {
  const auto it = obj.find("weights");
  if (it == obj.end() || it->is_null()) return {};
  std::vector<double> w = numbers(*it, path + ".weights");
  if (w.size() != count)
    fail(path + ".weights has " + std::to_string(w.size()) + " entries for " + std::to_string(count) + " points");
  for (std::size_t i = 0; i < w.size(); ++i)
    if (!(w[i] > 0.0)) fail(path + ".weights[" + std::to_string(i) + "] = " + format_number(w[i]) + " is not positive");
  return w;
}

// Parameters must lie in the domain; a relative 1e-14 of slack absorbs
// rounding in values meant to be the ends.
double parameter(const json& j, const std::string& path, Domain d) {
  const double t = number(j, path);
  const double slack = 1e-14 * (std::abs(d.lo) + std::abs(d.hi) + (d.hi - d.lo));
  if (t < d.lo - slack || t > d.hi + slack) {
    std::ostringstream o;
    o.precision(17);
    o << path << " = " << t << " is outside the domain [" << d.lo << ", " << d.hi << "]";
    fail(o.str());
  }
  return std::clamp(t, d.lo, d.hi);
}

class JsonWriter {
 public:
  explicit JsonWriter(std::ostream& out) : out_(out) {}
  void number(double v) {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    out_ << buf;
  }
  void vec(const Vec3& v) {
    out_ << '[';
    number(v.x), out_ << ',', number(v.y), out_ << ',', number(v.z);
    out_ << ']';
  }
  void vecs(const char* key, const std::vector<Vec3>& list, bool last = false) {
    out_ << '"' << key << "\":[";
    for (std::size_t i = 0; i < list.size(); ++i) {
      if (i) out_ << ',';
      vec(list[i]);
    }
    out_ << ']' << (last ? "" : ",");
  }
  std::ostream& raw() { return out_; }

 private:
  std::ostream& out_;
};

struct CurveResult {
  std::vector<Vec3> points, d1, d2;
};
struct SurfaceResult {
  std::vector<Vec3> points, du, dv;
};

CurveResult eval_curve(const json& j, const std::string& path) {
  NurbsCurve c;
  c.degree = degree(j, "degree", path);
  c.knots = numbers(member(j, "knots", path), path + ".knots");
  const json& pts = array(member(j, "points", path), path + ".points");
  for (std::size_t i = 0; i < pts.size(); ++i)
    c.points.push_back(point3(pts[i], path + ".points[" + std::to_string(i) + "]"));
  c.weights = weights(j, c.points.size(), path);
  if (Status s = validate(c, path); !s) fail(s.error().message);
  CurveResult r;
  const json& params = array(member(j, "params", path), path + ".params");
  for (std::size_t k = 0; k < params.size(); ++k) {
    const double u = parameter(params[k], path + ".params[" + std::to_string(k) + "]", c.domain());
    const CurveDerivatives d = derivatives(c, u);
    r.points.push_back(d.point), r.d1.push_back(d.d1), r.d2.push_back(d.d2);
  }
  return r;
}

SurfaceResult eval_surface(const json& j, const std::string& path) {
  NurbsSurface s;
  s.degree_u = degree(j, "degree_u", path);
  s.degree_v = degree(j, "degree_v", path);
  s.knots_u = numbers(member(j, "knots_u", path), path + ".knots_u");
  s.knots_v = numbers(member(j, "knots_v", path), path + ".knots_v");
  const json& rows = array(member(j, "points", path), path + ".points");
  if (rows.empty()) fail(path + ".points is empty");
  s.count_u = static_cast<int>(rows.size());
  s.count_v = static_cast<int>(array(rows[0], path + ".points[0]").size());
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const std::string row_path = path + ".points[" + std::to_string(i) + "]";
    array(rows[i], row_path, static_cast<std::size_t>(s.count_v));
    for (std::size_t k = 0; k < rows[i].size(); ++k)
      s.points.push_back(point3(rows[i][k], row_path + "[" + std::to_string(k) + "]"));
  }
  if (const auto it = j.find("weights"); it != j.end() && !it->is_null()) {
    const std::string wp = path + ".weights";
    array(*it, wp, rows.size());
    for (std::size_t i = 0; i < it->size(); ++i) {
      const std::string row_path = wp + "[" + std::to_string(i) + "]";
      const json& row = array((*it)[i], row_path, static_cast<std::size_t>(s.count_v));
      for (std::size_t k = 0; k < row.size(); ++k) {
        const double w = number(row[k], row_path + "[" + std::to_string(k) + "]");
        if (!(w > 0.0)) fail(row_path + "[" + std::to_string(k) + "] = " + format_number(w) + " is not positive");
        s.weights.push_back(w);
      }
    }
  }
  if (Status st = validate(s, path); !st) fail(st.error().message);
  SurfaceResult r;
  const json& params = array(member(j, "params", path), path + ".params");
  for (std::size_t k = 0; k < params.size(); ++k) {
    const std::string pp = path + ".params[" + std::to_string(k) + "]";
    array(params[k], pp, 2);
    const double u = parameter(params[k][0], pp + "[0]", s.domain_u());
    const double v = parameter(params[k][1], pp + "[1]", s.domain_v());
    const SurfaceDerivatives d = derivatives(s, u, v);
    r.points.push_back(d.point), r.du.push_back(d.du), r.dv.push_back(d.dv);
  }
  return r;
}

class NurbsCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.require_subcommand(1);
    eval_ = app.add_subcommand("eval", "Evaluate curves and surfaces from a JSON file; prints JSON (%.17g)");
    eval_->add_option("FILE", file_, "Input JSON ('-' for standard input)")->required();
  }

  int run() override {
    std::string text;
    if (file_ == "-") {
      text.assign(std::istreambuf_iterator<char>(std::cin), {});
    } else {
      std::ifstream in(file_, std::ios::binary);
      if (!in) return report("cannot open '" + file_ + "'");
      text.assign(std::istreambuf_iterator<char>(in), {});
    }
    auto parsed = core::parse_json_text(text, "'" + file_ + "'");
    if (!parsed) return report(parsed.error().message);
    const json& doc = *parsed;
    std::vector<CurveResult> curves;
    std::vector<SurfaceResult> surfaces;
    try {
      if (!doc.is_object()) fail("the top level must be an object with \"curves\" and/or \"surfaces\"");
      if (auto it = doc.find("curves"); it != doc.end())
        for (std::size_t i = 0; i < array(*it, "curves").size(); ++i)
          curves.push_back(eval_curve((*it)[i], "curves[" + std::to_string(i) + "]"));
      if (auto it = doc.find("surfaces"); it != doc.end())
        for (std::size_t i = 0; i < array(*it, "surfaces").size(); ++i)
          surfaces.push_back(eval_surface((*it)[i], "surfaces[" + std::to_string(i) + "]"));
    } catch (const InputError& e) {
      return report(e.what());
    }
    std::ostringstream buffer;
    // Results that overflowed (weights or coordinates near the double range) are refused, never printed as
    // inf or nan, which are not JSON.
    const auto finite = [](const std::vector<Vec3>& v) {
      return std::all_of(v.begin(), v.end(), [](const Vec3& p) { return std::isfinite(p.x + p.y + p.z); });
    };
    for (std::size_t i = 0; i < curves.size(); ++i)
      if (!finite(curves[i].points) || !finite(curves[i].d1) || !finite(curves[i].d2))
        return report("curves[" + std::to_string(i) + "] evaluates to values beyond the double range (inf or nan)");
    for (std::size_t i = 0; i < surfaces.size(); ++i)
      if (!finite(surfaces[i].points) || !finite(surfaces[i].du) || !finite(surfaces[i].dv))
        return report("surfaces[" + std::to_string(i) + "] evaluates to values beyond the double range (inf or nan)");
    JsonWriter w(buffer);
    buffer << "{\"curves\":[";
    for (std::size_t i = 0; i < curves.size(); ++i) {
      buffer << (i ? ",{" : "{");
      w.vecs("points", curves[i].points), w.vecs("d1", curves[i].d1), w.vecs("d2", curves[i].d2, true);
      buffer << '}';
    }
    buffer << "],\"surfaces\":[";
    for (std::size_t i = 0; i < surfaces.size(); ++i) {
      buffer << (i ? ",{" : "{");
      w.vecs("points", surfaces[i].points), w.vecs("du", surfaces[i].du), w.vecs("dv", surfaces[i].dv, true);
      buffer << '}';
    }
    buffer << "]}\n";
    std::cout << buffer.str();
    std::cout.flush();
    return std::cout ? cli::kExitOk : cli::kExitFailure;
  }

 private:
  int report(const std::string& message) {
    std::cerr << "spatial-sketch nurbs eval: error: " << message << "\n";
    return cli::kExitFailure;
  }

  CLI::App* eval_ = nullptr;
  std::string file_;
};

}  // namespace
}  // namespace spatial::geom

SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "nurbs",
                            "NURBS kernel tools (eval: evaluate curves and surfaces from JSON)",
                            spatial::geom::NurbsCommand)
