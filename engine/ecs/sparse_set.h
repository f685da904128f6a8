#pragma once
// SparseSet: the entity index of one component pool.
//
// A paged sparse array maps an entity's slot index to its position in a dense
// packed array of entities; pages are allocated on first use, so a pool of a
// few components among a million entities costs a few pages, not 4 MB.
// Lookups compare the whole handle (index and version), so a stale handle is
// never found. Removal swaps the last element into the hole (O(1)); the caller
// mirrors the same swap in its component array.
#include <cstdint>
#include <memory>
#include <vector>

#include "engine/ecs/entity.h"

namespace spatial::ecs {

class SparseSet {
 public:
  static constexpr std::uint32_t kPageBits = 12;
  static constexpr std::uint32_t kPageSize = 1u << kPageBits;
  static constexpr std::uint32_t kAbsent = 0xffffffffu;

  // Position of e in the dense array, or kAbsent.
  [[nodiscard]] std::uint32_t find(Entity e) const {
    const std::uint32_t page = e.index() >> kPageBits;
    if (page >= pages_.size() || !pages_[page]) return kAbsent;
    const std::uint32_t pos = pages_[page][e.index() & (kPageSize - 1)];
    if (pos == kAbsent || dense_[pos] != e) return kAbsent;
    return pos;
  }
  [[nodiscard]] bool contains(Entity e) const { return find(e) != kAbsent; }

  // Appends e (which must not be present) and returns its dense position.
  std::uint32_t insert(Entity e) {
    const auto pos = static_cast<std::uint32_t>(dense_.size());
    slot(e.index()) = pos;
    dense_.push_back(e);
    return pos;
  }

  // Removes the entity at dense position pos by moving the last one into it.
  // Returns the position that was vacated at the end (the old size - 1).
  std::uint32_t swap_remove_at(std::uint32_t pos) {
    const Entity removed = dense_[pos];
    const Entity last = dense_.back();
    dense_[pos] = last;
    slot(last.index()) = pos;
    slot(removed.index()) = kAbsent;
    dense_.pop_back();
    return static_cast<std::uint32_t>(dense_.size());
  }

  void clear() {
    for (Entity e : dense_) slot(e.index()) = kAbsent;
    dense_.clear();
  }

  [[nodiscard]] std::size_t size() const { return dense_.size(); }
  [[nodiscard]] bool empty() const { return dense_.empty(); }
  [[nodiscard]] const std::vector<Entity>& dense() const { return dense_; }

 private:
  std::uint32_t& slot(std::uint32_t index) {
    const std::uint32_t page = index >> kPageBits;
    if (page >= pages_.size()) pages_.resize(page + 1);
    if (!pages_[page]) {
      pages_[page] = std::make_unique<std::uint32_t[]>(kPageSize);
      std::fill_n(pages_[page].get(), kPageSize, kAbsent);
    }
    return pages_[page][index & (kPageSize - 1)];
  }

  std::vector<std::unique_ptr<std::uint32_t[]>> pages_;
  std::vector<Entity> dense_;
};

}  // namespace spatial::ecs
