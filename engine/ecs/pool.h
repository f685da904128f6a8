#pragma once
// Component pools: one per component type, a SparseSet plus a packed array of
// values kept in the same order as the set's dense entities.
#include <cstdint>
#include <memory>
#include <string_view>
#include <utility>
#include <vector>

#include "engine/core/assert.h"
#include "engine/core/type_name.h"
#include "engine/ecs/signal.h"
#include "engine/ecs/sparse_set.h"

namespace spatial::ecs {

using core::TypeId;

// Type-erased face of a pool: what the registry needs to destroy entities and
// what views and tools need to inspect a pool without knowing its type.
class PoolBase {
 public:
  PoolBase(TypeId id, std::string_view name, std::size_t value_size) : id_(id), name_(name), value_size_(value_size) {}
  virtual ~PoolBase() = default;
  PoolBase(const PoolBase&) = delete;
  PoolBase& operator=(const PoolBase&) = delete;

  [[nodiscard]] TypeId id() const { return id_; }
  [[nodiscard]] std::string_view name() const { return name_; }
  [[nodiscard]] std::size_t value_size() const { return value_size_; }
  [[nodiscard]] bool contains(Entity e) const { return set_.contains(e); }
  [[nodiscard]] std::size_t size() const { return set_.size(); }
  [[nodiscard]] const std::vector<Entity>& entities() const { return set_.dense(); }
  [[nodiscard]] const SparseSet& set() const { return set_; }

  // Removes e's component if present (firing on_destroy first). Returns whether it was there.
  virtual bool erase(Registry& registry, Entity e) = 0;
  // Copies e's component to other (replacing any). Precondition: contains(e).
  virtual void copy(Registry& registry, Entity e, Entity other) = 0;

  Signal on_construct;
  Signal on_destroy;

 protected:
  SparseSet set_;

 private:
  TypeId id_;
  std::string_view name_;
  std::size_t value_size_;
};

template <class T>
class Pool final : public PoolBase {
  static_assert(std::is_same_v<T, std::remove_cvref_t<T>>, "Pool holds plain value types");
  static_assert(std::is_move_constructible_v<T> && std::is_move_assignable_v<T>, "components must be movable");

 public:
  Pool() : PoolBase(core::type_id<T>(), core::type_name<T>(), sizeof(T)) {}

  [[nodiscard]] T* find(Entity e) {
    const std::uint32_t pos = set_.find(e);
    return pos == SparseSet::kAbsent ? nullptr : &values_[pos];
  }
  [[nodiscard]] const T* find(Entity e) const {
    const std::uint32_t pos = set_.find(e);
    return pos == SparseSet::kAbsent ? nullptr : &values_[pos];
  }
  [[nodiscard]] T& at_position(std::uint32_t pos) { return values_[pos]; }
  [[nodiscard]] const T& at_position(std::uint32_t pos) const { return values_[pos]; }
  [[nodiscard]] std::vector<T>& values() { return values_; }
  [[nodiscard]] const std::vector<T>& values() const { return values_; }

  // Inserts or replaces. Returns the stored value and whether it was new.
  template <class... Args>
  std::pair<T*, bool> assign(Entity e, Args&&... args) {
    const std::uint32_t pos = set_.find(e);
    if (pos != SparseSet::kAbsent) {
      values_[pos] = T{std::forward<Args>(args)...};
      return {&values_[pos], false};
    }
    set_.insert(e);
    values_.push_back(T{std::forward<Args>(args)...});
    return {&values_.back(), true};
  }

  bool erase(Registry& registry, Entity e) override {
    const std::uint32_t pos = set_.find(e);
    if (pos == SparseSet::kAbsent) return false;
    on_destroy.fire(registry, e);
    // An observer may not remove the component it is told about; re-find in
    // case it changed the pool (it must not, but the check is cheap).
    const std::uint32_t now = set_.find(e);
    SPATIAL_ASSERT(now != SparseSet::kAbsent, "an on_destroy observer removed the component being destroyed");
    const std::uint32_t last = set_.swap_remove_at(now);
    if (now != last) values_[now] = std::move(values_[last]);
    values_.pop_back();
    return true;
  }

  void copy(Registry& registry, Entity e, Entity other) override;

 private:
  std::vector<T> values_;
};

}  // namespace spatial::ecs
