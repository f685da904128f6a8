#include "engine/input/tracker_source.h"

#include <algorithm>
#include <charconv>
#include <cstdio>

#include "engine/input/dtrack.h"

namespace spatial::input {

Result<TrackerSpec> parse_tracker_spec(std::string_view text) {
  TrackerSpec s;
  auto after = [&](std::string_view prefix) { return text.substr(prefix.size()); };
  if (text == "desktop") return s;
  if (text.starts_with("replay:") || text.starts_with("replay-fast:")) {
    s.kind = text.starts_with("replay:") ? TrackerSpec::Kind::Replay : TrackerSpec::Kind::ReplayFast;
    s.file = std::string(after(s.kind == TrackerSpec::Kind::Replay ? "replay:" : "replay-fast:"));
    if (s.file.empty()) return make_error("--tracker replay: needs a file (replay:FILE)");
    return s;
  }
  if (text.starts_with("dtrack:")) {
    const std::string_view p = after("dtrack:");
    unsigned port = 0;
    const auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), port);
    if (ec != std::errc() || ptr != p.data() + p.size() || port == 0 || port > 65535)
      return make_error("--tracker dtrack: needs a UDP port 1..65535 (dtrack:PORT), got '" + std::string(p) + "'");
    s.kind = TrackerSpec::Kind::DTrack;
    s.port = static_cast<std::uint16_t>(port);
    return s;
  }
  return make_error("--tracker must be replay:FILE, replay-fast:FILE, dtrack:PORT or desktop, got '" +
                    std::string(text) + "'");
}

Result<bool> parse_nav_spec(std::string_view text) {
  if (text == "hid") return true;
  if (text == "none") return false;
  return make_error("--nav must be hid or none, got '" + std::string(text) + "'");
}

namespace {

class ReplaySource final : public TrackerSource {
 public:
  ReplaySource(Trace trace, bool fast, double max_gap_s)
      : clock_(trace, max_gap_s), replay_(std::move(trace)), fast_(fast) {}
  void poll(double now, RawTrackerFrame& out, NavState& nav) override {
    if (!fast_) {
      // The trace's clock, with its long gaps shortened (GapCompressedClock).
      const double t = clock_.trace_time(now);
      out.screen_frame = replay_.screen_frame();
      replay_.advance_to(t, out, nav);
      out.time_s = t;
      return;
    }
    // As fast as possible, but a gap in the trace longer than a dropout gets
    // one empty frame inside it, so the dropout is seen as it would be live.
    out.screen_frame = replay_.screen_frame();
    if (started_ && !replay_.finished() && replay_.next_time() - last_t_ > kGapFrameAfter && !gap_frame_) {
      out.readings.clear();
      out.time_s = last_t_ + kGapFrameAfter;
      gap_frame_ = true;
      return;
    }
    gap_frame_ = false;
    started_ = true;
    last_t_ = replay_.advance_one(out, nav);
    out.time_s = last_t_;
  }
  bool finished() const override { return replay_.finished(); }
  bool drives_clock() const override { return fast_; }
  std::string describe() const override {
    return fast_ ? "trace replay (as fast as possible)" : "trace replay (real time)";
  }
  std::vector<std::string> notes() const override {
    std::vector<std::string> notes;
    for (const TraceGap& g : clock_.gaps()) notes.push_back(describe_gap(g, fast_ ? 0.0 : clock_.max_gap_s()));
    return notes;
  }

 private:
  static constexpr double kGapFrameAfter = 0.15;  // > the guards' dropout timeout (0.1 s)
  GapCompressedClock clock_;
  TraceReplay replay_;
  bool fast_;
  double last_t_ = 0.0;
  bool gap_frame_ = false, started_ = false;
};

class DTrackSource final : public TrackerSource {
 public:
  DTrackSource(DTrackReceiver rx, std::array<int, 3> ids) : rx_(std::move(rx)), ids_(ids) { status_.streams = true; }
  void poll(double now, RawTrackerFrame& out, NavState&) override {
    // Stamped first: with nothing (good) arriving, the guards' dropout timeout
    // must still run on, so a silent or garbled stream goes untracked.
    out.readings.clear();
    out.screen_frame = false;
    out.time_s = now;
    DTrackBatch got = rx_.receive_all(0);
    status_.received += static_cast<std::uint64_t>(got.datagrams);
    status_.malformed += static_cast<std::uint64_t>(got.malformed);
    if (!got.last_error.empty()) status_.last_error = std::move(got.last_error);
    if (!got.newest) return;
    status_.last_good_s = now;
    for (const DTrackBody& b : got.newest->bodies)
      for (int k = 0; k < 3; ++k)
        if (b.id == ids_[static_cast<std::size_t>(k)])
          out.readings.push_back({static_cast<Sensor>(k), now, b.position_mm, b.orientation, b.tracked()});
  }
  std::string describe() const override { return "ART DTrack on UDP port " + std::to_string(rx_.port()); }
  SourceStatus status() const override { return status_; }

