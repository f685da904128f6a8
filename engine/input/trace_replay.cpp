#include "engine/input/trace_replay.h"

#include <cstdio>

namespace spatial::input {

void TraceReplay::deliver(const TraceSample& s, RawTrackerFrame& out, NavState& nav) {
  out.screen_frame = trace_.screen_frame;
  out.pointer = trace_.from_pointer();
  out.time_s = s.t;
  if (s.sensor == TraceSensor::Nav) {
    nav.connected = true;
    nav.translation = s.position;
    nav.rotation = {s.orientation.x, s.orientation.y, s.orientation.z};
    nav.buttons = s.buttons >> 8;
    return;
  }
  const Sensor sensor = s.sensor == TraceSensor::Head  ? Sensor::Head
                        : s.sensor == TraceSensor::Pen ? Sensor::Pen
                                                       : Sensor::Aux;
  out.readings.push_back({sensor, s.t, s.position, s.orientation, true});
  out.pen_buttons = s.buttons & 0xffu;
}

void TraceReplay::advance_to(double now, RawTrackerFrame& out, NavState& nav) {
  out.readings.clear();
  while (next_ < trace_.samples.size() && trace_.samples[next_].t <= now) deliver(trace_.samples[next_++], out, nav);
}

double TraceReplay::advance_one(RawTrackerFrame& out, NavState& nav) {
  out.readings.clear();
  if (finished()) return end_time();
  const double t = trace_.samples[next_].t;
  while (next_ < trace_.samples.size() && trace_.samples[next_].t == t) deliver(trace_.samples[next_++], out, nav);
  return t;
}

std::vector<TraceGap> find_gaps(const Trace& trace, double longer_than_s) {
  std::vector<TraceGap> gaps;
  for (std::size_t k = 1; k < trace.samples.size(); ++k) {
    const double gap = trace.samples[k].t - trace.samples[k - 1].t;
    if (gap > longer_than_s)
      gaps.push_back({k, k < trace.lines.size() ? trace.lines[k] : 0, trace.samples[k - 1].t, gap});
  }
  return gaps;
}

std::string describe_gap(const TraceGap& gap, double shortened_to_s) {
  char text[240];
  const std::string where = gap.line > 0 ? "line " + std::to_string(gap.line) : "sample " + std::to_string(gap.row + 1);
  std::snprintf(text, sizeof text, "%s: no sample for %.6g s (t = %.12g s to %.12g s)", where.c_str(), gap.length_s,
                gap.t_s, gap.t_s + gap.length_s);
  std::string out = text;
  if (shortened_to_s > 0.0) {
    std::snprintf(text, sizeof text, "; real-time replay shortens the gap to %.3g s", shortened_to_s);
    out += text;
  }
  return out;
}

GapCompressedClock::GapCompressedClock(const Trace& trace, double max_gap_s)
    : max_gap_s_(max_gap_s), gaps_(find_gaps(trace, max_gap_s)) {
  if (trace.samples.empty()) return;
  start_ = trace.samples.front().t;
  length_s_ = trace.samples.back().t - start_;
  for (const TraceGap& g : gaps_) length_s_ -= g.length_s - max_gap_s_;
}

double GapCompressedClock::trace_time(double replay_s) const {
  // removed: the trace time cut out of the gaps already passed.
  double removed = 0.0;
  for (const TraceGap& g : gaps_) {
    const double gap_start = g.t_s - start_ - removed;  // on the replay clock
    if (replay_s < gap_start + max_gap_s_) break;
    removed += g.length_s - max_gap_s_;
  }
  return start_ + replay_s + removed;
}

void TraceRecorder::record(const RawTrackerFrame& frame, const NavState* nav, double nav_time) {
  for (const SensorReading& r : frame.readings) {
    if (!r.tracked) continue;
    const TraceSensor s = r.sensor == Sensor::Head  ? TraceSensor::Head
                          : r.sensor == Sensor::Pen ? TraceSensor::Pen
                                                    : TraceSensor::Aux;
    writer_.write({r.time_s, s, r.position_mm, r.orientation, frame.pen_buttons});
  }
  if (nav && nav->connected)
    writer_.write({nav_time, TraceSensor::Nav, nav->translation,
                   glm::dquat(0.0, nav->rotation.x, nav->rotation.y, nav->rotation.z),
                   (nav->buttons << 8) | frame.pen_buttons});
}

}  // namespace spatial::input
