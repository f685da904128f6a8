#pragma once
// ART DTrack's UDP ASCII output, the network tracker of many automotive VR
// labs. A datagram holds lines such as
//   fr 21753
//   ts 39596.024831
//   6d 2 [0 1.000][326.8 -187.2 -49.8 -109.7 -60.7 125.9][-0.130 0.984 -0.125 0.353 0.163 0.921 0.927 0.071 -0.368] [1
//   -1.000][...][...]
// 6d: the body count, then per body [id quality][x y z (mm) and three angles
// (ignored)][the rotation matrix b0..b8, column by column]. Quality -1 means
// not tracked. Other line kinds (6dcal, 3d, gl, 6df, ...) are skipped.
#include <array>
#include <cstdint>
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/result.h"

namespace spatial::input {

struct DTrackBody {
  int id = 0;
  double quality = -1.0;
  glm::dvec3 position_mm{0.0};
  glm::dquat orientation{1.0, 0.0, 0.0, 0.0};
  bool tracked() const { return quality >= 0.0; }
};

struct DTrackFrame {
  std::uint64_t frame = 0;
  std::optional<double> timestamp_s;
  std::vector<DTrackBody> bodies;
};

// Parses one datagram; errors name the line and what was wrong. Any bytes
// give a frame or an error (tests/fuzz/dtrack_datagram): numbers must be
// finite, the frame counter an integer in [0, 2^53], body ids in [0, 1e9).
Result<DTrackFrame> parse_dtrack(std::string_view datagram);

// What one receive_all() found in the socket's queue.
struct DTrackBatch {
  std::optional<DTrackFrame> newest;  // the newest datagram that parsed
  int datagrams = 0;                  // datagrams read, good or not
  int malformed = 0;                  // of them, the ones that did not parse
  std::string last_error;             // the newest parse error (empty: none)
};

// A UDP socket receiving DTrack datagrams (POSIX). receive() waits up to
// `timeout_ms` and returns the newest frame that arrived (older queued ones
// are dropped: only the latest pose matters).
class DTrackReceiver {
 public:
  static Result<DTrackReceiver> open(std::uint16_t port);  // 0: any free port
  DTrackReceiver(DTrackReceiver&& other) noexcept;
  DTrackReceiver& operator=(DTrackReceiver&& other) noexcept;
  ~DTrackReceiver();

  std::uint16_t port() const { return port_; }
  // Nothing within the timeout: an empty optional. A malformed newest
  // datagram is an error (the caller logs it and goes on).
  Result<std::optional<DTrackFrame>> receive(int timeout_ms);
  // Waits up to `timeout_ms`, then drains the queue: every datagram is parsed
  // (so each malformed one is counted) and the newest good frame kept.
  DTrackBatch receive_all(int timeout_ms);

 private:
  DTrackReceiver(int fd, std::uint16_t port) : fd_(fd), port_(port) {}
  int fd_ = -1;
  std::uint16_t port_ = 0;
};

}  // namespace spatial::input
