#pragma once
// Trace files: everything the trackers delivered, for replay and bug reports.
//
//   # frame: screen            (optional: poses already registered)
//   t,sensor,x,y,z,qw,qx,qy,qz,buttons
//   0.000,pen,12.5,-3.0,250.0,1,0,0,0,1
//
// t in seconds, non-decreasing; sensor head, pen, aux or nav; poses in mm with
// a unit quaternion (w first) in the tracker's raw frame unless the comment
// `# frame: screen` says otherwise; for nav rows x,y,z are the translation
// axes and qx,qy,qz the rotation axes in [-1, 1] (qw ignored); buttons is a
// bitmask (bit 0 pen primary, bit 1 pen secondary, bit 2 aux primary, bits 8
// and up nav buttons). Lines starting with '#' are comments. Values are not
// judged here (NaN and huge values are kept for the sample guard to catch); a
// malformed line is an error naming its line number. Any bytes give a trace
// or an error (tests/fuzz/trace).
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <iosfwd>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/result.h"

namespace spatial::input {

enum class TraceSensor : std::uint8_t { Head, Pen, Aux, Nav };
std::string_view sensor_name(TraceSensor s);

// The directive a desktop recording carries (its value: game/app/desktop_view.h).
inline constexpr std::string_view kPointerDirective = "desktop";

struct TraceSample {
  double t = 0.0;
  TraceSensor sensor = TraceSensor::Pen;
  glm::dvec3 position{0.0};                    // mm (nav: translation axes)
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};  // (nav: x, y, z are the rotation axes)
  std::uint32_t buttons = 0;
};

struct Trace {
  bool screen_frame = false;  // `# frame: screen`
  // Other `# name: value` lines before the header (name: lower-case letters,
  // digits and '-'), for the application that recorded it: e.g. `run` at the
  // desktop writes `# desktop: ...` so a replay picks and frames as it did.
  std::map<std::string, std::string> directives;
  // Recorded from a pointer (RawTrackerFrame::pointer): `# desktop: ...` is present.
  [[nodiscard]] bool from_pointer() const { return directives.contains(std::string(kPointerDirective)); }
  std::vector<TraceSample> samples;
  std::vector<int> lines;  // each sample's line in its file (parse_trace; may be empty otherwise)
};

inline constexpr std::string_view kTraceHeader = "t,sensor,x,y,z,qw,qx,qy,qz,buttons";

Result<Trace> parse_trace(std::string_view text, const std::string& name);
Result<Trace> read_trace(const std::string& path);

// A file a recording must not replace (the trace being replayed, the document).
struct ProtectedInput {
  std::string path;
  std::string what;  // "the replayed trace", ...
};
// Refuses to record over an input: `record_path` is compared with each input
// as a file on disk (std::filesystem::equivalent when both exist, so symlinks
// and hard links count; otherwise their normalised absolute paths). The error
// names both paths. Call it before anything is opened or run.
Status check_record_target(const std::string& record_path, const std::vector<ProtectedInput>& inputs);

// Appends samples in the same format; flushes every `flush_every` samples so a
// crash loses little.
class TraceWriter {
 public:
  explicit TraceWriter(std::ostream& out, bool screen_frame = false, int flush_every = 64,
                       const std::map<std::string, std::string>& directives = {});
  void write(const TraceSample& s);
  void flush();

 private:
  std::ostream& out_;
  int flush_every_, pending_ = 0;
};

}  // namespace spatial::input
