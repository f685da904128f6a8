#include "engine/core/type_name.h"

#include <gtest/gtest.h>

namespace {
struct Member {
  static constexpr std::string_view kTypeName = "test.Member";
};
struct External {};
}  // namespace

SPATIAL_TYPE_NAME(External, "test.External");

namespace spatial::core {
namespace {

TEST(TypeName, FromMemberOrSpecialisation) {
  EXPECT_EQ(type_name<Member>(), "test.Member");
  EXPECT_EQ(type_name<External>(), "test.External");
  EXPECT_EQ(type_name<const Member&>(), "test.Member");
}

TEST(TypeName, IdIsTheFnv1aOfTheNameAndFixedAtCompileTime) {
  static_assert(type_id<Member>() == fnv1a_64("test.Member"));
  // Reference FNV-1a 64 values: the id must never change between builds.
  EXPECT_EQ(fnv1a_64(""), 0xcbf29ce484222325ull);
  EXPECT_EQ(fnv1a_64("a"), 0xaf63dc4c8601ec8cull);
  EXPECT_NE(type_id<Member>(), type_id<External>());
}

}  // namespace
}  // namespace spatial::core
