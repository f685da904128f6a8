// libFuzzer target for the ART DTrack datagram parser (engine/input/dtrack.h):
// any bytes (a UDP datagram off the network) must give a frame or an error
// naming its line, never a crash, a hang or undefined behaviour (an
// out-of-range cast of a huge number, a read past the datagram). What parses
// then goes through the sample guard, as in the input phase.
// Built with clang 14 (-fsanitize=fuzzer,address,undefined) and run by ctest
// from the seed corpus in corpus/ (real datagrams and edge cases).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "engine/input/dtrack.h"
#include "engine/input/sample_guard.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view datagram(reinterpret_cast<const char*>(data), size);
  auto frame = spatial::input::parse_dtrack(datagram);
  if (!frame) {
    if (frame.error().message.empty()) std::abort();  // an error always says what was wrong
    return 0;
  }
  if (frame->bodies.size() > 1000) std::abort();  // the body count is bounded
  spatial::input::SampleGuard guard;
  double t = 0.0;
  for (const spatial::input::DTrackBody& b : frame->bodies) {
    // Numbers in a parsed frame are finite; the guard judges everything else.
    if (!std::isfinite(b.position_mm.x) || !std::isfinite(b.position_mm.y) || !std::isfinite(b.position_mm.z) ||
        !std::isfinite(b.quality) || b.id < 0)
      std::abort();
    (void)guard.check(t, b.position_mm, b.orientation);
    (void)guard.tracked(t);
    t += 0.01;
  }
  return 0;
}
