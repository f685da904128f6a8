#pragma once
#include <string>
#include <string_view>

namespace spatial::ecs::test {

struct Position {
  static constexpr std::string_view kTypeName = "test.Position";
  double x = 0, y = 0, z = 0;
};
struct Velocity {
  static constexpr std::string_view kTypeName = "test.Velocity";
  double dx = 0, dy = 0, dz = 0;
};
struct Label {
  static constexpr std::string_view kTypeName = "test.Label";
  std::string text;
};
struct Selected {
  static constexpr std::string_view kTypeName = "test.Selected";
};

}  // namespace spatial::ecs::test
