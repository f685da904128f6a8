#include "engine/input/trace.h"

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <sstream>

namespace spatial::input {

std::string_view sensor_name(TraceSensor s) {
  switch (s) {
    case TraceSensor::Head:
      return "head";
    case TraceSensor::Pen:
      return "pen";
    case TraceSensor::Aux:
      return "aux";
    case TraceSensor::Nav:
      return "nav";
  }
  return "?";
}

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t' || s.front() == '\r')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

bool parse_double(std::string_view field, double& out) {
  const std::string s(trim(field));
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

}  // namespace

Result<Trace> parse_trace(std::string_view text, const std::string& name) {
  Trace trace;
  bool header = false;
  int line_no = 0;
  double last_t = -1e300;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find('\n', pos), text.size());
    const std::string_view line = trim(text.substr(pos, end - pos));
    pos = end + 1;
    ++line_no;
    auto error = [&](const std::string& what) {
      return make_error(name + ":" + std::to_string(line_no) + ": " + what);
    };
    if (line.empty()) continue;
    if (line.front() == '#') {
      std::string_view c = trim(line.substr(1));
      if (c.starts_with("frame:")) {
        const std::string_view f = trim(c.substr(6));
        if (f == "screen")
          trace.screen_frame = true;
        else if (f != "tracker" && f != "raw")
          return error("unknown frame '" + std::string(f) + "' (screen or tracker)");
      } else if (const std::size_t colon = c.find(':'); !header && colon != std::string_view::npos && colon > 0) {
        const std::string_view key = c.substr(0, colon);
        const bool named = std::all_of(key.begin(), key.end(), [](char ch) {
          return (ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '-';
        });
        if (named) trace.directives[std::string(key)] = std::string(trim(c.substr(colon + 1)));
      }
      continue;
    }
    if (!header) {
      std::string compact;
      for (char ch : line)
        if (ch != ' ' && ch != '\t') compact += ch;
      if (compact != kTraceHeader) return error("expected the header '" + std::string(kTraceHeader) + "'");
      header = true;
      continue;
    }
    std::vector<std::string_view> f;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= line.size(); ++i)
      if (i == line.size() || line[i] == ',') {
        f.push_back(trim(line.substr(start, i - start)));
        start = i + 1;
      }
    if (f.size() != 10)
      return error(std::to_string(f.size()) + " fields, expected 10 (" + std::string(kTraceHeader) + ")");
    TraceSample s;
    if (!parse_double(f[0], s.t)) return error("t is not a number ('" + std::string(f[0]) + "')");
    if (!std::isfinite(s.t)) return error("t is not finite");
    if (s.t < last_t) return error("t goes backwards (" + std::string(f[0]) + " after an earlier, larger time)");
    last_t = s.t;
    if (f[1] == "head")
      s.sensor = TraceSensor::Head;
    else if (f[1] == "pen")
      s.sensor = TraceSensor::Pen;
    else if (f[1] == "aux")
      s.sensor = TraceSensor::Aux;
    else if (f[1] == "nav")
      s.sensor = TraceSensor::Nav;
    else
      return error("unknown sensor '" + std::string(f[1]) + "' (head, pen, aux or nav)");
    double v[7];
    static constexpr const char* kNames[] = {"x", "y", "z", "qw", "qx", "qy", "qz"};
    for (int k = 0; k < 7; ++k)
      if (!parse_double(f[static_cast<std::size_t>(k + 2)], v[k]))
        return error(std::string(kNames[k]) + " is not a number ('" + std::string(f[static_cast<std::size_t>(k + 2)]) +
                     "')");
    s.position = {v[0], v[1], v[2]};
    s.orientation = glm::dquat(v[3], v[4], v[5], v[6]);
    unsigned long long buttons = 0;
    const std::string_view b = f[9];
    const auto [ptr, ec] = std::from_chars(b.data(), b.data() + b.size(), buttons);
    if (ec != std::errc() || ptr != b.data() + b.size() || buttons > 0xffffffffull)
      return error("buttons is not a non-negative integer bitmask ('" + std::string(b) + "')");
    s.buttons = static_cast<std::uint32_t>(buttons);
    trace.samples.push_back(s);
    trace.lines.push_back(line_no);
  }
  if (!header) return make_error(name + ": no header line '" + std::string(kTraceHeader) + "'");
  return trace;
}

Result<Trace> read_trace(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error("cannot open '" + path + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return parse_trace(buffer.str(), path);
}

Status check_record_target(const std::string& record_path, const std::vector<ProtectedInput>& inputs) {
  namespace fs = std::filesystem;
  for (const ProtectedInput& in : inputs) {
    if (in.path.empty()) continue;
    std::error_code ec1, ec2;
    bool same = false;
    if (fs::exists(record_path, ec1) && fs::exists(in.path, ec2)) {
      std::error_code ec;
      same = fs::equivalent(record_path, in.path, ec) && !ec;
    } else {
      // Not both there (yet): the same path, spelled differently, is still the same file.
      std::error_code ea, eb;
      const fs::path a = fs::weakly_canonical(fs::absolute(record_path, ea), ea);
      const fs::path b = fs::weakly_canonical(fs::absolute(in.path, eb), eb);
      same = !ea && !eb && a == b;
    }
    if (same)
      return make_error("--record '" + record_path + "' is " + in.what + " '" + in.path +
                        "' (the same file): recording would replace it; record to another file");
  }
  return {};
}

TraceWriter::TraceWriter(std::ostream& out, bool screen_frame, int flush_every,
                         const std::map<std::string, std::string>& directives)
    : out_(out), flush_every_(flush_every) {
  if (screen_frame) out_ << "# frame: screen\n";
  for (const auto& [name, value] : directives) out_ << "# " << name << ": " << value << '\n';
  out_ << kTraceHeader << '\n';
}

void TraceWriter::write(const TraceSample& s) {
  char line[320];
  std::snprintf(line, sizeof line, "%.17g,%s,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%u\n", s.t,
                std::string(sensor_name(s.sensor)).c_str(), s.position.x, s.position.y, s.position.z, s.orientation.w,
                s.orientation.x, s.orientation.y, s.orientation.z, s.buttons);
  out_ << line;
  if (++pending_ >= flush_every_) flush();
}

void TraceWriter::flush() {
  out_.flush();
  pending_ = 0;
}

}  // namespace spatial::input
