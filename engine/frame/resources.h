#pragma once
// Resources: per-world singletons that systems share (the latest tracker
// samples, the eye points, the draw lists). Keyed by stable type name like
// components, and declared in systems' Reads/Writes like components.
//
// Contract: emplace() is done during set-up, outside frame execution; get()
// of a missing resource is a contract violation naming it. Two types whose
// names hash alike (or one name given to two types) are a contract violation
// naming both, at the second's emplace or get, never a silent alias. Not
// thread-safe for emplace; concurrent get() of different resources is fine.
#include <cstddef>
#include <memory>
#include <string_view>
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
    if (auto it = items_.find(core::type_id<T>()); it != items_.end()) check_same<T>(*it->second);
    auto holder = std::make_unique<Holder<T>>(std::forward<Args>(args)...);
    T& ref = holder->value;
    items_[core::type_id<T>()] = std::move(holder);
    return ref;
  }
  template <class T>
  [[nodiscard]] T* try_get() {
    auto it = items_.find(core::type_id<T>());
    if (it == items_.end()) return nullptr;
    check_same<std::remove_cv_t<T>>(*it->second);
    return &static_cast<Holder<std::remove_cv_t<T>>*>(it->second.get())->value;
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
    explicit HolderBase(std::string_view type_name, std::size_t type_size) : name(type_name), size(type_size) {}
    virtual ~HolderBase() = default;
    std::string_view name;  // the stored type's name (a literal: kTypeName)
    std::size_t size;
  };
  template <class T>
  struct Holder final : HolderBase {
    template <class... Args>
    explicit Holder(Args&&... args) : HolderBase(core::type_name<T>(), sizeof(T)), value{std::forward<Args>(args)...} {}
    T value;
  };
  // The item under T's id holds a T: its name and size agree.
  template <class T>
  static void check_same(const HolderBase& held) {
    if (held.name != core::type_name<T>() || held.size != sizeof(T)) [[unlikely]]
      core::contract_violation("resource types have distinct names",
                               "resource '" + std::string(core::type_name<T>()) + "' has the id of resource '" +
                                   std::string(held.name) +
                                   "' (the same name hash, or one name used for two types); rename one",
                               __FILE__, __LINE__);
  }
  std::unordered_map<core::TypeId, std::unique_ptr<HolderBase>> items_;
};

}  // namespace spatial::frame
