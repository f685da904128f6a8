#include "engine/input/tracker_source.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmath>
#include <optional>

#include "engine/ecs/registry.h"
#include "engine/input/dtrack.h"

namespace spatial::input {
namespace {

// A UDP sender to a loopback port.
class Sender {
 public:
  explicit Sender(std::uint16_t port) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    to_.sin_family = AF_INET;
    to_.sin_port = htons(port);
    to_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  }
  ~Sender() { ::close(fd_); }
  bool send(const std::string& s) {
    return ::sendto(fd_, s.data(), s.size(), 0, reinterpret_cast<const sockaddr*>(&to_), sizeof to_) ==
           static_cast<ssize_t>(s.size());
  }

 private:
  int fd_;
  sockaddr_in to_{};
};

const std::string kHeadAndPen =
    "fr 1\n6d 2 [0 1.0][10 20 800 0 0 0][1 0 0 0 1 0 0 0 1] [1 1.0][100 0 300 0 0 0][1 0 0 0 1 0 0 0 1]\n";

// The input phase on a DTrack source, on a virtual clock the test sets.
struct DTrackRig {
  frame::Resources resources;
  ecs::Registry registry;
  std::shared_ptr<TrackerSource> source;
  std::optional<frame::FrameGraph> graph;
  std::unique_ptr<Sender> sender;
  std::uint64_t frame = 0;

