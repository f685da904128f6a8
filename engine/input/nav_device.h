#pragma once
// The 6-axis navigation device (a 3Dconnexion "3D mouse") over HID.
//
// Reports, both layouts:
//  - 7-byte:  id 1 = translation x, y, z; id 2 = rotation x, y, z (int16 LE each);
//  - 13-byte: id 1 = translation then rotation in one report;
//  - id 3 = buttons (a little-endian bitmask).
// Axes are scaled by `full_scale` (about 350 counts) into [-1, 1], with a dead
// zone around 0. HID access sits behind HidBackend, so tests replay recorded
// report bytes and simulate unplugging; make_hidapi_backend() is the real one.
// NavDevice never switches sources on its own: it only (re)connects to a
// 3Dconnexion device.
#include <cstdint>
#include <glm/vec3.hpp>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/core/result.h"

namespace spatial::input {

struct NavState {
  glm::dvec3 translation{0.0};  // [-1, 1] per axis
  glm::dvec3 rotation{0.0};
  std::uint32_t buttons = 0;
  bool connected = false;
};

struct NavOptions {
  double full_scale = 350.0;
  double dead_zone = 0.04;  // fraction of full scale; values inside read 0, outside are rescaled
  double reconnect_interval_s = 1.0;
};

// Applies one input report to the state; false if the report is not a 3D
// mouse report (unknown id or length).
bool apply_nav_report(std::span<const std::uint8_t> report, const NavOptions& options, NavState& state);

struct HidDeviceInfo {
  std::uint16_t vendor = 0, product = 0;
  std::string path, name;
};
bool is_3dconnexion(std::uint16_t vendor, std::uint16_t product);

class HidConnection {
 public:
  virtual ~HidConnection() = default;
  // Bytes read into `buffer` (0 = nothing within the timeout), or -1 when the
  // device is gone.
  virtual int read(std::span<std::uint8_t> buffer, int timeout_ms) = 0;
};

struct HidOpenError {
  std::string message;
  bool permission_denied = false;
};

class HidBackend {
 public:
  virtual ~HidBackend() = default;
  virtual std::vector<HidDeviceInfo> enumerate() = 0;
  virtual std::unique_ptr<HidConnection> open(const HidDeviceInfo& device, HidOpenError& error) = 0;
};

std::unique_ptr<HidBackend> make_hidapi_backend();

class NavDevice {
 public:
  NavDevice(HidBackend& backend, NavOptions options = {});
  // Reads every pending report; tries to (re)connect at most once per
  // reconnect_interval_s while disconnected. Unplugging zeroes the motion at once.
  void poll(double now_s);
  const NavState& state() const { return state_; }
  // A one-time hint for the user (e.g. the udev rule after a permission
  // failure); empty once taken.
  std::optional<std::string> take_hint();
  const std::string& device_name() const { return name_; }

 private:
  void disconnect();

  HidBackend& backend_;
  NavOptions options_;
  std::unique_ptr<HidConnection> connection_;
  NavState state_;
  std::string name_;
  double next_attempt_s_ = -1e300;
  bool hint_given_ = false;
  std::optional<std::string> hint_;
};

inline constexpr const char* kUdevHint =
    "the 3D mouse was found but cannot be opened (permission denied). Allow access with a udev rule, e.g. "
    "/etc/udev/rules.d/70-3dconnexion.rules:\n"
    "  KERNEL==\"hidraw*\", ATTRS{idVendor}==\"256f\", MODE=\"0660\", TAG+=\"uaccess\"\n"
    "  KERNEL==\"hidraw*\", ATTRS{idVendor}==\"046d\", ATTRS{idProduct}==\"c6*\", MODE=\"0660\", TAG+=\"uaccess\"\n"
    "then run: udevadm control --reload && udevadm trigger, and plug the device in again";

}  // namespace spatial::input
