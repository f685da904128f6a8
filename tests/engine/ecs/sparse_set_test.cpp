#include "engine/ecs/sparse_set.h"

#include <gtest/gtest.h>

#include <random>
#include <set>

namespace spatial::ecs {
namespace {

TEST(SparseSet, InsertFindRemove) {
  SparseSet set;
  const Entity a(3, 0), b(70000, 2), c(4096, 1);
  EXPECT_EQ(set.insert(a), 0u);
  EXPECT_EQ(set.insert(b), 1u);
  EXPECT_EQ(set.insert(c), 2u);
  EXPECT_EQ(set.find(b), 1u);
  EXPECT_TRUE(set.contains(c));
  // Removing the first moves the last into its place.
  EXPECT_EQ(set.swap_remove_at(set.find(a)), 2u);
  EXPECT_FALSE(set.contains(a));
  EXPECT_EQ(set.find(c), 0u);
  EXPECT_EQ(set.size(), 2u);
}

TEST(SparseSet, StaleVersionIsNotFound) {
  SparseSet set;
  set.insert(Entity(5, 1));
  EXPECT_FALSE(set.contains(Entity(5, 0)));
  EXPECT_FALSE(set.contains(Entity(5, 2)));
  EXPECT_TRUE(set.contains(Entity(5, 1)));
}

TEST(SparseSet, IndexFarAwayAllocatesOnlyItsPage) {
  SparseSet set;
  set.insert(Entity(10'000'000, 0));
  EXPECT_TRUE(set.contains(Entity(10'000'000, 0)));
  EXPECT_FALSE(set.contains(Entity(9'999'999, 0)));
  EXPECT_FALSE(set.contains(Entity(20'000'000, 0)));  // beyond the last page
}

TEST(SparseSet, RandomisedAgainstStdSet) {
  std::mt19937 rng(42);
  SparseSet set;
  std::set<std::uint32_t> model;
  for (int step = 0; step < 20000; ++step) {
    const std::uint32_t index = rng() % 10000;
    const Entity e(index, 0);
    if (model.contains(index)) {
      set.swap_remove_at(set.find(e));
      model.erase(index);
    } else {
      set.insert(e);
      model.insert(index);
    }
  }
  ASSERT_EQ(set.size(), model.size());
  for (std::uint32_t i = 0; i < 10000; ++i) EXPECT_EQ(set.contains(Entity(i, 0)), model.contains(i)) << i;
  for (std::size_t pos = 0; pos < set.dense().size(); ++pos) EXPECT_EQ(set.find(set.dense()[pos]), pos);
}

}  // namespace
}  // namespace spatial::ecs
