#include "engine/input/dtrack.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <glm/gtc/quaternion.hpp>

namespace spatial::input {
namespace {

const char* kDatagram =
    "fr 21753\r\nts 39596.024831\r\n6dcal 2\r\n"
    "6d 2 [0 1.000][326.848 -187.216 -49.802 -109.7 -60.7 125.9][1 0 0 0 1 0 0 0 1] "
    "[1 -1.000][0 0 0 0 0 0][0 1 0 -1 0 0 0 0 1]\r\n3d 1 [7 1.000][1 2 3]\r\n";

TEST(DTrack, ParsesFrameTimestampAndBodies) {
  auto f = parse_dtrack(kDatagram);
  ASSERT_TRUE(f) << f.error().message;
  EXPECT_EQ(f->frame, 21753u);
  ASSERT_TRUE(f->timestamp_s);
  EXPECT_DOUBLE_EQ(*f->timestamp_s, 39596.024831);
  ASSERT_EQ(f->bodies.size(), 2u);
  EXPECT_TRUE(f->bodies[0].tracked());
  EXPECT_EQ(f->bodies[0].position_mm, glm::dvec3(326.848, -187.216, -49.802));
  EXPECT_NEAR(glm::angle(f->bodies[0].orientation), 0.0, 1e-12);
  EXPECT_FALSE(f->bodies[1].tracked());  // quality -1
  // Column-major matrix: first column (0, 1, 0) = the image of X: a +90 degree turn about Z.
  const glm::dvec3 x = f->bodies[1].orientation * glm::dvec3(1, 0, 0);
  EXPECT_NEAR(glm::length(x - glm::dvec3(0, 1, 0)), 0.0, 1e-12);
}

TEST(DTrack, MalformedDatagramsAreNamed) {
  EXPECT_NE(parse_dtrack("ts 1.0\n").error().message.find("without a frame counter"), std::string::npos);
  EXPECT_NE(
      parse_dtrack("fr 1\n6d 1 [0 1.0][1 2 3 0 0 0][1 0 0 0 1 0 0 0]\n").error().message.find("line 2: 6d body 0"),
      std::string::npos);
  EXPECT_NE(parse_dtrack("fr 1\n6d 1 [0 1.0][1 2 x 0 0 0][1 0 0 0 1 0 0 0 1]\n").error().message.find("bad position"),
            std::string::npos);
}

TEST(DTrack, NumbersOutsideTheirRangeAreErrorsNotCasts) {
  // A double beyond an integer's range would be undefined behaviour to cast.
  EXPECT_NE(parse_dtrack("fr 1e300\n").error().message.find("line 1: bad frame counter"), std::string::npos);
  EXPECT_NE(parse_dtrack("fr 1.5\n").error().message.find("bad frame counter"), std::string::npos);
  EXPECT_NE(parse_dtrack("fr -1\n").error().message.find("bad frame counter"), std::string::npos);
  EXPECT_NE(parse_dtrack("fr 1\n6d 1 [1e20 1.0][1 2 3 0 0 0][1 0 0 0 1 0 0 0 1]\n").error().message.find("bad body id"),
            std::string::npos);
  EXPECT_NE(parse_dtrack("fr 1\n6d 1 [0 nan][1 2 3 0 0 0][1 0 0 0 1 0 0 0 1]\n").error().message.find("[id quality]"),
            std::string::npos);
  EXPECT_NE(parse_dtrack("fr 1\n6d 1 [0 1][inf 2 3 0 0 0][1 0 0 0 1 0 0 0 1]\n").error().message.find("bad position"),
            std::string::npos);
  // Finite but huge positions parse (the sample guard judges them).
  auto huge = parse_dtrack("fr 4294967295\n6d 1 [7 1][1e308 2 3 0 0 0][1 0 0 0 1 0 0 0 1]\n");
  ASSERT_TRUE(huge) << huge.error().message;
  EXPECT_EQ(huge->frame, 4294967295u);
  EXPECT_EQ(huge->bodies[0].id, 7);
  EXPECT_EQ(huge->bodies[0].position_mm.x, 1e308);
  EXPECT_FALSE(parse_dtrack(""));
  EXPECT_FALSE(parse_dtrack(std::string_view("\0\0\0", 3)));
}

TEST(DTrack, ReceiveAllCountsEveryMalformedDatagram) {
  auto rx = DTrackReceiver::open(0);
  ASSERT_TRUE(rx) << rx.error().message;
  const int tx = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(tx, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(rx->port());
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  auto send = [&](const std::string& s) {
    ASSERT_EQ(::sendto(tx, s.data(), s.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to),
              static_cast<ssize_t>(s.size()));
  };
  send("garbage");
  send("fr 5\n6d 1 [0 1.0][4 5 6 0 0 0][1 0 0 0 1 0 0 0 1]\n");
  send("ts 1.0\n");
  DTrackBatch all;
  for (int tries = 0; tries < 2000 && all.datagrams < 3; ++tries) {
    DTrackBatch b = rx->receive_all(5);
    all.datagrams += b.datagrams;
    all.malformed += b.malformed;
    if (b.newest) all.newest = b.newest;
    if (!b.last_error.empty()) all.last_error = b.last_error;
  }
  EXPECT_EQ(all.datagrams, 3);
  EXPECT_EQ(all.malformed, 2);
  ASSERT_TRUE(all.newest);  // the good one, though a bad one came after it
  EXPECT_EQ(all.newest->frame, 5u);
  EXPECT_NE(all.last_error.find("without a frame counter"), std::string::npos) << all.last_error;
  ::close(tx);
}

TEST(DTrack, ReceivesDatagramsOnLoopback) {
  auto rx = DTrackReceiver::open(0);
  ASSERT_TRUE(rx) << rx.error().message;
  ASSERT_NE(rx->port(), 0);
  const int tx = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(tx, 0);
  sockaddr_in to{};
  to.sin_family = AF_INET;
  to.sin_port = htons(rx->port());
  to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  auto send = [&](const std::string& s) {
    ASSERT_EQ(::sendto(tx, s.data(), s.size(), 0, reinterpret_cast<sockaddr*>(&to), sizeof to),
              static_cast<ssize_t>(s.size()));
  };
  // Nothing yet: times out empty.
  auto none = rx->receive(10);
  ASSERT_TRUE(none);
  EXPECT_FALSE(none->has_value());
  send("fr 1\n6d 1 [0 1.0][1 2 3 0 0 0][1 0 0 0 1 0 0 0 1]\n");
  send("fr 2\n6d 1 [0 1.0][4 5 6 0 0 0][1 0 0 0 1 0 0 0 1]\n");
  usleep(20000);
  auto got = rx->receive(500);
  ASSERT_TRUE(got) << got.error().message;
  ASSERT_TRUE(got->has_value());
  EXPECT_EQ((*got)->frame, 2u);  // the newest wins
  EXPECT_EQ((*got)->bodies[0].position_mm, glm::dvec3(4, 5, 6));
  send("garbage");
  auto bad = rx->receive(500);
  EXPECT_FALSE(bad);
  ::close(tx);
}

}  // namespace
}  // namespace spatial::input
