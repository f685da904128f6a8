#include "engine/input/nav_device.h"

#include <gtest/gtest.h>

#include <deque>

namespace spatial::input {
namespace {

// Recorded report bytes (a SpaceNavigator's 7-byte reports, a SpaceMouse
// Compact's 13-byte report, buttons).
const std::vector<std::uint8_t> kTranslate7 = {0x01, 0x5e, 0x01, 0xa2, 0xfe, 0x00, 0x00};  // x +350, y -350, z 0
const std::vector<std::uint8_t> kRotate7 = {0x02, 0xaf, 0x00, 0x00, 0x00, 0x0a, 0x00};  // rx +175, rz +10 (dead zone)
const std::vector<std::uint8_t> k13 = {0x01, 0x2c, 0x01, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x38, 0xff};
const std::vector<std::uint8_t> kButtons = {0x03, 0x03, 0x00};

TEST(NavReports, BothLayoutsButtonsAndTheDeadZone) {
  NavOptions o;
  NavState s;
  ASSERT_TRUE(apply_nav_report(kTranslate7, o, s));
  EXPECT_DOUBLE_EQ(s.translation.x, 1.0);
  EXPECT_DOUBLE_EQ(s.translation.y, -1.0);
  EXPECT_EQ(s.translation.z, 0.0);
  ASSERT_TRUE(apply_nav_report(kRotate7, o, s));
  EXPECT_NEAR(s.rotation.x, (0.5 - o.dead_zone) / (1 - o.dead_zone), 1e-12);
  EXPECT_EQ(s.rotation.z, 0.0);  // 10 counts: inside the dead zone
  ASSERT_TRUE(apply_nav_report(k13, o, s));
  EXPECT_NEAR(s.translation.x, (300.0 / 350.0 - o.dead_zone) / (1 - o.dead_zone), 1e-12);
  EXPECT_NEAR(s.rotation.z, -(200.0 / 350.0 - o.dead_zone) / (1 - o.dead_zone), 1e-12);
  ASSERT_TRUE(apply_nav_report(kButtons, o, s));
  EXPECT_EQ(s.buttons, 3u);
  EXPECT_FALSE(apply_nav_report(std::vector<std::uint8_t>{0x07, 1, 2}, o, s));
  EXPECT_FALSE(apply_nav_report(std::vector<std::uint8_t>{0x01, 1, 2}, o, s));
  EXPECT_TRUE(is_3dconnexion(0x256f, 0xc635));
  EXPECT_TRUE(is_3dconnexion(0x046d, 0xc626));
  EXPECT_FALSE(is_3dconnexion(0x046d, 0xc52b));  // a Logitech receiver, not a 3D mouse
}

// A replay backend: a device that can be plugged, unplugged and refused.
struct FakeHid final : HidBackend {
  bool plugged = true, deny = false;
  std::deque<std::vector<std::uint8_t>> reports;
  int opens = 0;
  struct Conn final : HidConnection {
    FakeHid* hid;
    explicit Conn(FakeHid* h) : hid(h) {}
    int read(std::span<std::uint8_t> buf, int) override {
      if (!hid->plugged) return -1;
      if (hid->reports.empty()) return 0;
      const auto r = hid->reports.front();
      hid->reports.pop_front();
      std::copy(r.begin(), r.end(), buf.begin());
      return static_cast<int>(r.size());
    }
  };
  std::vector<HidDeviceInfo> enumerate() override {
    std::vector<HidDeviceInfo> out{{0x046d, 0xc52b, "/dev/hidraw0", "Unifying Receiver"}};
    if (plugged) out.push_back({0x256f, 0xc635, "/dev/hidraw1", "SpaceMouse Compact"});
    return out;
  }
  std::unique_ptr<HidConnection> open(const HidDeviceInfo&, HidOpenError& e) override {
    ++opens;
    if (deny) {
      e = {"Permission denied", true};
      return nullptr;
    }
    return std::make_unique<Conn>(this);
  }
};

TEST(NavDevice, UnplugStopsMotionAtOnceAndItReconnects) {
  FakeHid hid;
  NavDevice nav(hid);
  nav.poll(0.0);
  ASSERT_TRUE(nav.state().connected);
  EXPECT_EQ(nav.device_name(), "SpaceMouse Compact");
  hid.reports = {kTranslate7};
  nav.poll(0.01);
  EXPECT_DOUBLE_EQ(nav.state().translation.x, 1.0);
  hid.plugged = false;  // pulled out while pushing
  nav.poll(0.02);
  EXPECT_FALSE(nav.state().connected);
  EXPECT_EQ(nav.state().translation, glm::dvec3(0.0));
  nav.poll(0.5);
  EXPECT_FALSE(nav.state().connected);
  hid.plugged = true;
  nav.poll(0.6);  // within the reconnect interval: not yet
  EXPECT_FALSE(nav.state().connected);
  nav.poll(1.1);
  EXPECT_TRUE(nav.state().connected);
}

TEST(NavDevice, PermissionFailureGivesOneUdevHint) {
  FakeHid hid;
  hid.deny = true;
  NavDevice nav(hid);
  nav.poll(0.0);
  EXPECT_FALSE(nav.state().connected);
  auto hint = nav.take_hint();
  ASSERT_TRUE(hint);
  EXPECT_NE(hint->find("udev"), std::string::npos);
  nav.poll(2.0);
  EXPECT_FALSE(nav.take_hint());  // once
  EXPECT_EQ(hid.opens, 2);        // but it keeps trying
}

}  // namespace
}  // namespace spatial::input
