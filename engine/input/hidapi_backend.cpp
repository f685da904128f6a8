// The real HID backend: hidapi (hidraw). No 3D mouse exists on the CI
// machines, so this file is exercised only by hand; the logic above it is
// tested through the replay backend.
#include <hidapi.h>

#include <cerrno>
#include <cstring>
#include <cwchar>

#include "engine/input/nav_device.h"

namespace spatial::input {

namespace {

std::string narrow(const wchar_t* w) {
  std::string out;
  if (!w) return out;
  for (; *w; ++w) out += (*w < 128) ? static_cast<char>(*w) : '?';
  return out;
}

class HidapiConnection final : public HidConnection {
 public:
  explicit HidapiConnection(hid_device* d) : d_(d) {}
  ~HidapiConnection() override { hid_close(d_); }
  int read(std::span<std::uint8_t> buffer, int timeout_ms) override {
    return hid_read_timeout(d_, buffer.data(), buffer.size(), timeout_ms);
  }

 private:
  hid_device* d_;
};

class HidapiBackend final : public HidBackend {
 public:
  HidapiBackend() { hid_init(); }
  ~HidapiBackend() override { hid_exit(); }
  std::vector<HidDeviceInfo> enumerate() override {
    std::vector<HidDeviceInfo> out;
    hid_device_info* list = hid_enumerate(0, 0);
    for (hid_device_info* d = list; d; d = d->next)
      out.push_back({d->vendor_id, d->product_id, d->path ? d->path : "", narrow(d->product_string)});
    hid_free_enumeration(list);
    return out;
  }
  std::unique_ptr<HidConnection> open(const HidDeviceInfo& info, HidOpenError& error) override {
    hid_device* d = hid_open_path(info.path.c_str());
    if (!d) {
      error.message = narrow(hid_error(nullptr));
      error.permission_denied = error.message.find("ermission") != std::string::npos || errno == EACCES;
      return nullptr;
    }
    hid_set_nonblocking(d, 1);
    return std::make_unique<HidapiConnection>(d);
  }
};

}  // namespace

std::unique_ptr<HidBackend> make_hidapi_backend() { return std::make_unique<HidapiBackend>(); }

}  // namespace spatial::input
