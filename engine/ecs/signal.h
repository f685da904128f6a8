#pragma once
// Signal: a list of callbacks fired by the registry (construct/destroy observers).
#include <cstdint>
#include <cstddef>
#include <functional>
#include <memory>
#include <utility>
#include <vector>

#include "engine/ecs/entity.h"

namespace spatial::ecs {

class Registry;

// Observers may connect and disconnect while the signal fires (an observer
// that removes itself, or one that adds another): a callback connected during
// a fire is first called by the next fire; one disconnected during a fire is
// not called again, even later in the same fire. Callbacks are held by
// shared_ptr, so the one running stays alive while the list changes.
class Signal {
 public:
  using Callback = std::function<void(Registry&, Entity)>;
  using Connection = std::uint64_t;

  Connection connect(Callback callback) {
    slots_.push_back({next_id_, std::make_shared<const Callback>(std::move(callback))});
    return next_id_++;
  }
  void disconnect(Connection connection) {
    for (Slot& s : slots_)
      if (s.id == connection) s.callback.reset();  // dropped from the list when no fire is running
    if (firing_ == 0) compact();
  }
  void fire(Registry& registry, Entity e) {
    ++firing_;
    const std::size_t count = slots_.size();  // not those connected meanwhile
    for (std::size_t i = 0; i < count && i < slots_.size(); ++i) {
      const std::shared_ptr<const Callback> callback = slots_[i].callback;  // alive while the list changes
      if (callback) (*callback)(registry, e);
    }
    if (--firing_ == 0) compact();
  }
  [[nodiscard]] bool empty() const {
    for (const Slot& s : slots_)
      if (s.callback) return false;
    return true;
  }

 private:
  void compact() {
    std::erase_if(slots_, [](const Slot& s) { return !s.callback; });
  }
  struct Slot {
    Connection id;
    std::shared_ptr<const Callback> callback;
  };
  std::vector<Slot> slots_;
  Connection next_id_ = 1;
  int firing_ = 0;  // fires running (an observer's action may fire this signal again)
};

}  // namespace spatial::ecs
