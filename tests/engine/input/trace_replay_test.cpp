#include "engine/input/trace_replay.h"

#include <gtest/gtest.h>

#include <sstream>

#include "engine/input/desktop_pen.h"
#include "engine/input/pen_state.h"
#include "engine/input/tracker_source.h"

namespace spatial::input {
namespace {

const char* kTrace =
    "t,sensor,x,y,z,qw,qx,qy,qz,buttons\n"
    "0.00,head,0,0,800,1,0,0,0,0\n0.00,pen,1,2,3,1,0,0,0,0\n"
    "0.01,pen,2,2,3,1,0,0,0,1\n0.01,nav,0.5,0,0,0,0,0.25,0,256\n"
    "0.02,pen,3,2,3,1,0,0,0,1\n";

TEST(TraceReplay, RealTimeAndAsFastAsPossible) {
  auto trace = parse_trace(kTrace, "t.csv");
  ASSERT_TRUE(trace);
  TraceReplay replay(*trace);
  RawTrackerFrame frame;
  NavState nav;
  replay.advance_to(0.005, frame, nav);
  EXPECT_EQ(frame.readings.size(), 2u);
  replay.advance_to(0.015, frame, nav);
  ASSERT_EQ(frame.readings.size(), 1u);
  EXPECT_EQ(frame.pen_buttons, kPenPrimary);
  EXPECT_TRUE(nav.connected);
  EXPECT_EQ(nav.translation.x, 0.5);
  EXPECT_EQ(nav.rotation.y, 0.25);
  EXPECT_EQ(nav.buttons, 1u);
  replay.advance_to(1.0, frame, nav);
  EXPECT_TRUE(replay.finished());

  TraceReplay fast(*trace);
  std::vector<double> times;
  while (!fast.finished()) times.push_back(fast.advance_one(frame, nav));
  EXPECT_EQ(times, (std::vector<double>{0.0, 0.01, 0.02}));
}

TEST(TraceRecorder, RecordingReplaysExactly) {
  auto trace = parse_trace(kTrace, "t.csv");
  TraceReplay replay(*trace);
  std::ostringstream out;
  TraceRecorder rec(out, false);
  RawTrackerFrame frame;
  NavState nav;
  while (!replay.finished()) {
    const double t = replay.advance_one(frame, nav);
    rec.record(frame, nav.connected ? &nav : nullptr, t);
    nav.connected = false;
  }
  rec.flush();
  auto again = parse_trace(out.str(), "rec.csv");
  ASSERT_TRUE(again) << again.error().message;
  ASSERT_EQ(again->samples.size(), trace->samples.size());
  for (std::size_t k = 0; k < trace->samples.size(); ++k) {
    EXPECT_EQ(again->samples[k].t, trace->samples[k].t);
    EXPECT_EQ(again->samples[k].sensor, trace->samples[k].sensor);
    EXPECT_EQ(again->samples[k].position, trace->samples[k].position);
  }
}

// `# name: value` lines before the header reach the application that replays
// the recording (run at the desktop writes its setup so); other comments, and
// any after the header, are ignored.
TEST(TraceRecorder, DirectivesBeforeTheHeaderComeBack) {
  std::ostringstream out;
  TraceRecorder rec(out, true, {{"desktop", "600 337.5 0.75 5"}});
  rec.flush();
  out << "# after: the header\n";
  auto again = parse_trace("# a note without a name\n# Made By: hand\n" + out.str(), "rec.csv");
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_TRUE(again->screen_frame);
  ASSERT_EQ(again->directives.size(), 1u);
  EXPECT_EQ(again->directives.at("desktop"), "600 337.5 0.75 5");
}

const char* kGappy =
    "t,sensor,x,y,z,qw,qx,qy,qz,buttons\n"
    "0.0,pen,1,0,0,1,0,0,0,0\n0.5,pen,2,0,0,1,0,0,0,0\n"
    "10000000.0,pen,3,0,0,1,0,0,0,0\n10000000.25,pen,4,0,0,1,0,0,0,0\n"
    "10000003.25,head,0,0,800,1,0,0,0,0\n";

TEST(TraceGaps, LongGapsAreFoundWithTheirTimeAndLine) {
  auto trace = parse_trace(kGappy, "gappy.csv");
  ASSERT_TRUE(trace) << trace.error().message;
  const auto gaps = find_gaps(*trace);
  ASSERT_EQ(gaps.size(), 2u);  // 1e7 s and 3 s; 0.5 s and 0.25 s are no gaps
  EXPECT_EQ(gaps[0].row, 2u);
  EXPECT_EQ(gaps[0].line, 4);
  EXPECT_EQ(gaps[0].t_s, 0.5);
  EXPECT_DOUBLE_EQ(gaps[0].length_s, 1e7 - 0.5);
  EXPECT_EQ(gaps[1].line, 6);
  EXPECT_EQ(describe_gap(gaps[0], 2.0),
            "line 4: no sample for 1e+07 s (t = 0.5 s to 10000000 s); real-time replay shortens the gap to 2 s");
  EXPECT_EQ(describe_gap(gaps[1]), "line 6: no sample for 3 s (t = 10000000.25 s to 10000003.25 s)");
  Trace unnumbered = *trace;
  unnumbered.lines.clear();
  EXPECT_EQ(describe_gap(find_gaps(unnumbered)[0]).substr(0, 9), "sample 3:");
  EXPECT_TRUE(find_gaps(*trace, 1e8).empty());
}

TEST(TraceGaps, TheClockShortensLongGapsAndKeepsTheTimingAround) {
  auto trace = parse_trace(kGappy, "gappy.csv");
  ASSERT_TRUE(trace);
  const GapCompressedClock clock(*trace, 2.0);
  EXPECT_DOUBLE_EQ(clock.replay_length_s(), 0.5 + 2.0 + 0.25 + 2.0);
  EXPECT_DOUBLE_EQ(clock.trace_time(0.0), 0.0);
  EXPECT_DOUBLE_EQ(clock.trace_time(0.5), 0.5);
  EXPECT_DOUBLE_EQ(clock.trace_time(2.4), 2.4);           // into the gap: the time runs on for 2 s ...
  EXPECT_DOUBLE_EQ(clock.trace_time(2.5), 1e7);           // ... then jumps to the next sample
  EXPECT_NEAR(clock.trace_time(2.75), 1e7 + 0.25, 1e-8);  // relative timing kept after the gap
  EXPECT_NEAR(clock.trace_time(4.74), 1e7 + 2.24, 1e-8);  // the second gap, 3 s, shortened too
  EXPECT_NEAR(clock.trace_time(4.75), 1e7 + 3.25, 1e-8);
  // Without long gaps the clock is the trace's, shifted to start at 0.
  auto plain = parse_trace(kTrace, "t.csv");
  const GapCompressedClock same(*plain);
  EXPECT_EQ(same.trace_time(0.015), 0.015);
  EXPECT_TRUE(same.gaps().empty());
}

TEST(TraceGaps, RealTimeReplaySkipsALongGapAndFastReplayKeepsIt) {
  auto trace = parse_trace("t,sensor,x,y,z,qw,qx,qy,qz,buttons\n0,pen,1,0,0,1,0,0,0,0\n10000000,pen,2,0,0,1,0,0,0,0\n",
                           "two.csv");
  ASSERT_TRUE(trace);
  auto real_time = make_replay_source(*trace, false);
  ASSERT_EQ(real_time->notes().size(), 1u);
  EXPECT_NE(real_time->notes()[0].find("line 3: no sample for 1e+07 s"), std::string::npos) << real_time->notes()[0];
  EXPECT_NE(real_time->notes()[0].find("shortens the gap to 2 s"), std::string::npos);
  RawTrackerFrame frame;
  NavState nav;
  int frames = 0, lost_frames = 0;
  for (double now = 0.0; !real_time->finished() && frames < 1000; now += 0.01, ++frames) {
    real_time->poll(now, frame, nav);
    if (frame.readings.empty()) {
      ++lost_frames;
    } else {
      EXPECT_EQ(frame.readings[0].time_s, frame.time_s);
    }
  }
  EXPECT_TRUE(real_time->finished());
  EXPECT_NEAR(frames, 201, 2);   // 2 s at 100 Hz, not 1e7 s
  EXPECT_GT(lost_frames, 10);    // the dropout is still seen (> the guards' 0.1 s)
  EXPECT_EQ(frame.time_s, 1e7);  // the readings keep the trace's own times (for --record)

  auto fast = make_replay_source(*trace, true);
  EXPECT_EQ(fast->notes()[0].find("shortens"), std::string::npos);  // reported, kept
  std::vector<double> times;
  for (int k = 0; k < 10 && !fast->finished(); ++k) {
    fast->poll(0.0, frame, nav);
    times.push_back(frame.time_s);
  }
  EXPECT_EQ(times, (std::vector<double>{0.0, 0.15, 1e7}));  // the one empty frame inside the gap
}

TEST(DesktopPen, MouseOnAPlaneWheelForDepthKeysForButtons) {
  DesktopPen pen;
  RawTrackerFrame f;
  pen.update({.cursor_x = 960, .cursor_y = 540, .window_width = 1920, .window_height = 1080, .primary = true}, 0.0, f);
  ASSERT_EQ(f.readings.size(), 2u);
  EXPECT_TRUE(f.screen_frame);
  // Under the cursor as the head (900, 0, 100) sees it: on the line from the head to the screen's
  // centre, 250 mm in front of the screen.
  const glm::dvec3 head(900.0, 0.0, 100.0);
  auto under_cursor = [&](glm::dvec3 on_screen, double depth) {
    return head + (on_screen - head) * ((head.x - depth) / head.x);
  };
  EXPECT_LT(glm::distance(f.readings[0].position_mm, under_cursor({0, 0, 0}, 250.0)), 1e-9);
  EXPECT_NEAR(f.readings[0].position_mm.x, 250.0, 1e-9);
  EXPECT_EQ(f.pen_buttons, kPenPrimary);
  pen.update({.cursor_x = 1920, .cursor_y = 0, .window_width = 1920, .window_height = 1080, .wheel_notches = 3}, 0.1,
             f);
  // The top right corner, 3 notches nearer.
  EXPECT_LT(glm::distance(f.readings[0].position_mm, under_cursor({0, 1000, 750}, 280.0)), 1e-9);
  EXPECT_EQ(f.pen_buttons, 0u);
  const EyePoints e = pen.eye_points();
  EXPECT_NEAR(glm::length(e.right_mm - e.left_mm), 63.0, 1e-12);
  EXPECT_TRUE(e.tracked);
  // The nib turned 90 degrees about the pen's axis: its +Y (a ribbon's across) from screen Y to screen Z.
  pen.update({.cursor_x = 960, .cursor_y = 540, .window_width = 1920, .window_height = 1080, .nib_roll_deg = 90.0}, 0.2,
             f);
  const glm::dvec3 across = f.readings[0].orientation * glm::dvec3(0, 1, 0);
  EXPECT_NEAR(std::abs(across.z), 1.0, 1e-12);
}

// A button transition that waited behind a slow frame is stamped when it
// happened (now - its age), never before the last stamp nor after now, and the
// readings say they come from a pointer (no speed limit in the guard).
TEST(DesktopPen, AQueuedTransitionIsStampedWhenItHappened) {
  DesktopInput in{.cursor_x = 10, .cursor_y = 10, .window_width = 100, .window_height = 100};
  auto source = make_desktop_source([&] { return in; });
  RawTrackerFrame f;
  NavState nav;
  source->poll(1.0, f, nav);
  EXPECT_DOUBLE_EQ(f.time_s, 1.0);
  EXPECT_TRUE(f.pointer);
  in.primary = true;
  in.event_age_s = 0.2;  // pressed at 1.05, delivered at 1.25
  source->poll(1.25, f, nav);
  EXPECT_DOUBLE_EQ(f.time_s, 1.05);
  ASSERT_FALSE(f.readings.empty());
  EXPECT_DOUBLE_EQ(f.readings[0].time_s, 1.05);
  in.event_age_s = 1.0;  // older than the last stamp: kept in order
  source->poll(1.5, f, nav);
  EXPECT_DOUBLE_EQ(f.time_s, 1.05);
  in.event_age_s = 0.0;
  source->poll(1.75, f, nav);
  EXPECT_DOUBLE_EQ(f.time_s, 1.75);
  in.event_age_s = -3.0;  // a clock glitch: never after now
  source->poll(2.0, f, nav);
  EXPECT_DOUBLE_EQ(f.time_s, 2.0);
}

TEST(DesktopPen, KeysStandInForThe3DMouse) {
  DesktopInput keys{.cursor_x = 10, .cursor_y = 10, .window_width = 100, .window_height = 100};
  keys.nav.translation = {0.6, 0.0, 0.0};
  auto source = make_desktop_source([&] { return keys; });
  RawTrackerFrame f;
  NavState nav;
  nav.translation = {0.7, 0.0, 0.0};  // a real 3D mouse, pushed the same way: the sum is clamped
  nav.rotation = {0.0, 0.2, 0.0};
  source->poll(0.0, f, nav);
  EXPECT_DOUBLE_EQ(nav.translation.x, 1.0);
  EXPECT_DOUBLE_EQ(nav.rotation.y, 0.2);
}

// Without a 3D mouse nobody rewrites the state between frames: a held key
// gives the same deflection every frame (it did add up, frame after frame), and
// a released key gives none (the workspace kept moving).
TEST(DesktopPen, HeldKeysDoNotAddUpAndReleasedKeysStop) {
  DesktopInput keys{.cursor_x = 10, .cursor_y = 10, .window_width = 100, .window_height = 100};
  keys.nav.rotation = {0.0, 0.3, 0.0};
  auto source = make_desktop_source([&] { return keys; });
  RawTrackerFrame f;
  NavState nav;
  for (int frame = 0; frame < 5; ++frame) {
    source->poll(frame / 60.0, f, nav);
    EXPECT_DOUBLE_EQ(nav.rotation.y, 0.3) << "frame " << frame;
  }
  keys.nav.rotation = {0.0, 0.0, 0.0};
  source->poll(5 / 60.0, f, nav);
  EXPECT_DOUBLE_EQ(nav.rotation.y, 0.0);
  // A device that rewrites the state each frame still gets the keys on top.
  keys.nav.translation = {0.5, 0.0, 0.0};
  nav.translation = {0.25, 0.0, 0.0};
  source->poll(6 / 60.0, f, nav);
  EXPECT_DOUBLE_EQ(nav.translation.x, 0.75);
  nav.translation = {0.25, 0.0, 0.0};
  source->poll(7 / 60.0, f, nav);
  EXPECT_DOUBLE_EQ(nav.translation.x, 0.75);
}

}  // namespace
}  // namespace spatial::input

