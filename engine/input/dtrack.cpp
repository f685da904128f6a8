#include "engine/input/dtrack.h"

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <glm/mat3x3.hpp>

namespace spatial::input {

namespace {

struct Cursor {
  std::string_view s;
  std::size_t i = 0;
  void skip() {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t')) ++i;
  }
  bool expect(char c) {
    skip();
    if (i < s.size() && s[i] == c) return ++i, true;
    return false;
  }
  bool number(double& out) {
    skip();
    if (i >= s.size()) return false;
    const std::string token(s.substr(i, std::min<std::size_t>(40, s.size() - i)));
    char* end = nullptr;
    out = std::strtod(token.c_str(), &end);
    if (end == token.c_str()) return false;
    i += static_cast<std::size_t>(end - token.c_str());
    return std::isfinite(out);
  }
};

}  // namespace

Result<DTrackFrame> parse_dtrack(std::string_view text) {
  DTrackFrame f;
  bool have_frame = false;
  int line_no = 0;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t end = std::min(text.find_first_of("\r\n", pos), text.size());
    const std::string_view line = text.substr(pos, end - pos);
    pos = end + 1;
    ++line_no;
    if (line.empty()) continue;
    auto error = [&](const std::string& what) {
      return make_error("DTrack datagram line " + std::to_string(line_no) + ": " + what);
    };
    const std::size_t sp = line.find(' ');
    const std::string_view kind = line.substr(0, sp);
    Cursor c{line, sp == std::string_view::npos ? line.size() : sp};
    if (kind == "fr") {
      double v;
      // Bounded before the cast: a double beyond the integer's range would be undefined behaviour.
      if (!c.number(v) || v < 0 || v > 9007199254740992.0 || v != std::floor(v)) return error("bad frame counter");
      f.frame = static_cast<std::uint64_t>(v);
      have_frame = true;
    } else if (kind == "ts") {
      double v;
      if (!c.number(v)) return error("bad timestamp");
      f.timestamp_s = v;
    } else if (kind == "6d") {
      double count;
      if (!c.number(count) || count < 0 || count > 1000) return error("bad 6d body count");
      for (int b = 0; b < static_cast<int>(count); ++b) {
        DTrackBody body;
        double id, v[6], m[9];
        if (!c.expect('[') || !c.number(id) || !c.number(body.quality) || !c.expect(']'))
          return error("6d body " + std::to_string(b) + ": expected [id quality]");
        if (!c.expect('[')) return error("6d body " + std::to_string(b) + ": expected [x y z eta theta phi]");
        for (double& x : v)
          if (!c.number(x)) return error("6d body " + std::to_string(b) + ": bad position or angle");
        if (!c.expect(']') || !c.expect('['))
          return error("6d body " + std::to_string(b) + ": expected the rotation matrix");
        for (double& x : m)
          if (!c.number(x)) return error("6d body " + std::to_string(b) + ": bad rotation matrix entry");
        if (!c.expect(']')) return error("6d body " + std::to_string(b) + ": unterminated rotation matrix");
        if (id < 0 || id >= 1e9 || id != std::floor(id)) return error("6d body " + std::to_string(b) + ": bad body id");
        body.id = static_cast<int>(id);
        body.position_mm = {v[0], v[1], v[2]};
        // b0..b8 column by column: glm is column-major too.
        const glm::dmat3 r(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
        body.orientation = glm::normalize(glm::quat_cast(r));
        f.bodies.push_back(body);
      }
    }
  }
  if (!have_frame) return make_error("DTrack datagram without a frame counter ('fr' line)");
  return f;
}

Result<DTrackReceiver> DTrackReceiver::open(std::uint16_t port) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  if (fd < 0) return make_error(std::string("DTrack: cannot create a UDP socket: ") + std::strerror(errno));
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_ANY);
  addr.sin_port = htons(port);
  if (::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    const std::string why = std::strerror(errno);
    ::close(fd);
    return make_error("DTrack: cannot listen on UDP port " + std::to_string(port) + ": " + why);
  }
  socklen_t len = sizeof addr;
  ::getsockname(fd, reinterpret_cast<sockaddr*>(&addr), &len);
  return DTrackReceiver(fd, ntohs(addr.sin_port));
}

DTrackReceiver::DTrackReceiver(DTrackReceiver&& o) noexcept : fd_(o.fd_), port_(o.port_) { o.fd_ = -1; }
DTrackReceiver& DTrackReceiver::operator=(DTrackReceiver&& o) noexcept {
  if (this != &o) {
    if (fd_ >= 0) ::close(fd_);
    fd_ = o.fd_, port_ = o.port_, o.fd_ = -1;
  }
  return *this;
}
DTrackReceiver::~DTrackReceiver() {
  if (fd_ >= 0) ::close(fd_);
}

Result<std::optional<DTrackFrame>> DTrackReceiver::receive(int timeout_ms) {
  DTrackBatch batch = receive_all(timeout_ms);
  if (batch.malformed > 0 && !batch.newest) return make_error(batch.last_error);
  return std::move(batch.newest);
}

DTrackBatch DTrackReceiver::receive_all(int timeout_ms) {
  DTrackBatch batch;
  pollfd p{fd_, POLLIN, 0};
  if (::poll(&p, 1, timeout_ms) <= 0) return batch;
  static thread_local char buf[65536];
  // Drain the queue; only the newest good pose matters, but every datagram is
  // parsed so that each malformed one is counted. Bounded, so a flood cannot
  // hold the frame (DTrack sends at most a few hundred a second).
  for (int k = 0; k < 4096; ++k) {
    const ssize_t n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
    if (n < 0) break;
    ++batch.datagrams;
    auto f = parse_dtrack(std::string_view(buf, static_cast<std::size_t>(n)));
    if (f) {
      batch.newest = std::move(*f);
    } else {
      ++batch.malformed;
      batch.last_error = f.error().message;
    }
  }
  return batch;
}

}  // namespace spatial::input
