#pragma once
// Replay and recording of trace files (engine/input/trace.h).
//
// TraceReplay hands out a trace's samples by time: in real time every
// sample up to the frame's clock, or as fast as possible one sample time per
// frame (the frame graph then runs on the trace's virtual clock). Nav rows go
// to a NavState. TraceRecorder writes what a frame's sources delivered, in
// the same format, so a designer's session replays exactly.
#include <ostream>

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

class TraceRecorder {
 public:
  TraceRecorder(std::ostream& out, bool screen_frame) : writer_(out, screen_frame) {}
  void record(const RawTrackerFrame& frame, const NavState* nav, double nav_time);
  void flush() { writer_.flush(); }

 private:
  TraceWriter writer_;
};

}  // namespace spatial::input
