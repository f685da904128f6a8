#pragma once
// CommandBuffer: structural changes recorded now, applied later at a sync point.
//
// Systems running inside the frame graph must not create or destroy entities
// or add or remove components directly (the registry is locked); they record
// the change here and the frame graph applies every system's buffer at the end
// of the phase, in the phase's execution order, so the result does not depend
// on thread timing.
//
//   auto marker = cmd.create();
//   cmd.emplace(marker, Marker{...});   // on the pending entity
//   cmd.destroy(old);                   // on an existing one
//
// Apply semantics, in recording order:
// - create() makes a real entity; later ops on that Pending target it.
// - destroy/emplace/remove on an entity that is no longer valid when the op is
//   applied (for example destroyed earlier in the same sync point) are skipped
//   and counted in ApplyStats::skipped, never an error.
// - emplace on an entity that has the component replaces it.
// A buffer is single-threaded: each system gets its own.
#include <cstdint>
#include <functional>
#include <variant>
#include <vector>

#include "engine/core/type_name.h"
#include "engine/ecs/entity.h"

namespace spatial::ecs {

class Registry;

class CommandBuffer {
 public:
  // An entity that will exist once the buffer is applied.
  struct Pending {
    std::uint32_t slot;
  };
  using Target = std::variant<Entity, Pending>;

  struct ApplyStats {
    std::size_t applied = 0;
    std::size_t skipped = 0;
    std::vector<Entity> created;  // in the order of create() calls
  };

  Pending create() {
    ops_.push_back(Op{Kind::Create, Pending{pending_count_}, {}});
    return Pending{pending_count_++};
  }
  void destroy(Target target) { ops_.push_back(Op{Kind::Destroy, target, {}}); }

  template <class T>
  void emplace(Target target, T value) {
    ops_.push_back(Op{Kind::Emplace, target,
                      [v = std::move(value)](Registry& r, Entity e) mutable { emplace_into<T>(r, e, std::move(v)); }});
  }
  template <class T>
  void remove(Target target) {
    ops_.push_back(Op{Kind::Remove, target, [](Registry& r, Entity e) { remove_from<T>(r, e); }});
  }

  // Applies and clears the buffer. Precondition: the registry is not locked.
  ApplyStats apply(Registry& registry);

  [[nodiscard]] bool empty() const { return ops_.empty(); }
  [[nodiscard]] std::size_t size() const { return ops_.size(); }
  void clear() {
    ops_.clear();
    pending_count_ = 0;
  }

 private:
  enum class Kind : std::uint8_t { Create, Destroy, Emplace, Remove };
  struct Op {
    Kind kind;
    Target target;
    std::function<void(Registry&, Entity)> action;
  };

  // Defined below, once Registry is complete.
  template <class T>
  static void emplace_into(Registry& r, Entity e, T&& value);
  template <class T>
  static void remove_from(Registry& r, Entity e);

  std::vector<Op> ops_;
  std::uint32_t pending_count_ = 0;
};

}  // namespace spatial::ecs

#include "engine/ecs/registry.h"

namespace spatial::ecs {
template <class T>
void CommandBuffer::emplace_into(Registry& r, Entity e, T&& value) {
  r.emplace<T>(e, std::move(value));
}
template <class T>
void CommandBuffer::remove_from(Registry& r, Entity e) {
  r.remove<T>(e);
}
}  // namespace spatial::ecs
