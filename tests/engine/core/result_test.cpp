#include "engine/core/result.h"

#include <gtest/gtest.h>

#include <memory>

namespace spatial {
namespace {

Result<int> parse_positive(int x) {
  if (x <= 0) return make_error("value " + std::to_string(x) + " is not positive");
  return x;
}

TEST(Result, CarriesValueOrReason) {
  auto good = parse_positive(3);
  ASSERT_TRUE(good);
  EXPECT_EQ(*good, 3);
  auto bad = parse_positive(-1);
  ASSERT_FALSE(bad);
  EXPECT_EQ(bad.error().message, "value -1 is not positive");
}

TEST(Result, HoldsMoveOnlyValues) {
  Result<std::unique_ptr<int>> r = std::make_unique<int>(7);
  ASSERT_TRUE(r.ok());
  std::unique_ptr<int> taken = std::move(r).value();
  EXPECT_EQ(*taken, 7);
}

TEST(Result, VoidStatus) {
  Status ok;
  EXPECT_TRUE(ok);
  Status failed = make_error("disk full");
  EXPECT_FALSE(failed);
  EXPECT_EQ(failed.error().message, "disk full");
}

TEST(ResultDeathTest, ValueOfFailureIsAContractViolation) {
  auto bad = parse_positive(0);
  EXPECT_DEATH((void)bad.value(), "value\\(\\) of a failed Result: value 0 is not positive");
}

}  // namespace
}  // namespace spatial
