#include "engine/input/trace_replay.h"

namespace spatial::input {

void TraceReplay::deliver(const TraceSample& s, RawTrackerFrame& out, NavState& nav) {
  out.screen_frame = trace_.screen_frame;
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
