#pragma once
// StructureLock: a nesting counter that says "entities and pools must not
// change shape now". Views hold it while iterating; the frame graph holds it
// while a phase runs. Thread-safe.
#include <atomic>

namespace spatial::ecs {

class StructureLock {
 public:
  void lock() { count_.fetch_add(1, std::memory_order_acq_rel); }
  void unlock() { count_.fetch_sub(1, std::memory_order_acq_rel); }
  [[nodiscard]] bool locked() const { return count_.load(std::memory_order_acquire) > 0; }

  class Scope {
   public:
    explicit Scope(StructureLock& lock) : lock_(lock) { lock_.lock(); }
    ~Scope() { lock_.unlock(); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    StructureLock& lock_;
  };

 private:
  std::atomic<int> count_{0};
};

}  // namespace spatial::ecs
