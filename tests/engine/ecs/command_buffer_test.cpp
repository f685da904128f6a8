#include "engine/ecs/command_buffer.h"

#include <gtest/gtest.h>

#include "engine/ecs/registry.h"
#include "tests/engine/ecs/test_components.h"

namespace spatial::ecs {
namespace {
using namespace test;

TEST(CommandBuffer, DestroyWhileIteratingIsDeferredToTheSyncPoint) {
  Registry r;
  std::vector<Entity> all;
  for (int i = 0; i < 100; ++i) {
    all.push_back(r.create());
    r.emplace<Position>(all.back(), Position{double(i), 0, 0});
  }
  CommandBuffer cmd;
  int visited = 0;
  r.view<const Position>().each([&](Entity e, const Position& p) {
    ++visited;
    if (static_cast<int>(p.x) % 2 == 0) cmd.destroy(e);
  });
  EXPECT_EQ(visited, 100) << "iteration is not disturbed";
  EXPECT_EQ(r.alive_count(), 100u) << "nothing happens before apply";
  const auto stats = cmd.apply(r);
  EXPECT_EQ(stats.applied, 50u);
  EXPECT_EQ(r.alive_count(), 50u);
  for (int i = 0; i < 100; ++i) EXPECT_EQ(r.valid(all[i]), i % 2 == 1);
  EXPECT_TRUE(cmd.empty());
}

TEST(CommandBuffer, CreateThenEmplaceOnThePendingEntity) {
  Registry r;
  CommandBuffer cmd;
  const auto a = cmd.create();
  const auto b = cmd.create();
  cmd.emplace(b, Label{"b"});
  cmd.emplace(a, Label{"a"});
  cmd.emplace(a, Position{1, 2, 3});
  const auto stats = cmd.apply(r);
  ASSERT_EQ(stats.created.size(), 2u);
  EXPECT_EQ(r.get<Label>(stats.created[0]).text, "a");
  EXPECT_EQ(r.get<Label>(stats.created[1]).text, "b");
  EXPECT_DOUBLE_EQ(r.get<Position>(stats.created[0]).z, 3);
  EXPECT_FALSE(r.has<Position>(stats.created[1]));
}

TEST(CommandBuffer, OpsOnEntitiesThatDiedEarlierAreSkipped) {
  Registry r;
  const Entity e = r.create();
  r.emplace<Position>(e);
  CommandBuffer cmd;
  cmd.destroy(e);
  cmd.destroy(e);  // e.g. two systems deleting the same object
  cmd.emplace(e, Label{"late"});
  cmd.remove<Position>(e);
  const auto stats = cmd.apply(r);
  EXPECT_EQ(stats.applied, 1u);
  EXPECT_EQ(stats.skipped, 3u);
  EXPECT_FALSE(r.valid(e));
}

TEST(CommandBuffer, RemoveAndReplace) {
  Registry r;
  const Entity e = r.create();
  r.emplace<Position>(e, Position{1, 1, 1});
  r.emplace<Velocity>(e);
  CommandBuffer cmd;
  cmd.remove<Velocity>(e);
  cmd.emplace(e, Position{2, 2, 2});
  (void)cmd.apply(r);
  EXPECT_FALSE(r.has<Velocity>(e));
  EXPECT_DOUBLE_EQ(r.get<Position>(e).x, 2);
}

TEST(CommandBuffer, ObserversFireAtApplyTime) {
  Registry r;
  int constructed = 0;
  r.on_construct<Label>().connect([&](Registry&, Entity) { ++constructed; });
  CommandBuffer cmd;
  cmd.emplace(cmd.create(), Label{"x"});
  EXPECT_EQ(constructed, 0);
  (void)cmd.apply(r);
  EXPECT_EQ(constructed, 1);
}

}  // namespace
}  // namespace spatial::ecs
