#include "engine/input/trace.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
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

TEST(Trace, RemembersEachSamplesLine) {
  auto t = parse_trace("# c\nt,sensor,x,y,z,qw,qx,qy,qz,buttons\n0,pen,1,2,3,1,0,0,0,1\n\n# c\n5,pen,1,2,3,1,0,0,0,1\n",
                       "l.csv");
  ASSERT_TRUE(t) << t.error().message;
  EXPECT_EQ(t->lines, (std::vector<int>{3, 6}));
}

TEST(Trace, GlitchesRoundTripThroughTheWriter) {
  // A raw recording keeps what the guards would drop: NaN, infinities, 1e308.
  std::ostringstream out;
  TraceWriter w(out);
  w.write({0.0, TraceSensor::Pen, {std::nan(""), std::numeric_limits<double>::infinity(), 1e308}, {1, 0, 0, 0}, 0});
  w.write({0.01, TraceSensor::Pen, {-std::numeric_limits<double>::infinity(), 0, 0}, {1.4, 0, 0, 0}, 1});
  w.flush();
  auto back = parse_trace(out.str(), "raw.csv");
  ASSERT_TRUE(back) << back.error().message << "\n" << out.str();
  ASSERT_EQ(back->samples.size(), 2u);
  EXPECT_TRUE(std::isnan(back->samples[0].position.x));
  EXPECT_EQ(back->samples[0].position.y, std::numeric_limits<double>::infinity());
  EXPECT_EQ(back->samples[0].position.z, 1e308);
  EXPECT_EQ(back->samples[1].position.x, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(back->samples[1].orientation.w, 1.4);
}

class RecordTarget : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::temp_directory_path() / ("record_target_" + std::to_string(::getpid()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_ / "sub");
    std::ofstream(dir_ / "in.csv") << "t,sensor,x,y,z,qw,qx,qy,qz,buttons\n";
    std::ofstream(dir_ / "other.csv") << "t,sensor,x,y,z,qw,qx,qy,qz,buttons\n";
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string at(const std::string& name) const { return (dir_ / name).string(); }
  Status check(const std::string& record) const {
    return check_record_target(record, {{at("in.csv"), "the replayed trace"}});
  }
  std::filesystem::path dir_;
};

TEST_F(RecordTarget, RefusesTheInputUnderAnyName) {
  const Status same = check(at("in.csv"));
  ASSERT_FALSE(same);
  EXPECT_EQ(same.error().message, "--record '" + at("in.csv") + "' is the replayed trace '" + at("in.csv") +
                                      "' (the same file): recording would replace it; record to another file");
  EXPECT_FALSE(check(at("sub/../in.csv")));  // spelled differently
  std::filesystem::create_symlink(at("in.csv"), at("link.csv"));
  EXPECT_FALSE(check(at("link.csv")));  // a symlink to it
  std::filesystem::create_hard_link(at("in.csv"), at("hard.csv"));
  const Status hard = check(at("hard.csv"));  // a hard link: the same file under another path
  ASSERT_FALSE(hard);
  EXPECT_NE(hard.error().message.find("hard.csv"), std::string::npos);
}

TEST_F(RecordTarget, AcceptsOtherFiles) {
  EXPECT_TRUE(check(at("other.csv")));
  EXPECT_TRUE(check(at("new.csv")));     // not there yet
  EXPECT_TRUE(check(at("sub/in.csv")));  // the same name elsewhere
  EXPECT_TRUE(check_record_target(at("in.csv"), {{"", "no trace"}}));
  // Neither there yet, but the same path: still refused (run --open DOC --record DOC).
  EXPECT_FALSE(check_record_target(at("doc.ssk"), {{at("sub/../doc.ssk"), "the document"}}));
}

}  // namespace
}  // namespace spatial::input
