#pragma once
// StaticRegistry<Entry>: a list that modules add to from static initialisers,
// so that a new tool or subcommand is added without editing a central file.
//
//   static const bool registered = StaticRegistry<ToolInfo>::add({...});
//
// Contract: add() may be called during static initialisation (the list is a
// function-local static, so initialisation order does not matter); entries()
// is read after main() has started. Not thread-safe for concurrent add().
// Libraries that register this way must be linked whole-archive (see
// third_party/spatial_targets.cmake: spatial_link_whole), or the linker drops
// the objects nobody references.
#include <cstddef>
#include <vector>

namespace spatial::core {

template <class Entry>
class StaticRegistry {
 public:
  static bool add(Entry entry) {
    storage().push_back(std::move(entry));
    return true;
  }
  static const std::vector<Entry>& entries() { return storage(); }
  // Drops the entries added after the first n: what a refused plugin added
  // while it was loaded (game/plugins/plugin_loader.h). Not for anything else.
  static void truncate(std::size_t n) {
    if (n < storage().size()) storage().erase(storage().begin() + static_cast<std::ptrdiff_t>(n), storage().end());
  }

 private:
  static std::vector<Entry>& storage() {
    static std::vector<Entry> list;
    return list;
  }
};

}  // namespace spatial::core
