// engine/gpu's pure parts: the offset allocator, the retire queue, the device chooser.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "engine/gpu/device_chooser.h"
#include "engine/gpu/offset_allocator.h"
#include "engine/gpu/retire_queue.h"

namespace spatial::gpu {
namespace {

TEST(OffsetAllocator, AlignsSplitsAndCoalesces) {
  OffsetAllocator a(1024);
  auto x = a.allocate(100, 1);
  auto y = a.allocate(100, 256);
  ASSERT_TRUE(x && y);
  EXPECT_EQ(*x, 0u);
  EXPECT_EQ(*y, 256u);
  EXPECT_EQ(a.high_water(), 356u);
  a.free(*x);
  a.free(*y);
  EXPECT_EQ(a.used(), 0u);
  EXPECT_EQ(a.free_range_count(), 1u);
  EXPECT_EQ(a.high_water(), 0u);
  EXPECT_TRUE(a.allocate(1024).has_value());
  EXPECT_FALSE(a.allocate(1).has_value());
}

TEST(OffsetAllocator, RandomAllocationsNeverOverlap) {
  std::mt19937 rng(3);
  OffsetAllocator a(1 << 16);
  std::map<std::uint64_t, std::uint64_t> live;
  for (int step = 0; step < 5000; ++step) {
    if (live.empty() || rng() % 3 != 0) {
      const std::uint64_t size = 1 + rng() % 700, align = 1ull << (rng() % 8);
      if (auto at = a.allocate(size, align)) {
        EXPECT_EQ(*at % align, 0u);
        auto next = live.lower_bound(*at);
        if (next != live.end()) { EXPECT_LE(*at + size, next->first); }
        if (next != live.begin()) { EXPECT_LE(std::prev(next)->first + std::prev(next)->second, *at); }
        live[*at] = size;
      }
    } else {
      auto it = live.begin();
      std::advance(it, rng() % live.size());
      a.free(it->first);
      live.erase(it);
    }
  }
  for (auto& [o, s] : live) a.free(o);
  EXPECT_EQ(a.free_range_count(), 1u);
  EXPECT_EQ(a.used(), 0u);
}

TEST(OffsetAllocator, GrowAddsFreeSpaceAtTheEnd) {
  OffsetAllocator a(100);
  ASSERT_TRUE(a.allocate(100));
  EXPECT_FALSE(a.allocate(10));
  a.grow(200);
  EXPECT_EQ(*a.allocate(100), 100u);
}

TEST(OffsetAllocatorDeathTest, FreeOfUnknownOffsetNamesIt) {
  OffsetAllocator a(100);
  EXPECT_DEATH(a.free(42), "offset 42");
}

TEST(RetireQueue, DestroysOnlyWhatTheGpuFinished) {
  RetireQueue q;
  std::vector<int> destroyed;
  q.set_recording_serial(5);
  q.retire([&] { destroyed.push_back(1); });
  q.set_recording_serial(6);
  q.retire([&] { destroyed.push_back(2); });
  EXPECT_EQ(q.collect(4), 0u);
  EXPECT_EQ(q.collect(5), 1u);
  EXPECT_EQ(destroyed, std::vector<int>({1}));
  EXPECT_EQ(q.pending(), 1u);
  EXPECT_EQ(q.collect_all(), 1u);
  EXPECT_EQ(destroyed, std::vector<int>({1, 2}));
}

DeviceCandidate candidate(std::string name, DeviceKind kind) {
  DeviceCandidate c;
  c.name = std::move(name);
  c.kind = kind;
  c.api_version = (1u << 22) | (3u << 12);
  c.graphics_queue = true;
  return c;
}

TEST(DeviceChooser, PrefersDiscreteThenIntegratedAndSoftwareLast) {
  std::vector<DeviceCandidate> c = {candidate("llvmpipe", DeviceKind::Cpu), candidate("iGPU", DeviceKind::Integrated),
                                    candidate("dGPU", DeviceKind::Discrete)};
  EXPECT_EQ(*choose_device(c, {}), 2u);
  c.pop_back();
  EXPECT_EQ(*choose_device(c, {}), 1u);
  c.pop_back();
  EXPECT_EQ(*choose_device(c, {}), 0u);
}

TEST(DeviceChooser, ForcedSoftwareTakesTheCpuDevice) {
  std::vector<DeviceCandidate> c = {candidate("dGPU", DeviceKind::Discrete), candidate("llvmpipe", DeviceKind::Cpu)};
  EXPECT_EQ(*choose_device(c, {.force_software = true}), 1u);
  c.pop_back();
  auto none = choose_device(c, {.force_software = true});
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().message.find("software rendering was forced"), std::string::npos);
}

TEST(DeviceChooser, ExplainsEveryRejectedDevice) {
  std::vector<DeviceCandidate> c = {candidate("old", DeviceKind::Discrete), candidate("compute", DeviceKind::Integrated),
                                    candidate("nomv", DeviceKind::Cpu)};
  c[0].api_version = (1u << 22) | (1u << 12);
  c[1].graphics_queue = false;
  c[2].missing_features = {"multiview"};
  auto r = choose_device(c, {});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("old (discrete GPU): Vulkan 1.1.0 < 1.3.0"), std::string::npos);
  EXPECT_NE(r.error().message.find("compute (integrated GPU): no graphics queue"), std::string::npos);
  EXPECT_NE(r.error().message.find("nomv (CPU (software)): lacks multiview"), std::string::npos);
  EXPECT_FALSE(choose_device({}, {}).ok());
}

}  // namespace
}  // namespace spatial::gpu
