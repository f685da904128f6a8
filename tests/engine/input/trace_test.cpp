#include "engine/input/trace.h"

#include <gtest/gtest.h>

#include <sstream>

namespace spatial::input {
namespace {

TEST(Trace, ParsesSamplesCommentsAndTheFrame) {
  auto t = parse_trace(
      "# recorded 2026-12-16\n# frame: screen\nt,sensor,x,y,z,qw,qx,qy,qz,buttons\n"
      "0.0,pen,1,2,3,1,0,0,0,1\n0.01,head,4,5,6,0,1,0,0,0\n0.01,nav,0.5,-1,0,0,0.1,0.2,0.3,256\n",
      "a.csv");
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_TRUE(t->screen_frame);
  ASSERT_EQ(t->samples.size(), 3u);
  EXPECT_EQ(t->samples[0].sensor, TraceSensor::Pen);
  EXPECT_EQ(t->samples[0].position, glm::dvec3(1, 2, 3));
  EXPECT_EQ(t->samples[0].buttons, 1u);
  EXPECT_EQ(t->samples[1].orientation.x, 1.0);
  EXPECT_EQ(t->samples[2].sensor, TraceSensor::Nav);
  EXPECT_EQ(t->samples[2].buttons, 256u);
}

TEST(Trace, MalformedLinesNameTheirLineNumber) {
  const std::string header = "t,sensor,x,y,z,qw,qx,qy,qz,buttons\n";
  auto err = [&](const std::string& body) { return parse_trace(header + body, "f.csv").error().message; };
  EXPECT_EQ(err("0,pen,1,2,3,1,0,0,0\n"), "f.csv:2: 9 fields, expected 10 (t,sensor,x,y,z,qw,qx,qy,qz,buttons)");
  EXPECT_EQ(err("0,pen,1,2,3,1,0,0,0,1\n0,foot,1,2,3,1,0,0,0,1\n"),
            "f.csv:3: unknown sensor 'foot' (head, pen, aux or nav)");
  EXPECT_EQ(err("1,pen,1,2,3,1,0,0,0,1\n0.5,pen,1,2,3,1,0,0,0,1\n").substr(0, 20), "f.csv:3: t goes back");
  EXPECT_EQ(err("0,pen,1,abc,3,1,0,0,0,1\n"), "f.csv:2: y is not a number ('abc')");
  EXPECT_EQ(err("0,pen,1,2,3,1,0,0,0,-1\n"), "f.csv:2: buttons is not a non-negative integer bitmask ('-1')");
  EXPECT_NE(parse_trace("0,pen,1,2,3,1,0,0,0,1\n", "g.csv").error().message.find("g.csv:1: expected the header"),
            std::string::npos);
  // Values are not judged here: NaN reaches the sample guard.
  auto nan = parse_trace(header + "0,pen,nan,2,3,1,0,0,0,1\n", "n.csv");
  ASSERT_TRUE(nan);
  EXPECT_TRUE(std::isnan(nan->samples[0].position.x));
}

TEST(Trace, WriterRoundTripsExactly) {
  std::ostringstream out;
  TraceWriter w(out, true);
  const TraceSample a{0.1234567890123, TraceSensor::Aux, {1.0 / 3.0, -2e-7, 123456.789}, {0.5, 0.5, -0.5, 0.5}, 5};
  w.write(a);
  w.flush();
  auto back = parse_trace(out.str(), "rt.csv");
  ASSERT_TRUE(back);
  EXPECT_TRUE(back->screen_frame);
  EXPECT_EQ(back->samples[0].t, a.t);
  EXPECT_EQ(back->samples[0].position, a.position);
  EXPECT_EQ(back->samples[0].orientation, a.orientation);
  EXPECT_EQ(back->samples[0].buttons, 5u);
}

}  // namespace
}  // namespace spatial::input
