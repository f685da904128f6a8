#pragma once
// View<C...>: iterates the entities that have every component in C.
//
// It walks the smallest of the pools and looks the others up, so a view over
// (rare, common) costs the size of the rare pool. `const T` in C gives a
// const reference: read-only access that the frame graph's declared reads
// agree with. The structure is locked while each() runs (see Registry).
#include <array>
#include <cstdint>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include "engine/ecs/pool.h"
#include "engine/ecs/structure_lock.h"

namespace spatial::ecs {

template <class T>
using PoolPtrFor = std::conditional_t<std::is_const_v<T>, const Pool<std::remove_cv_t<T>>*, Pool<std::remove_cv_t<T>>*>;

template <class... C>
class View {
  static_assert(sizeof...(C) >= 1, "a view needs at least one component");

 public:
  View(StructureLock& lock, PoolPtrFor<C>... pools) : lock_(&lock), pools_(pools...) {}

  // Calls f(Entity, C&...) or f(C&...) for each matching entity.
  template <class F>
  void each(F&& f) const;

  // An upper bound of the number of matches: the smallest pool's size.
  [[nodiscard]] std::size_t size_hint() const {
    const PoolBase* lead = leading_pool();
    return lead ? lead->size() : 0;
  }
  [[nodiscard]] bool contains(Entity e) const {
    return std::apply([e](auto*... p) { return ((p != nullptr && p->contains(e)) && ...); }, pools_);
  }

 private:
  template <class F, std::size_t... I>
  void each_from(const PoolBase* lead, F& f, std::index_sequence<I...>) const;

  [[nodiscard]] const PoolBase* leading_pool() const {
    const PoolBase* lead = nullptr;
    bool missing = false;
    std::apply(
        [&](auto*... p) {
          ((p == nullptr ? (missing = true, void())
                         : (lead == nullptr || p->size() < lead->size() ? (lead = p, void()) : void())),
           ...);
        },
        pools_);
    return missing ? nullptr : lead;
  }

  StructureLock* lock_;
  std::tuple<PoolPtrFor<C>...> pools_;
};

template <class... C>
template <class F>
void View<C...>::each(F&& f) const {
  const PoolBase* lead = leading_pool();
  if (lead == nullptr) return;
  const StructureLock::Scope locked(*lock_);
  each_from(lead, f, std::index_sequence_for<C...>{});
}

template <class... C>
template <class F, std::size_t... I>
void View<C...>::each_from(const PoolBase* lead, F& f, std::index_sequence<I...>) const {
  const std::vector<Entity>& entities = lead->entities();
  const std::size_t n = entities.size();
  // Which pool leads is decided once; inside the loop only the others are looked up.
  const std::array<bool, sizeof...(C)> is_lead = {(static_cast<const PoolBase*>(std::get<I>(pools_)) == lead)...};
  for (std::size_t i = 0; i < n; ++i) {
    const Entity e = entities[i];
    std::array<std::uint32_t, sizeof...(C)> pos;
    const bool all = ((pos[I] = is_lead[I] ? static_cast<std::uint32_t>(i) : std::get<I>(pools_)->set().find(e),
                       pos[I] != SparseSet::kAbsent) &&
                      ...);
    if (!all) continue;
    if constexpr (std::is_invocable_v<F&, Entity, decltype(std::get<I>(pools_)->at_position(0))...>) {
      f(e, std::get<I>(pools_)->at_position(pos[I])...);
    } else {
      f(std::get<I>(pools_)->at_position(pos[I])...);
    }
  }
}

}  // namespace spatial::ecs