  DTrackRig() {
    auto rx = DTrackReceiver::open(0);
    EXPECT_TRUE(rx) << rx.error().message;
    sender = std::make_unique<Sender>(rx->port());
    source = make_dtrack_source(std::move(*rx));
    frame::FrameGraphBuilder builder;
    install_tracker_input(builder, resources, source);
    auto g = builder.compile();
    EXPECT_TRUE(g) << g.error().message;
    graph.emplace(std::move(*g));
  }
  const RawTrackerFrame& run(double t) {
    graph->run_frame(registry, resources, {frame++, t, 0.01});
    return resources.get<RawTrackerFrame>();
  }
  // Runs frames at time t until the source has read `datagrams` in all (loopback delivery is
  // quick but not synchronous); the clock does not move meanwhile.
  const RawTrackerFrame& run_until_received(double t, std::uint64_t datagrams) {
    for (int tries = 0; tries < 2000; ++tries) {
      const RawTrackerFrame& raw = run(t);
      if (source->status().received >= datagrams) return raw;
      usleep(1000);
    }
    ADD_FAILURE() << "the datagrams never arrived";
    return resources.get<RawTrackerFrame>();
  }
};

bool reports(const RawTrackerFrame& raw, Sensor s, bool tracked) {
  for (const SensorReading& r : raw.readings)
    if (r.sensor == s && r.tracked == tracked) return true;
  return false;
}

TEST(DTrackSource, ASilentStreamGoesUntrackedWithinTheDropoutTime) {
  DTrackRig rig;
  ASSERT_TRUE(rig.sender->send(kHeadAndPen));
  const RawTrackerFrame& first = rig.run_until_received(10.0, 1);
  EXPECT_TRUE(reports(first, Sensor::Head, true));
  EXPECT_TRUE(reports(first, Sensor::Pen, true));
  EXPECT_EQ(first.time_s, 10.0);
  // Nothing arrives: the frame is still stamped, so the guards' 0.1 s timeout runs on.
  const RawTrackerFrame& quiet = rig.run(10.05);
  EXPECT_EQ(quiet.time_s, 10.05);
  EXPECT_FALSE(reports(quiet, Sensor::Pen, false));  // within the timeout: not yet lost
  const RawTrackerFrame& lost = rig.run(10.11);
  EXPECT_TRUE(reports(lost, Sensor::Head, false));
  EXPECT_TRUE(reports(lost, Sensor::Pen, false));
  EXPECT_EQ(rig.source->status().malformed, 0u);
  EXPECT_EQ(rig.source->status().last_good_s, 10.0);
}

TEST(DTrackSource, AGarbledStreamGoesUntrackedAndIsCounted) {
  DTrackRig rig;
  ASSERT_TRUE(rig.sender->send(kHeadAndPen));
  rig.run_until_received(1.0, 1);
  for (int k = 0; k < 3; ++k) ASSERT_TRUE(rig.sender->send("fr 2\n6d 1 [0 1.0][1 2 x 0 0 0][1 0 0 0 1 0 0 0 1]\n"));
  const RawTrackerFrame& garbled = rig.run_until_received(1.05, 4);
  EXPECT_TRUE(garbled.readings.empty() || !reports(garbled, Sensor::Pen, true));
  const RawTrackerFrame& lost = rig.run(1.2);
  EXPECT_TRUE(reports(lost, Sensor::Head, false));
  EXPECT_TRUE(reports(lost, Sensor::Pen, false));
  const SourceStatus st = rig.source->status();
  EXPECT_EQ(st.received, 4u);
  EXPECT_EQ(st.malformed, 3u);
  EXPECT_NE(st.last_error.find("bad position"), std::string::npos) << st.last_error;
  EXPECT_TRUE(st.streams);
  // A good datagram again: tracked again.
  ASSERT_TRUE(rig.sender->send(kHeadAndPen));
  EXPECT_TRUE(reports(rig.run_until_received(1.3, 5), Sensor::Pen, true));
}

TEST(SourceProblemReporter, MalformedDatagramsAreReportedAtMostOncePerInterval) {
  SourceProblemReporter reporter("DTrack", /*interval_s=*/5.0, /*silent_after_s=*/1.0);
  SourceStatus st;
  st.streams = true;
  st.last_good_s = 0.0;
  EXPECT_TRUE(reporter.update(st, 0.0).empty());
  st.malformed = 1;
  st.last_error = "DTrack datagram line 2: 6d body 0: bad position or angle";
  auto first = reporter.update(st, 0.5);  // the first one at once
  ASSERT_EQ(first.size(), 1u);
  EXPECT_NE(first[0].find("DTrack: 1 malformed datagram(s)"), std::string::npos) << first[0];
  EXPECT_NE(first[0].find("line 2: 6d body 0"), std::string::npos) << first[0];
  int messages = 0;
  for (int k = 1; k <= 400; ++k) {  // 200 per second for 2 s: no message
    st.malformed = 1 + k;
    st.last_good_s = 0.5 + k * 0.005;
    messages += static_cast<int>(reporter.update(st, 0.5 + k * 0.005).size());
  }
  EXPECT_EQ(messages, 0);
  st.last_good_s = 5.5;
  auto later = reporter.update(st, 5.5);  // the interval is over: one message with the count
  ASSERT_EQ(later.size(), 1u);
  EXPECT_NE(later[0].find("400 malformed datagram(s) in the last 5 s (401 in all)"), std::string::npos) << later[0];
  EXPECT_TRUE(reporter.update(st, 5.6).empty());  // nothing new
}

TEST(SourceProblemReporter, ASilentStreamIsReportedOncePerSilence) {
  SourceProblemReporter reporter("DTrack", 5.0, 1.0);
  SourceStatus st;
  st.streams = true;
  EXPECT_TRUE(reporter.update(st, 0.0).empty());
  auto none_yet = reporter.update(st, 1.5);
  ASSERT_EQ(none_yet.size(), 1u);
  EXPECT_NE(none_yet[0].find("no good datagram yet"), std::string::npos) << none_yet[0];
  st.last_good_s = 2.0;
  EXPECT_EQ(reporter.update(st, 2.0).size(), 1u);  // they arrive
  EXPECT_TRUE(reporter.update(st, 2.9).empty());
  auto quiet = reporter.update(st, 3.2);
  ASSERT_EQ(quiet.size(), 1u);
  EXPECT_NE(quiet[0].find("no good datagram for 1.2 s"), std::string::npos) << quiet[0];
  EXPECT_TRUE(reporter.update(st, 10.0).empty());  // once per silence
  // A source without a stream (replay, desktop) never reports silence.
  SourceProblemReporter replay("replay");
  EXPECT_TRUE(replay.update(SourceStatus{}, 0.0).empty());
  EXPECT_TRUE(replay.update(SourceStatus{}, 100.0).empty());
}

TEST(TrackerInput, DeliveredKeepsWhatTheGuardsDrop) {
  // The third pen sample jumps 5 m in 10 ms: the guards drop it, the delivered frame (what
  // --record writes) keeps it, as it keeps the NaN and the out-of-volume sample.
  auto trace = parse_trace(
      "t,sensor,x,y,z,qw,qx,qy,qz,buttons\n"
      "0.00,pen,0,0,0,1,0,0,0,0\n0.01,pen,1,0,0,1,0,0,0,0\n0.02,pen,5000,0,0,1,0,0,0,0\n"
      "0.03,pen,nan,0,0,1,0,0,0,0\n0.04,pen,1e308,0,0,1,0,0,0,0\n0.05,pen,2,0,0,1,0,0,0,0\n",
      "glitch.csv");
  ASSERT_TRUE(trace) << trace.error().message;
  frame::Resources resources;
  frame::FrameGraphBuilder builder;
  auto source = std::shared_ptr<TrackerSource>(make_replay_source(std::move(*trace), true));
  install_tracker_input(builder, resources, source);
  auto graph = builder.compile();
  ASSERT_TRUE(graph) << graph.error().message;
  ecs::Registry registry;
  std::vector<double> delivered_x, kept_x;
  for (std::uint64_t f = 0; !source->finished(); ++f) {
    graph->run_frame(registry, resources, {f, 0.01 * double(f), 0.01});
    for (const SensorReading& r : resources.get<TrackerInput>().delivered.readings)
      delivered_x.push_back(r.position_mm.x);
    for (const SensorReading& r : resources.get<RawTrackerFrame>().readings)
      if (r.sensor == Sensor::Pen && r.tracked) kept_x.push_back(r.position_mm.x);
  }
  ASSERT_EQ(delivered_x.size(), 6u);
  EXPECT_EQ(delivered_x[2], 5000.0);
  EXPECT_TRUE(std::isnan(delivered_x[3]));
  EXPECT_EQ(delivered_x[4], 1e308);
  EXPECT_EQ(kept_x, (std::vector<double>{0.0, 1.0, 2.0}));
  EXPECT_EQ(resources.get<TrackerInput>().rejected, 3);
}

}  // namespace
}  // namespace spatial::input
