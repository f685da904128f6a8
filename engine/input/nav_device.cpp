#include "engine/input/nav_device.h"

#include <algorithm>
#include <cmath>

namespace spatial::input {

namespace {
double axis(std::span<const std::uint8_t> r, std::size_t at, const NavOptions& o) {
  const auto raw = static_cast<std::int16_t>(static_cast<std::uint16_t>(r[at] | (r[at + 1] << 8)));
  const double v = std::clamp(raw / o.full_scale, -1.0, 1.0);
  const double mag = std::abs(v);
  if (mag <= o.dead_zone) return 0.0;
  return std::copysign((mag - o.dead_zone) / (1.0 - o.dead_zone), v);
}
glm::dvec3 triple(std::span<const std::uint8_t> r, std::size_t at, const NavOptions& o) {
  return {axis(r, at, o), axis(r, at + 2, o), axis(r, at + 4, o)};
}
}  // namespace

bool apply_nav_report(std::span<const std::uint8_t> r, const NavOptions& o, NavState& s) {
  if (r.empty()) return false;
  switch (r[0]) {
    case 1:
      if (r.size() >= 13) {
        s.translation = triple(r, 1, o);
        s.rotation = triple(r, 7, o);
        return true;
      }
      if (r.size() >= 7) {
        s.translation = triple(r, 1, o);
        return true;
      }
      return false;
    case 2:
      if (r.size() < 7) return false;
      s.rotation = triple(r, 1, o);
      return true;
    case 3: {
      std::uint32_t b = 0;
      for (std::size_t k = 1; k < r.size() && k <= 4; ++k) b |= static_cast<std::uint32_t>(r[k]) << (8 * (k - 1));
      s.buttons = b;
      return true;
    }
    default:
      return false;
  }
}

bool is_3dconnexion(std::uint16_t vendor, std::uint16_t product) {
  if (vendor == 0x256f) return true;   // 3Dconnexion's own id: every product is a 3D mouse
  if (vendor != 0x046d) return false;  // Logitech: only the 3Dconnexion-era products
  static constexpr std::uint16_t kLogitech3d[] = {0xc603, 0xc605, 0xc606, 0xc621, 0xc623, 0xc625,
                                                  0xc626, 0xc627, 0xc628, 0xc629, 0xc62b, 0xc640};
  return std::find(std::begin(kLogitech3d), std::end(kLogitech3d), product) != std::end(kLogitech3d);
}

NavDevice::NavDevice(HidBackend& backend, NavOptions options) : backend_(backend), options_(options) {}

void NavDevice::disconnect() {
  connection_.reset();
  state_ = NavState{};  // motion stops at once
}

void NavDevice::poll(double now) {
  if (!connection_) {
    if (now < next_attempt_s_) return;
    next_attempt_s_ = now + options_.reconnect_interval_s;
    for (const HidDeviceInfo& d : backend_.enumerate()) {
      if (!is_3dconnexion(d.vendor, d.product)) continue;
      HidOpenError error;
      connection_ = backend_.open(d, error);
      if (connection_) {
        name_ = d.name;
        state_ = NavState{};
        state_.connected = true;
        break;
      }
      if (error.permission_denied && !hint_given_) {
        hint_ = std::string(kUdevHint);
        hint_given_ = true;
      }
    }
    if (!connection_) return;
  }
  std::uint8_t buffer[64];
  for (int guard = 0; guard < 256; ++guard) {
    const int n = connection_->read(buffer, 0);
    if (n < 0) {
      disconnect();  // unplugged: zero motion now, try again later
      next_attempt_s_ = now + options_.reconnect_interval_s;
      return;
    }
    if (n == 0) break;
    apply_nav_report(std::span<const std::uint8_t>(buffer, static_cast<std::size_t>(n)), options_, state_);
  }
}

std::optional<std::string> NavDevice::take_hint() {
  auto h = std::move(hint_);
  hint_.reset();
  return h;
}

}  // namespace spatial::input
