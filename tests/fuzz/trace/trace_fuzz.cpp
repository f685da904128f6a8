// libFuzzer target for the trace CSV parser (engine/input/trace.h): any bytes
// (a trace from a bug report) must give a trace or an error naming its line,
// never a crash, a hang or undefined behaviour. What parses is then replayed
// both ways (real time with the long gaps shortened, and as fast as
// possible), judged by the sample guard and written back, as `replay
// --record` would.
// Built with clang 14 (-fsanitize=fuzzer,address,undefined) and run by ctest
// from the seed corpus in corpus/ (real traces and edge cases).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <string_view>

#include "engine/input/sample_guard.h"
#include "engine/input/trace.h"
#include "engine/input/trace_replay.h"

using namespace spatial::input;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  auto trace = parse_trace(std::string_view(reinterpret_cast<const char*>(data), size), "fuzz.csv");
  if (!trace) {
    if (trace.error().message.rfind("fuzz.csv", 0) != 0) std::abort();  // errors name the file
    return 0;
  }
  if (trace->lines.size() != trace->samples.size()) std::abort();
  for (std::size_t k = 1; k < trace->samples.size(); ++k)
    if (!(trace->samples[k].t >= trace->samples[k - 1].t)) std::abort();  // finite, non-decreasing

  // Gaps and the real-time clock.
  for (const TraceGap& g : find_gaps(*trace)) (void)describe_gap(g, kLongTraceGapS);
  const GapCompressedClock clock(*trace);
  RawTrackerFrame frame;
  NavState nav;
  TraceReplay real_time(*trace);
  const double length = clock.replay_length_s();
  for (int k = 0; k <= 8; ++k) {
    const double now = std::isfinite(length) ? length * k / 8.0 : double(k);
    real_time.advance_to(clock.trace_time(now), frame, nav);
  }
  // As fast as possible, through the guards, recorded.
  std::ostringstream out;
  TraceRecorder recorder(out, trace->screen_frame);
  TraceReplay fast(*trace);
  SampleGuard guards[3];
  for (int frames = 0; !fast.finished() && frames < 100000; ++frames) {
    const double t = fast.advance_one(frame, nav);
    for (const SensorReading& r : frame.readings)
      (void)guards[static_cast<int>(r.sensor)].check(r.time_s, r.position_mm, r.orientation);
    recorder.record(frame, nav.connected ? &nav : nullptr, t);
  }
  recorder.flush();
  (void)parse_trace(out.str(), "recorded.csv");
  return 0;
}