 private:
  DTrackReceiver rx_;
  std::array<int, 3> ids_;
  SourceStatus status_;
};

class DesktopSource final : public TrackerSource {
 public:
  DesktopSource(std::function<DesktopInput()> input, DesktopPenOptions o) : input_(std::move(input)), pen_(o) {}
  void poll(double now, RawTrackerFrame& out, NavState& nav) override {
    const DesktopInput in = input_();
    // Stamped when its button transition happened (a queued one came late),
    // never before the last stamp (times never go back) nor after now.
    const double at = std::clamp(now - std::max(in.event_age_s, 0.0), std::min(last_stamp_, now), now);
    last_stamp_ = at;
    pen_.update(in, at, out);
    // The keys are added to the 3D mouse's state, not to what they added last
    // frame: without a device nobody rewrites `nav`, and adding to it again
    // would keep the workspace moving after the key is released.
    const bool rewritten = !(nav.translation == written_.translation && nav.rotation == written_.rotation &&
                             nav.buttons == written_.buttons);
    if (rewritten) device_ = nav;
    nav = device_;
    auto add = [](glm::dvec3& a, const glm::dvec3& b) { a = glm::clamp(a + b, glm::dvec3(-1.0), glm::dvec3(1.0)); };
    add(nav.translation, in.nav.translation);
    add(nav.rotation, in.nav.rotation);
    nav.buttons |= in.nav.buttons;
    written_ = nav;
  }
  std::string describe() const override { return "desktop mouse (pen on a plane in front of the screen)"; }

 private:
  std::function<DesktopInput()> input_;
  DesktopPen pen_;
  NavState device_{}, written_{};  // the device's part of the state, and what this source made of it
  double last_stamp_ = -1e300;
};

}  // namespace

std::unique_ptr<TrackerSource> make_replay_source(Trace trace, bool fast, double max_gap_s) {
  return std::make_unique<ReplaySource>(std::move(trace), fast, max_gap_s);
}

Result<std::unique_ptr<TrackerSource>> make_dtrack_source(std::uint16_t port, std::array<int, 3> ids) {
  auto rx = DTrackReceiver::open(port);
  if (!rx) return rx.error();
  return make_dtrack_source(std::move(*rx), ids);
}

std::unique_ptr<TrackerSource> make_dtrack_source(DTrackReceiver receiver, std::array<int, 3> ids) {
  return std::make_unique<DTrackSource>(std::move(receiver), ids);
}

std::vector<std::string> SourceProblemReporter::update(const SourceStatus& status, double now_s) {
  std::vector<std::string> messages;
  if (first_update_s_ < 0.0) first_update_s_ = now_s;
  // Malformed datagrams: the first at once, then at most one message per interval.
  if (status.malformed > malformed_reported_ && (!reported_once_ || now_s - last_report_s_ >= interval_s_)) {
    const std::uint64_t fresh = status.malformed - malformed_reported_;
    char head[160];
    std::snprintf(head, sizeof head, "%s: %llu malformed datagram(s)", name_.c_str(),
                  static_cast<unsigned long long>(fresh));
    std::string text = head;
    if (reported_once_) {
      std::snprintf(head, sizeof head, " in the last %.0f s (%llu in all)", now_s - last_report_s_,
                    static_cast<unsigned long long>(status.malformed));
      text += head;
    }
    if (!status.last_error.empty()) text += "; the newest: " + status.last_error;
    messages.push_back(std::move(text));
    malformed_reported_ = status.malformed;
    last_report_s_ = now_s;
    reported_once_ = true;
  }
  // Silence: once per quiet stretch (the guards report the sensors untracked after 0.1 s).
  if (status.streams) {
    const double since = status.last_good_s >= 0.0 ? status.last_good_s : first_update_s_;
    if (now_s - since > silent_after_s_) {
      if (!silent_reported_) {
        char text[200];
        std::snprintf(text, sizeof text, "%s: %s for %.1f s: head and pen untracked", name_.c_str(),
                      status.last_good_s >= 0.0 ? "no good datagram" : "no good datagram yet", now_s - since);
        messages.emplace_back(text);
        silent_reported_ = true;
      }
    } else if (silent_reported_ && status.last_good_s >= 0.0) {
      messages.push_back(name_ + ": datagrams arrive again");
      silent_reported_ = false;
    }
  }
  return messages;
}

