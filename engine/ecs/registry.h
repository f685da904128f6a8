#pragma once
// Registry: owns entities and one pool per component type.
//
// Contracts:
// - Component types are plain movable structs with a stable name (see
//   engine/core/type_name.h). Pools are created on first emplace() or by
//   ensure_pool<T>(); nothing in engine/ lists every component.
// - Structural changes (create, destroy, emplace, remove) are forbidden while
//   the structure is locked: during View::each() and while the frame graph runs
//   a phase. Inside systems record them in a CommandBuffer instead; the frame
//   graph applies it at the phase's sync point. Breaking this aborts with a
//   message (a programmer error, never silent corruption).
// - Reading and writing component values of existing entities is allowed while
//   locked; the frame graph makes sure only one system writes a type at a time.
// - Observers: on_construct<T>() fires after a T is added to an entity,
//   on_destroy<T>() before it is removed (the value is still readable).
// - Not thread-safe for structural changes; concurrent reads and value writes
//   to different pools are fine.
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <vector>

#include "engine/core/assert.h"
#include "engine/core/type_name.h"
#include "engine/ecs/entity.h"
#include "engine/ecs/pool.h"
#include "engine/ecs/structure_lock.h"
#include "engine/ecs/view.h"

namespace spatial::ecs {

class Registry {
 public:
  Registry() = default;
  ~Registry();
  Registry(const Registry&) = delete;
  Registry& operator=(const Registry&) = delete;

  // --- entities -----------------------------------------------------------
  Entity create();
  // Removes all components (observers fire) and invalidates every handle to e.
  // Destroying an invalid handle is a contract violation; use destroy_if_valid.
  // While e is being destroyed its on_destroy observers still see it valid
  // with its other components; one that destroys e again does nothing more,
  // one that adds a component to it sees that component removed too (and
  // observed) before e goes; observers may add pools (new component types).
  void destroy(Entity e);
  bool destroy_if_valid(Entity e);
  [[nodiscard]] bool valid(Entity e) const {
    return e.index() < versions_.size() && alive_[e.index()] && versions_[e.index()] == e.version();
  }
  [[nodiscard]] std::size_t alive_count() const { return alive_count_; }
  // Every live entity, in slot order.
  template <class F>
  void each_entity(F&& f) const {
    for (std::uint32_t i = 0; i < versions_.size(); ++i)
      if (alive_[i]) f(Entity(i, versions_[i]));
  }

  // --- components -----------------------------------------------------------
  // Adds T to e, or replaces the existing value. Fires on_construct<T> if new.
  template <class T, class... Args>
  T& emplace(Entity e, Args&&... args) {
    check_structural("emplace", core::type_name<T>());
    SPATIAL_ASSERT(valid(e), "emplace on an invalid entity handle");
    auto& p = ensure_pool<T>();
    auto [value, inserted] = p.assign(e, std::forward<Args>(args)...);
    if (inserted && !p.on_construct.empty()) {
      p.on_construct.fire(*this, e);
      value = p.find(e);  // an observer may have grown the pool
      if (value == nullptr) [[unlikely]]
        observer_took_component("emplace", core::type_name<T>());
    }
    return *value;
  }

  // Removes T from e if present. Returns whether it was present.
  template <class T>
  bool remove(Entity e) {
    check_structural("remove", core::type_name<T>());
    auto* p = find_pool<T>();
    return p != nullptr && p->erase(*this, e);
  }

  template <class T>
  [[nodiscard]] T& get(Entity e) {
    T* value = try_get<T>(e);
    SPATIAL_ASSERT(value != nullptr, "get<T>() on an entity without that component");
    return *value;
  }
  template <class T>
  [[nodiscard]] const T& get(Entity e) const {
    const T* value = try_get<T>(e);
    SPATIAL_ASSERT(value != nullptr, "get<T>() on an entity without that component");
    return *value;
  }
  template <class T>
  [[nodiscard]] T* try_get(Entity e) {
    auto* p = find_pool<T>();
    return p ? p->find(e) : nullptr;
  }
  template <class T>
  [[nodiscard]] const T* try_get(Entity e) const {
    const auto* p = find_pool<T>();
    return p ? p->find(e) : nullptr;
  }
  template <class T>
  [[nodiscard]] bool has(Entity e) const {
    const auto* p = find_pool<T>();
    return p != nullptr && p->contains(e);
  }