#include "engine/input/tracker_source.h"

namespace spatial::input {
namespace {

TEST(TrackerSpec, ParsesEachSourceAndNamesBadOnes) {
  EXPECT_EQ(parse_tracker_spec("desktop")->kind, TrackerSpec::Kind::Desktop);
  auto r = parse_tracker_spec("replay:/tmp/a.csv");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->kind, TrackerSpec::Kind::Replay);
  EXPECT_EQ(r->file, "/tmp/a.csv");
  EXPECT_EQ(parse_tracker_spec("replay-fast:x.csv")->kind, TrackerSpec::Kind::ReplayFast);
  auto d = parse_tracker_spec("dtrack:5000");
  ASSERT_TRUE(d);
  EXPECT_EQ(d->port, 5000);
  EXPECT_NE(parse_tracker_spec("dtrack:99999").error().message.find("1..65535"), std::string::npos);
  EXPECT_NE(parse_tracker_spec("replay:").error().message.find("needs a file"), std::string::npos);
  EXPECT_NE(
      parse_tracker_spec("vrpn:pen@host").error().message.find("replay:FILE, replay-fast:FILE, dtrack:PORT or desktop"),
      std::string::npos);
  EXPECT_TRUE(*parse_nav_spec("hid"));
  EXPECT_FALSE(*parse_nav_spec("none"));
  EXPECT_FALSE(parse_nav_spec("spacemouse"));
  EXPECT_NE(make_tracker_source(*parse_tracker_spec("replay:/nonexistent.csv")).error().message.find("cannot open"),
            std::string::npos);
}

}  // namespace
}  // namespace spatial::input
