#include "engine/ecs/view.h"

#include <gtest/gtest.h>

#include <set>
#include <type_traits>

#include "engine/ecs/registry.h"
#include "tests/engine/ecs/test_components.h"

namespace spatial::ecs {
namespace {
using namespace test;

TEST(View, VisitsExactlyTheEntitiesWithAllComponents) {
  Registry r;
  std::set<std::uint64_t> expected;
  for (int i = 0; i < 1000; ++i) {
    const Entity e = r.create();
    if (i % 2 == 0) r.emplace<Position>(e, Position{double(i), 0, 0});
    if (i % 3 == 0) r.emplace<Velocity>(e, Velocity{1, 0, 0});
    if (i % 6 == 0) expected.insert(e.raw());
  }
  std::set<std::uint64_t> seen;
  r.view<Position, const Velocity>().each([&](Entity e, Position& p, const Velocity& v) {
    p.x += v.dx;
    seen.insert(e.raw());
  });
  EXPECT_EQ(seen, expected);
}

TEST(View, IteratesTheSmallestPool) {
  Registry r;
  for (int i = 0; i < 500; ++i) r.emplace<Position>(r.create());
  const Entity tagged = r.create();
  r.emplace<Position>(tagged);
  r.emplace<Selected>(tagged);
  auto view = r.view<const Position, const Selected>();
  EXPECT_EQ(view.size_hint(), 1u);
  int calls = 0;
  view.each([&](Entity e, const Position&, const Selected&) {
    EXPECT_EQ(e, tagged);
    ++calls;
  });
  EXPECT_EQ(calls, 1);
}

TEST(View, ConstComponentsAreReadOnly) {
  Registry r;
  r.emplace<Position>(r.create());
  r.view<const Position>().each([](const auto& p) {
    static_assert(std::is_const_v<std::remove_reference_t<decltype(p)>>, "const view must give const refs");
  });
  r.view<Position>().each([](auto& p) {
    static_assert(!std::is_const_v<std::remove_reference_t<decltype(p)>>, "non-const view gives mutable refs");
  });
}

TEST(View, MissingPoolMeansEmpty) {
  Registry r;
  r.emplace<Position>(r.create());
  int calls = 0;
  r.view<Position, Label>().each([&](Position&, Label&) { ++calls; });
  EXPECT_EQ(calls, 0);
  EXPECT_EQ((r.view<Position, Label>().size_hint()), 0u);
}

TEST(View, OneMillionEntitiesWithTwoComponents) {
  Registry r;
  constexpr int kCount = 1'000'000;
  for (int i = 0; i < kCount; ++i) {
    const Entity e = r.create();
    r.emplace<Position>(e, Position{0, 0, double(i)});
    r.emplace<Velocity>(e, Velocity{1.0, 2.0, 0.0});
  }
  std::size_t visited = 0;
  r.view<Position, const Velocity>().each([&](Position& p, const Velocity& v) {
    p.x += v.dx;
    p.y += v.dy;
    ++visited;
  });
  EXPECT_EQ(visited, static_cast<std::size_t>(kCount));
  double sum_x = 0, sum_z = 0;
  r.view<const Position>().each([&](const Position& p) {
    sum_x += p.x;
    sum_z += p.z;
  });
  EXPECT_DOUBLE_EQ(sum_x, kCount);
  EXPECT_DOUBLE_EQ(sum_z, double(kCount) * (kCount - 1) / 2);
}

TEST(ViewDeathTest, StructuralChangeWhileIteratingIsRefused) {
  Registry r;
  r.emplace<Position>(r.create());
  EXPECT_DEATH(r.view<Position>().each([&](Entity e, Position&) { r.destroy(e); }),
               "structural change \\(destroy\\).*CommandBuffer");
  EXPECT_DEATH(r.view<Position>().each([&](Entity e, Position&) { r.emplace<Label>(e); }),
               "structural change \\(emplace test.Label\\)");
  EXPECT_DEATH(r.view<Position>().each([&](Position&) { (void)r.create(); }), "structural change \\(create\\)");
}

}  // namespace
}  // namespace spatial::ecs