  // Copies every component of src to dst (observers fire). For object.copy.
  void copy_components(Entity src, Entity dst);

  // --- pools ------------------------------------------------------------------
  template <class T>
  Pool<std::remove_cvref_t<T>>& ensure_pool() {
    using U = std::remove_cvref_t<T>;
    if (auto* p = find_pool<U>()) return *p;
    return static_cast<Pool<U>&>(add_pool(std::make_unique<Pool<U>>()));
  }
  template <class T>
  [[nodiscard]] Pool<std::remove_cvref_t<T>>* find_pool() {
    PoolBase* p = find_pool(core::type_id<T>());
    check_pool_type(p, core::type_name<T>(), sizeof(std::remove_cvref_t<T>));
    return static_cast<Pool<std::remove_cvref_t<T>>*>(p);
  }
  template <class T>
  [[nodiscard]] const Pool<std::remove_cvref_t<T>>* find_pool() const {
    const PoolBase* p = find_pool(core::type_id<T>());
    check_pool_type(p, core::type_name<T>(), sizeof(std::remove_cvref_t<T>));
    return static_cast<const Pool<std::remove_cvref_t<T>>*>(p);
  }
  [[nodiscard]] PoolBase* find_pool(core::TypeId id);
  [[nodiscard]] const PoolBase* find_pool(core::TypeId id) const;
  // Adds a pool made elsewhere (the frame graph pre-creates declared pools).
  // Two different names with the same hash abort with both names.
  PoolBase& add_pool(std::unique_ptr<PoolBase> pool);
  [[nodiscard]] std::vector<const PoolBase*> pools() const;

  // --- views ------------------------------------------------------------------
  // View over entities that have all of C...; `const T` gives read-only access.
  template <class... C>
  [[nodiscard]] View<C...> view() {
    return View<C...>(structure_lock_, find_pool<std::remove_cv_t<C>>()...);
  }

  // --- observers ----------------------------------------------------------------
  template <class T>
  Signal& on_construct() {
    return ensure_pool<T>().on_construct;
  }
  template <class T>
  Signal& on_destroy() {
    return ensure_pool<T>().on_destroy;
  }

  // --- structure lock ---------------------------------------------------------
  // Nested; thread-safe (several views may iterate concurrently).
  [[nodiscard]] StructureLock& structure_lock() { return structure_lock_; }
  [[nodiscard]] bool structure_locked() const { return structure_lock_.locked(); }

 private:
  void check_structural(const char* operation, std::string_view type) const;
  // Aborts if the pool found under a type's id belongs to another type (a name
  // hash collision or one name used for two types).
  static void check_pool_type(const PoolBase* pool, std::string_view name, std::size_t size) {
    if (pool != nullptr && (pool->value_size() != size || pool->name() != name)) [[unlikely]]
      pool_type_mismatch(*pool, name);
  }
  [[noreturn]] static void pool_type_mismatch(const PoolBase& pool, std::string_view name);
  // An on_construct observer destroyed the entity, or removed the component, being emplaced.
  [[noreturn]] static void observer_took_component(const char* operation, std::string_view name);
  // Erases every component of e, pass after pass while observers add more.
  void erase_all(Entity e);

  std::vector<std::uint32_t> versions_;
  std::vector<std::uint8_t> alive_;  // 0 free, 1 alive, 2 being destroyed (still valid)
  std::vector<std::uint32_t> free_slots_;
  std::size_t alive_count_ = 0;
  std::unordered_map<core::TypeId, std::unique_ptr<PoolBase>> pools_;
  std::vector<PoolBase*> pool_order_;  // creation order, for deterministic destroy
  StructureLock structure_lock_;
};

template <class T>
void Pool<T>::copy(Registry& registry, Entity e, Entity other) {
  if constexpr (std::is_copy_constructible_v<T>) {
    const T* value = find(e);
    SPATIAL_ASSERT(value != nullptr, "copy() of a component the entity does not have");
    T duplicate = *value;
    registry.emplace<T>(other, std::move(duplicate));
  } else {
    SPATIAL_ASSERT(false, "copy() of a move-only component type");
  }
}

}  // namespace spatial::ecs
