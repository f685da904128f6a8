#include "engine/ecs/command_buffer.h"

namespace spatial::ecs {

CommandBuffer::ApplyStats CommandBuffer::apply(Registry& registry) {
  ApplyStats stats;
  stats.created.reserve(pending_count_);
  auto resolve = [&](const Target& target) -> Entity {
    if (const auto* pending = std::get_if<Pending>(&target)) {
      SPATIAL_ASSERT(pending->slot < stats.created.size(), "CommandBuffer op targets a Pending created later");
      return stats.created[pending->slot];
    }
    return std::get<Entity>(target);
  };
  for (Op& op : ops_) {
    if (op.kind == Kind::Create) {
      stats.created.push_back(registry.create());
      ++stats.applied;
      continue;
    }
    const Entity e = resolve(op.target);
    if (!registry.valid(e)) {
      ++stats.skipped;
      continue;
    }
    if (op.kind == Kind::Destroy) {
      registry.destroy(e);
    } else {
      op.action(registry, e);
    }
    ++stats.applied;
  }
  clear();
  return stats;
}

}  // namespace spatial::ecs
