#pragma once
// Replay and recording of trace files (engine/input/trace.h).
//
// TraceReplay hands out a trace's samples by time: in real time every
// sample up to the frame's clock, or as fast as possible one sample time per
// frame (the frame graph then runs on the trace's virtual clock). Nav rows go
// to a NavState. TraceRecorder writes what a frame's sources delivered (before
// the guards: TrackerInput::delivered), in the same format, so a designer's
// session replays exactly, glitches included.
#include <cstddef>
#include <ostream>
#include <string>
#include <vector>

#include "engine/input/nav_device.h"
#include "engine/input/trace.h"
#include "engine/input/tracker_frame.h"

namespace spatial::input {

class TraceReplay {
 public:
  explicit TraceReplay(Trace trace) : trace_(std::move(trace)) {}

  // Every sample with t <= now (trace time) not yet delivered.
  void advance_to(double now, RawTrackerFrame& out, NavState& nav);
  // As fast as possible: the samples of the next distinct timestamp; returns
  // that time (the caller runs the frame at it).
  double advance_one(RawTrackerFrame& out, NavState& nav);
  bool finished() const { return next_ >= trace_.samples.size(); }
  bool screen_frame() const { return trace_.screen_frame; }
  double next_time() const { return finished() ? end_time() : trace_.samples[next_].t; }
  double start_time() const { return trace_.samples.empty() ? 0.0 : trace_.samples.front().t; }
  double end_time() const { return trace_.samples.empty() ? 0.0 : trace_.samples.back().t; }

 private:
  void deliver(const TraceSample& s, RawTrackerFrame& out, NavState& nav);
  Trace trace_;
  std::size_t next_ = 0;
};

// Long gaps: stretches with no sample at all (every sensor silent). Real-time
// replay shortens each gap longer than this to this length, as a live session
// would carry on after a dropout instead of waiting out the trace's clock (two
// rows at t = 0 and t = 1e7 would otherwise run for months). 2 s is far longer
// than the guards' dropout timeout (0.1 s) and the gesture classifier's
// decision time (0.7 s), so the dropout is still seen as one, and short enough
// that a replay never stalls noticeably. As fast as possible replay (--fast)
// keeps the trace's times.
inline constexpr double kLongTraceGapS = 2.0;

struct TraceGap {
  std::size_t row = 0;    // index into Trace::samples of the first sample after the gap
  int line = 0;           // that sample's line in its file (0: unknown)
  double t_s = 0.0;       // trace time of the sample before the gap
  double length_s = 0.0;  // the gap's length
};
// The gaps longer than `longer_than_s`, in order.
std::vector<TraceGap> find_gaps(const Trace& trace, double longer_than_s = kLongTraceGapS);
// "line 12: no sample for 1e+07 s (t = 3.5 s to 10000003.5 s)" and, with
// shortened_to_s > 0, "; real-time replay shortens the gap to 2 s".
std::string describe_gap(const TraceGap& gap, double shortened_to_s = 0.0);

// Real-time replay's clock: replay seconds since the first sample -> trace
// time, with each gap longer than `max_gap_s` shortened to `max_gap_s` (the
// time runs on into the gap for max_gap_s, then jumps to the next sample).
// Between gaps the trace's relative timing is kept exactly.
class GapCompressedClock {
 public:
  explicit GapCompressedClock(const Trace& trace, double max_gap_s = kLongTraceGapS);
  double trace_time(double replay_s) const;
  double replay_length_s() const { return length_s_; }  // the last sample's replay time
  const std::vector<TraceGap>& gaps() const { return gaps_; }
  double max_gap_s() const { return max_gap_s_; }

 private:
  double start_ = 0.0, length_s_ = 0.0, max_gap_s_;
  std::vector<TraceGap> gaps_;
};

class TraceRecorder {
 public:
  TraceRecorder(std::ostream& out, bool screen_frame, const std::map<std::string, std::string>& directives = {})
      : writer_(out, screen_frame, 64, directives) {}
  void record(const RawTrackerFrame& frame, const NavState* nav, double nav_time);
  void flush() { writer_.flush(); }

 private:
  TraceWriter writer_;
};

}  // namespace spatial::input
