#include "engine/ecs/registry.h"

#include <gtest/gtest.h>

#include <vector>

#include "tests/engine/ecs/test_components.h"

namespace spatial::ecs {
namespace {
using namespace test;

TEST(Registry, CreateAndDestroy) {
  Registry r;
  const Entity a = r.create();
  const Entity b = r.create();
  EXPECT_NE(a, b);
  EXPECT_TRUE(r.valid(a));
  EXPECT_EQ(r.alive_count(), 2u);
  r.destroy(a);
  EXPECT_FALSE(r.valid(a));
  EXPECT_TRUE(r.valid(b));
  EXPECT_EQ(r.alive_count(), 1u);
}

TEST(Registry, StaleHandleIsDetectedAfterSlotReuse) {
  Registry r;
  const Entity old = r.create();
  r.emplace<Position>(old, Position{1, 2, 3});
  r.destroy(old);
  const Entity reused = r.create();
  EXPECT_EQ(reused.index(), old.index()) << "the slot is recycled";
  EXPECT_NE(reused.version(), old.version());
  EXPECT_FALSE(r.valid(old));
  EXPECT_TRUE(r.valid(reused));
  EXPECT_FALSE(r.has<Position>(reused)) << "components do not survive into the new entity";
  EXPECT_EQ(r.try_get<Position>(old), nullptr) << "a stale handle finds nothing";
  EXPECT_FALSE(r.destroy_if_valid(old));
  EXPECT_TRUE(r.valid(reused));
}

TEST(RegistryDeathTest, DestroyingAStaleHandleIsAContractViolation) {
  Registry r;
  const Entity e = r.create();
  r.destroy(e);
  EXPECT_DEATH(r.destroy(e), "destroy\\(\\) of an invalid");
}

TEST(Registry, EmplaceGetReplaceRemove) {
  Registry r;
  const Entity e = r.create();
  r.emplace<Position>(e, Position{1, 2, 3});
  r.emplace<Label>(e, Label{"roof line"});
  EXPECT_DOUBLE_EQ(r.get<Position>(e).y, 2);
  EXPECT_EQ(r.get<Label>(e).text, "roof line");
  r.emplace<Position>(e, Position{4, 5, 6});  // replaces
  EXPECT_DOUBLE_EQ(r.get<Position>(e).x, 4);
  EXPECT_EQ(r.find_pool<Position>()->size(), 1u);
  EXPECT_TRUE(r.remove<Position>(e));
  EXPECT_FALSE(r.remove<Position>(e));
  EXPECT_FALSE(r.has<Position>(e));
  EXPECT_TRUE(r.has<Label>(e));
}

TEST(Registry, DestroyRemovesAllComponents) {
  Registry r;
  const Entity e = r.create();
  const Entity keep = r.create();
  r.emplace<Position>(e);
  r.emplace<Velocity>(e);
  r.emplace<Position>(keep, Position{9, 9, 9});
  r.destroy(e);
  EXPECT_EQ(r.find_pool<Position>()->size(), 1u);
  EXPECT_EQ(r.find_pool<Velocity>()->size(), 0u);
  EXPECT_DOUBLE_EQ(r.get<Position>(keep).x, 9);
}

TEST(Registry, ComponentsStayWithTheirEntityWhenOthersAreRemoved) {
  Registry r;
  std::vector<Entity> es;
  for (int i = 0; i < 100; ++i) {
    es.push_back(r.create());
    r.emplace<Position>(es.back(), Position{double(i), 0, 0});
  }
  for (int i = 0; i < 100; i += 3) r.destroy(es[i]);
  for (int i = 0; i < 100; ++i) {
    if (i % 3 == 0) continue;
    EXPECT_DOUBLE_EQ(r.get<Position>(es[i]).x, i);
  }
}

TEST(Registry, ObserversFireOnConstructAndDestroy) {
  Registry r;
  std::vector<std::string> log;
  r.on_construct<Label>().connect([&](Registry& reg, Entity e) { log.push_back("+" + reg.get<Label>(e).text); });
  const auto conn =
      r.on_destroy<Label>().connect([&](Registry& reg, Entity e) { log.push_back("-" + reg.get<Label>(e).text); });
  const Entity a = r.create();
  r.emplace<Label>(a, Label{"a"});
  r.emplace<Label>(a, Label{"a2"});  // a replace is not a construct
  const Entity b = r.create();
  r.emplace<Label>(b, Label{"b"});
  r.remove<Label>(a);
  r.destroy(b);
  r.on_destroy<Label>().disconnect(conn);
  const Entity c = r.create();
  r.emplace<Label>(c, Label{"c"});
  r.destroy(c);
  EXPECT_EQ(log, (std::vector<std::string>{"+a", "+b", "-a2", "-b", "+c"}));
}

TEST(Registry, CopyComponents) {
  Registry r;
  const Entity a = r.create();
  r.emplace<Position>(a, Position{1, 2, 3});
  r.emplace<Label>(a, Label{"wheel arch"});
  const Entity b = r.create();
  r.copy_components(a, b);
  EXPECT_DOUBLE_EQ(r.get<Position>(b).z, 3);
  EXPECT_EQ(r.get<Label>(b).text, "wheel arch");
  r.get<Label>(b).text = "copy";
  EXPECT_EQ(r.get<Label>(a).text, "wheel arch");
}

TEST(Registry, PoolsAreFoundByStableNameHash) {
  Registry r;
  const Entity e = r.create();
  r.emplace<Position>(e);
  const PoolBase* pool = r.find_pool(core::fnv1a_64("test.Position"));
  ASSERT_NE(pool, nullptr);
  EXPECT_EQ(pool->name(), "test.Position");
  EXPECT_TRUE(pool->contains(e));
}

struct ImpostorPosition {
  static constexpr std::string_view kTypeName = "test.Position";  // same name, different type
  float only_x = 0;
};

TEST(RegistryDeathTest, OneNameForTwoTypesIsAContractViolation) {
  Registry r;
  const Entity e = r.create();
  r.emplace<Position>(e);
  EXPECT_DEATH((void)r.try_get<ImpostorPosition>(e), "maps to the pool of 'test.Position'");
}

}  // namespace
}  // namespace spatial::ecs
