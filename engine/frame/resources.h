#pragma once
// Resources: per-world singletons that systems share (the latest tracker
// samples, the eye points, the draw lists). Keyed by stable type name like
// components, and declared in systems' Reads/Writes like components.
//
// Contract: emplace() is done during set-up, outside frame execution; get()
// of a missing resource is a contract violation naming it. Not thread-safe for
// emplace; concurrent get() of different resources is fine.
#include <memory>
#include <string>
#include <unordered_map>
#include <utility>

#include "engine/core/assert.h"
#include "engine/core/type_name.h"

namespace spatial::frame {

class Resources {
 public:
  template <class T, class... Args>
  T& emplace(Args&&... args) {
    auto holder = std::make_unique<Holder<T>>(std::forward<Args>(args)...);
    T& ref = holder->value;
    items_[core::type_id<T>()] = std::move(holder);
    return ref;
  }
  template <class T>
  [[nodiscard]] T* try_get() {
    auto it = items_.find(core::type_id<T>());
    return it == items_.end() ? nullptr : &static_cast<Holder<std::remove_cv_t<T>>*>(it->second.get())->value;
  }
  template <class T>
  [[nodiscard]] T& get() {
    T* value = try_get<T>();
    SPATIAL_ASSERT(value != nullptr, "resource '" + std::string(core::type_name<T>()) + "' was never emplaced");
    return *value;
  }
  template <class T>
  [[nodiscard]] bool has() const {
    return items_.contains(core::type_id<T>());
  }

 private:
  struct HolderBase {
    virtual ~HolderBase() = default;
  };
  template <class T>
  struct Holder final : HolderBase {
    template <class... Args>
    explicit Holder(Args&&... args) : value{std::forward<Args>(args)...} {}
    T value;
  };
  std::unordered_map<core::TypeId, std::unique_ptr<HolderBase>> items_;
};

}  // namespace spatial::frame
