#pragma once
// Declared data access of a system: which component types and resources it
// reads and writes. The frame graph orders and parallelises systems from these
// declarations alone, so they must be complete; the typed Context<S> checks at
// compile time that a system touches nothing it did not declare.
#include <memory>
#include <string>
#include <type_traits>
#include <vector>

#include "engine/core/type_name.h"
#include "engine/ecs/pool.h"

namespace spatial::frame {

template <class... T>
struct TypeList {};

template <class List, class T>
struct ListContains;
template <class T, class... U>
struct ListContains<TypeList<U...>, T> : std::bool_constant<(std::is_same_v<std::remove_cv_t<T>, U> || ...)> {};
template <class List, class T>
inline constexpr bool list_contains_v = ListContains<List, T>::value;

// One declared item. make_pool is set for movable types so the graph can
// create their pools before a phase runs (pools must not appear while systems
// run in parallel); it is null for items declared only by name.
struct AccessEntry {
  core::TypeId id = 0;
  std::string name;
  std::unique_ptr<ecs::PoolBase> (*make_pool)() = nullptr;
};

template <class T>
AccessEntry access_entry() {
  using U = std::remove_cvref_t<T>;
  AccessEntry entry{core::type_id<U>(), std::string(core::type_name<U>()), nullptr};
  if constexpr (std::is_move_constructible_v<U> && std::is_move_assignable_v<U> && !std::is_const_v<U>) {
    entry.make_pool = []() -> std::unique_ptr<ecs::PoolBase> { return std::make_unique<ecs::Pool<U>>(); };
  }
  return entry;
}

// An item known only by name (for systems declared at run time, e.g. plugins
// and benchmarks). Its id is the same as a typed item with that name.
inline AccessEntry named_access(std::string name) {
  AccessEntry entry;
  entry.id = core::fnv1a_64(name);
  entry.name = std::move(name);
  return entry;
}

template <class... T>
std::vector<AccessEntry> access_entries(TypeList<T...>) {
  std::vector<AccessEntry> entries;
  (entries.push_back(access_entry<T>()), ...);
  return entries;
}

}  // namespace spatial::frame
