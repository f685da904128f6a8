#pragma once
// RetireQueue: deferred destruction of GPU objects.
//
// A Vulkan object may still be used by command buffers the GPU has not
// finished when its owner goes away. Owners therefore hand their destroy
// function to retire(): it is tagged with the submission serial being recorded
// (the next one to be submitted) and run by collect() once the GPU has
// completed that serial (the device's timeline semaphore reached it). Pure
// bookkeeping, unit-tested without a device.
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>

namespace spatial::gpu {

class RetireQueue {
 public:
  // The serial the commands being recorded now will get when submitted.
  void set_recording_serial(std::uint64_t serial);
  [[nodiscard]] std::uint64_t recording_serial() const;

  void retire(std::function<void()> destroy);
  // Runs every destroy tagged with a serial <= completed, oldest first.
  std::size_t collect(std::uint64_t completed);
  // Runs everything (after the device is idle).
  std::size_t collect_all();
  [[nodiscard]] std::size_t pending() const;

 private:
  struct Entry {
    std::uint64_t serial;
    std::function<void()> destroy;
  };
  mutable std::mutex mutex_;
  std::uint64_t recording_ = 1;
  std::deque<Entry> entries_;
};

}  // namespace spatial::gpu
