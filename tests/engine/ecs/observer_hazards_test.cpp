// What observers may do while the registry is telling them something
// (issue 17's review): change the observer lists, add pools, destroy the
// entity again, add components to it; and what they may not (destroy the
// entity being emplaced on), which is a contract violation, not a crash.
#include <gtest/gtest.h>

#include <vector>

#include "engine/ecs/registry.h"
#include "engine/frame/resources.h"
#include "tests/engine/ecs/test_components.h"

namespace spatial::ecs {
namespace {
using namespace test;

struct Late {  // a component type no pool exists for until an observer adds it
  static constexpr std::string_view kTypeName = "test.Late";
  int n = 0;
};
struct AlsoLate {
  static constexpr std::string_view kTypeName = "test.AlsoLate";
};

TEST(ObserverHazards, AnObserverThatDisconnectsItselfOrConnectsAnotherWhileFiring) {
  Registry r;
  std::vector<std::string> calls;
  Signal& signal = r.on_construct<Position>();
  Signal::Connection self = 0;
  self = signal.connect([&](Registry&, Entity) {
    calls.push_back("once");
    signal.disconnect(self);  // itself, while the signal fires
    signal.connect([&](Registry&, Entity) { calls.push_back("added"); });  // and another
  });
  Signal::Connection other = signal.connect([&](Registry&, Entity) { calls.push_back("other"); });
  r.emplace<Position>(r.create());
  EXPECT_EQ(calls, (std::vector<std::string>{"once", "other"}));  // the added one waits for the next fire
  calls.clear();
  r.emplace<Position>(r.create());
  EXPECT_EQ(calls, (std::vector<std::string>{"other", "added"}));
  // An observer disconnecting an earlier one and a later one during a fire: the later one is not called.
  calls.clear();
  Signal::Connection later = 0;
  signal.connect([&](Registry&, Entity) {
    calls.push_back("cutter");
    signal.disconnect(other);
    signal.disconnect(later);
  });
  later = signal.connect([&](Registry&, Entity) { calls.push_back("later"); });
  r.emplace<Position>(r.create());
  EXPECT_EQ(calls, (std::vector<std::string>{"other", "added", "cutter"}));
  calls.clear();
  r.emplace<Position>(r.create());
  EXPECT_EQ(calls, (std::vector<std::string>{"added", "cutter"}));
}

TEST(ObserverHazards, DestroyObserversThatAddPoolsDestroyAgainOrAddComponents) {
  Registry r;
  const Entity keeper = r.create();
  int destroyed_again = 0, late_seen = 0;
  r.on_destroy<Position>().connect([&](Registry& reg, Entity e) {
    reg.emplace<Late>(keeper, Late{1});  // a new pool while destroy() walks the pools
    reg.emplace<AlsoLate>(e);            // a component on the entity going away
    reg.destroy(e);                      // and destroy it again
    ++destroyed_again;
  });
  r.on_destroy<AlsoLate>().connect([&](Registry& reg, Entity e) {
    EXPECT_TRUE(reg.valid(e));  // still valid while its components go
    ++late_seen;
  });
  const Entity e = r.create();
  r.emplace<Position>(e);
  r.emplace<Velocity>(e);
  r.destroy(e);
  EXPECT_FALSE(r.valid(e));
  EXPECT_EQ(destroyed_again, 1);
  EXPECT_EQ(late_seen, 1);  // the component added meanwhile was removed, and observed
  EXPECT_EQ(r.alive_count(), 1u);
  EXPECT_NE(r.try_get<Late>(keeper), nullptr);
  // The slot is reused once, cleanly.
  const Entity a = r.create();
  const Entity b = r.create();
  EXPECT_NE(a.index(), b.index());
}

TEST(ObserverHazards, TheRegistryGoesAwayWhileObserversCreateEntitiesAndPools) {
  int seen = 0;
  {
    Registry r;
    r.on_destroy<Position>().connect([&](Registry& reg, Entity) {
      ++seen;
      reg.emplace<Late>(reg.create());  // an entity and a pool while ~Registry walks them
    });
    for (int i = 0; i < 50; ++i) r.emplace<Position>(r.create());
  }
  EXPECT_EQ(seen, 50);
}

TEST(ObserverHazardsDeath, AConstructObserverThatDestroysTheEntityIsAContractViolation) {
  Registry r;
  r.on_construct<Position>().connect([](Registry& reg, Entity e) { reg.destroy(e); });
  const Entity e = r.create();
  EXPECT_DEATH(r.emplace<Position>(e), "an on_construct observer destroyed the entity");
}

struct ImpostorResource {  // the name of another resource type
  static constexpr std::string_view kTypeName = "test.Position";
  int other = 0;
};

TEST(ObserverHazardsDeath, TwoResourceTypesUnderOneNameAreNamedNotAliased) {
  frame::Resources resources;
  resources.emplace<Position>();
  EXPECT_DEATH((void)resources.try_get<ImpostorResource>(), "resource 'test.Position' has the id of resource");
  EXPECT_DEATH(resources.emplace<ImpostorResource>(), "has the id of resource 'test.Position'");
}

}  // namespace
}  // namespace spatial::ecs
