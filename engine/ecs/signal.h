#pragma once
// Signal: a list of callbacks fired by the registry (construct/destroy observers).
#include <cstdint>
#include <functional>
#include <utility>
#include <vector>

#include "engine/ecs/entity.h"

namespace spatial::ecs {

class Registry;

class Signal {
 public:
  using Callback = std::function<void(Registry&, Entity)>;
  using Connection = std::uint64_t;

  Connection connect(Callback callback) {
    slots_.push_back({next_id_, std::move(callback)});
    return next_id_++;
  }
  void disconnect(Connection connection) {
    std::erase_if(slots_, [connection](const Slot& s) { return s.id == connection; });
  }
  void fire(Registry& registry, Entity e) const {
    for (const Slot& s : slots_) s.callback(registry, e);
  }
  [[nodiscard]] bool empty() const { return slots_.empty(); }

 private:
  struct Slot {
    Connection id;
    Callback callback;
  };
  std::vector<Slot> slots_;
  Connection next_id_ = 1;
};

}  // namespace spatial::ecs
