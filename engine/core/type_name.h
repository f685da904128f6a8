#pragma once
// Stable type identity for components, resources and other registered types.
//
// A type's identity is a name the programmer chooses ("spatial.StrokeSamples"),
// hashed with 64-bit FNV-1a at compile time. It is the same in every shared
// library and every run, unlike per-template static counters or typeid().
//
// Give a type its name either with a member
//     static constexpr std::string_view kTypeName = "game.Marker";
// or, for a type you cannot edit, with SPATIAL_TYPE_NAME(glm::dvec3, "glm.dvec3")
// at namespace scope (outside any namespace).
#include <concepts>
#include <cstdint>
#include <string_view>
#include <type_traits>

namespace spatial::core {

using TypeId = std::uint64_t;

constexpr TypeId fnv1a_64(std::string_view text) {
  std::uint64_t hash = 0xcbf29ce484222325ull;
  for (char c : text) {
    hash ^= static_cast<std::uint8_t>(c);
    hash *= 0x100000001b3ull;
  }
  return hash;
}

template <class T>
struct TypeName;  // specialise, or give T a static kTypeName member

template <class T>
requires requires {
  { T::kTypeName } -> std::convertible_to<std::string_view>;
}
struct TypeName<T> {
  static constexpr std::string_view value = T::kTypeName;
};

template <class T>
concept Named = requires {
  { TypeName<std::remove_cvref_t<T>>::value } -> std::convertible_to<std::string_view>;
};

template <Named T>
constexpr std::string_view type_name() {
  return TypeName<std::remove_cvref_t<T>>::value;
}

template <Named T>
constexpr TypeId type_id() {
  return fnv1a_64(type_name<T>());
}

}  // namespace spatial::core

#define SPATIAL_TYPE_NAME(Type, Name)               \
  template <>                                       \
  struct spatial::core::TypeName<Type> {            \
    static constexpr std::string_view value = Name; \
  }
