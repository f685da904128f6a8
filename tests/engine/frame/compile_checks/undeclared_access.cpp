// Compile-time access checks of frame::Context<S>. Built by ctest with one of
// the CHECK_* macros defined: CHECK_OK must compile, every other must fail
// with the static_assert message the test expects (tests/CMakeLists.txt).
#include "engine/frame/system.h"

struct Stroke {
  static constexpr std::string_view kTypeName = "check.Stroke";
  int n = 0;
};
struct Mirror {
  static constexpr std::string_view kTypeName = "check.Mirror";
  int n = 0;
};

struct DrawSystem {
  static constexpr std::string_view kName = "check.draw";
  static constexpr spatial::frame::Phase kPhase = spatial::frame::Phase::Interaction;
  using Reads = spatial::frame::TypeList<Mirror>;
  using Writes = spatial::frame::TypeList<>;
  void run(spatial::frame::Context<DrawSystem>& ctx) {
#if defined(CHECK_OK)
    ctx.view<const Mirror>().each([](const Mirror&) {});
#elif defined(CHECK_WRITE_OF_READ_ONLY)
    ctx.view<Mirror>().each([](Mirror&) {});
#elif defined(CHECK_UNDECLARED_READ)
    ctx.view<const Stroke>().each([](const Stroke&) {});
#elif defined(CHECK_UNDECLARED_EMPLACE)
    ctx.emplace(ctx.create(), Stroke{});
#endif
  }
};

int main() { return 0; }
