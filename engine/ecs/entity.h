#pragma once
// Entity handles: a 32-bit slot index plus a 32-bit version.
//
// Destroying an entity bumps the version of its slot, so every handle to the
// old entity stops being valid() even after the slot is reused; a stale handle
// is detected instead of silently aliasing a new object.
#include <cstdint>
#include <functional>

namespace spatial::ecs {

class Entity {
 public:
  static constexpr std::uint32_t kNullIndex = 0xffffffffu;

  constexpr Entity() = default;
  constexpr Entity(std::uint32_t index, std::uint32_t version) : index_(index), version_(version) {}

  [[nodiscard]] constexpr std::uint32_t index() const { return index_; }
  [[nodiscard]] constexpr std::uint32_t version() const { return version_; }
  [[nodiscard]] constexpr bool is_null() const { return index_ == kNullIndex; }
  [[nodiscard]] constexpr std::uint64_t raw() const { return (static_cast<std::uint64_t>(version_) << 32) | index_; }
  static constexpr Entity from_raw(std::uint64_t raw) {
    return Entity(static_cast<std::uint32_t>(raw & 0xffffffffu), static_cast<std::uint32_t>(raw >> 32));
  }

  friend constexpr bool operator==(Entity, Entity) = default;

 private:
  std::uint32_t index_ = kNullIndex;
  std::uint32_t version_ = 0;
};

inline constexpr Entity kNullEntity{};

}  // namespace spatial::ecs

template <>
struct std::hash<spatial::ecs::Entity> {
  std::size_t operator()(spatial::ecs::Entity e) const noexcept { return std::hash<std::uint64_t>{}(e.raw()); }
};