std::unique_ptr<TrackerSource> make_desktop_source(std::function<DesktopInput()> input, DesktopPenOptions options) {
  return std::make_unique<DesktopSource>(std::move(input), options);
}

Result<std::unique_ptr<TrackerSource>> make_tracker_source(const TrackerSpec& spec) {
  switch (spec.kind) {
    case TrackerSpec::Kind::Replay:
    case TrackerSpec::Kind::ReplayFast: {
      auto trace = read_trace(spec.file);
      if (!trace) return trace.error();
      return make_replay_source(std::move(*trace), spec.kind == TrackerSpec::Kind::ReplayFast);
    }
    case TrackerSpec::Kind::DTrack:
      return make_dtrack_source(spec.port);
    case TrackerSpec::Kind::Desktop:
      // Without a window the desktop pen rests at the screen centre.
      return make_desktop_source([] { return DesktopInput{.cursor_x = 0.5, .cursor_y = 0.5}; });
  }
  return make_error("unknown tracker source");
}

void TrackerInputSystem::run(frame::Context<TrackerInputSystem>& ctx) {
  TrackerInput& in = ctx.resource<TrackerInput>();
  RawTrackerFrame& raw = ctx.resource<RawTrackerFrame>();
  NavInput& nav = ctx.resource<NavInput>();
  const double now = ctx.frame().time_s;
  if (in.nav) {
    in.nav->poll(now);
    nav.state = in.nav->state();
  }
  if (!in.source) return;
  in.source->poll(now, raw, nav.state);
  in.delivered = raw;  // before the guards, for --record
  // Guard every reading; a rejected one is dropped, a sensor silent for the
  // timeout is reported untracked once.
  std::vector<SensorReading> kept;
  std::array<bool, 3> seen{};
  for (const SensorReading& r : raw.readings) {
    const auto k = static_cast<std::size_t>(r.sensor);
    if (!r.tracked) {
      kept.push_back(r);
      seen[k] = true;
      continue;
    }
    const SampleVerdict v = guards_[k].check(r.time_s, r.position_mm, r.orientation, !raw.pointer);
    if (v == SampleVerdict::Accepted || v == SampleVerdict::Reacquired) {
      kept.push_back(r);
      seen[k] = true;
      lost_reported_[k] = false;
    } else {
      ++in.rejected;
    }
  }
  const double t = raw.time_s;  // every source stamps its frame
  for (std::size_t k = 0; k < 3; ++k)
    if (!seen[k] && !guards_[k].tracked(t) && !lost_reported_[k]) {
      kept.push_back({static_cast<Sensor>(k), t, glm::dvec3(0.0), glm::dquat(1, 0, 0, 0), false});
      lost_reported_[k] = true;
    }
  raw.readings = std::move(kept);
}

void install_tracker_input(frame::FrameGraphBuilder& graph, frame::Resources& resources,
                           std::shared_ptr<TrackerSource> source, std::shared_ptr<NavDevice> nav) {
  TrackerInput& in = resources.has<TrackerInput>() ? resources.get<TrackerInput>() : resources.emplace<TrackerInput>();
  in.source = std::move(source);
  in.nav = std::move(nav);
  if (!resources.has<RawTrackerFrame>()) resources.emplace<RawTrackerFrame>();
  if (!resources.has<NavInput>()) resources.emplace<NavInput>();
  graph.add(TrackerInputSystem{});
}

}  // namespace spatial::input
