#pragma once
// Tracker sources and the input phase's systems.
//
// A source is chosen explicitly, never switched automatically:
//   --tracker replay:FILE | replay-fast:FILE | dtrack:PORT | desktop
//   --nav hid | none
// TrackerInputSystem (phase Input) polls the source into RawTrackerFrame,
// passing every reading through a per-sensor SampleGuard: NaN, non-unit
// quaternions and jumps faster than a hand never reach the registration
// phase, and a sensor with no good sample for the dropout timeout is
// reported untracked (so a stroke ends cleanly where tracking was lost).
// That timeout runs on the frame's time, which every source stamps on every
// poll, also when nothing arrived (a silent or garbled network stream).
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/result.h"
#include "engine/frame/frame_graph.h"
#include "engine/input/desktop_pen.h"
#include "engine/input/nav_device.h"
#include "engine/input/sample_guard.h"
#include "engine/input/trace_replay.h"
#include "engine/input/tracker_frame.h"

namespace spatial::input {

// What a source has seen of its stream so far (a network tracker's
// datagrams); all zero for sources without one.
struct SourceStatus {
  std::uint64_t received = 0;   // datagrams read, good or not
  std::uint64_t malformed = 0;  // of them, the ones that did not parse
  std::string last_error;       // the newest parse error (empty: none)
  double last_good_s = -1.0;    // frame clock of the newest good datagram (-1: none yet)
  bool streams = false;         // a stream that can go silent (DTrack)
};

class DTrackReceiver;

class TrackerSource {
 public:
  virtual ~TrackerSource() = default;
  // Fills `out` with the readings that arrived by `now` (frame clock, s).
  virtual void poll(double now, RawTrackerFrame& out, NavState& nav) = 0;
  // For replay: no more samples.
  virtual bool finished() const { return false; }
  // As fast as possible: the time of the next frame to run (replay-fast only).
  virtual bool drives_clock() const { return false; }
  virtual std::string describe() const = 0;
  // Counters for the application to report (SourceProblemReporter).
  virtual SourceStatus status() const { return {}; }
  // What to tell the user before the first frame (a replay's long gaps).
  virtual std::vector<std::string> notes() const { return {}; }
};

// Turns a source's status into messages for the log and the HUD, rate
// limited: malformed datagrams at most once every `interval_s` (the count
// since the last message, the total and the newest error; the first one at
// once), and once per silence when a stream has delivered nothing good for
// `silent_after_s` (the guards have already made the head and pen untracked).
class SourceProblemReporter {
 public:
  explicit SourceProblemReporter(std::string source_name, double interval_s = 5.0, double silent_after_s = 1.0)
      : name_(std::move(source_name)), interval_s_(interval_s), silent_after_s_(silent_after_s) {}
  // Call once a frame; returns the messages to show now (usually none).
  std::vector<std::string> update(const SourceStatus& status, double now_s);

 private:
  std::string name_;
  double interval_s_, silent_after_s_;
  std::uint64_t malformed_reported_ = 0;
  double last_report_s_ = 0.0;
  bool reported_once_ = false;
  bool silent_reported_ = false;
  double first_update_s_ = -1.0;
};

struct TrackerSpec {
  enum class Kind { Replay, ReplayFast, DTrack, Desktop } kind = Kind::Desktop;
  std::string file;
  std::uint16_t port = 0;
};
// Parses the --tracker value; errors say what is accepted.
Result<TrackerSpec> parse_tracker_spec(std::string_view text);
Result<bool> parse_nav_spec(std::string_view text);  // true: hid

// Replay of a trace file in real time (the frame clock is the trace's clock,
// shifted so the first sample is at 0, with every gap longer than
// `max_gap_s` shortened to it: GapCompressedClock) or as fast as possible
// (one frame per sample time; gaps are kept). notes() names the long gaps.
std::unique_ptr<TrackerSource> make_replay_source(Trace trace, bool as_fast_as_possible,
                                                  double max_gap_s = kLongTraceGapS);
// DTrack bodies: id 0 head, 1 pen, 2 aux unless mapped otherwise.
Result<std::unique_ptr<TrackerSource>> make_dtrack_source(std::uint16_t port,
                                                          std::array<int, 3> head_pen_aux = {0, 1, 2});
// The same on a receiver already open (tests open one on a free port).
std::unique_ptr<TrackerSource> make_dtrack_source(DTrackReceiver receiver, std::array<int, 3> head_pen_aux = {0, 1, 2});
// Desktop: `input` is asked for the window's mouse state every frame.
std::unique_ptr<TrackerSource> make_desktop_source(std::function<DesktopInput()> input, DesktopPenOptions options = {});
Result<std::unique_ptr<TrackerSource>> make_tracker_source(const TrackerSpec& spec);

// The source and the guards; a resource.
struct TrackerInput {
  static constexpr std::string_view kTypeName = "input.TrackerInput";
  std::shared_ptr<TrackerSource> source;
  std::shared_ptr<NavDevice> nav;  // null: --nav none (replayed nav rows still arrive)
  int rejected = 0;                // readings dropped by the guards so far
  // This frame's readings as the source delivered them, before the guards:
  // what --record writes, so a recording keeps the glitches a bug report is about.
  RawTrackerFrame delivered;
};

// The 3D mouse's state this frame; a resource.
struct NavInput {
  static constexpr std::string_view kTypeName = "input.NavInput";
  NavState state;
};

struct TrackerInputSystem {
  static constexpr std::string_view kName = "input.tracker";
  static constexpr frame::Phase kPhase = frame::Phase::Input;
  // Polls the sources: the desktop's window events (GLFW: main thread only), DTrack's socket, hidapi.
  static constexpr frame::ThreadAffinity kThread = frame::ThreadAffinity::Main;
  using Reads = frame::TypeList<>;
  using Writes = frame::TypeList<TrackerInput, RawTrackerFrame, NavInput>;

  void run(frame::Context<TrackerInputSystem>& ctx);

 private:
  std::array<SampleGuard, 3> guards_{SampleGuard{}, SampleGuard{}, SampleGuard{}};
  std::array<bool, 3> lost_reported_{};
};

// Adds the system and its resources (the source must be set in TrackerInput).
void install_tracker_input(frame::FrameGraphBuilder& graph, frame::Resources& resources,
                           std::shared_ptr<TrackerSource> source, std::shared_ptr<NavDevice> nav = nullptr);

}  // namespace spatial::input
