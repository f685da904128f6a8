#include "engine/ecs/registry.h"

#include <string>

namespace spatial::ecs {

Registry::~Registry() {
  // Destroy observers may look at other components: remove per entity so each
  // observer sees a consistent entity, in slot order (deterministic). Index
  // loops: an observer may create entities or pools meanwhile.
  for (std::uint32_t i = 0; i < versions_.size(); ++i)
    if (alive_[i] == 1) destroy(Entity(i, versions_[i]));
}

void Registry::erase_all(Entity e) {
  constexpr int kMaxPasses = 16;
  for (int pass = 0; pass < kMaxPasses; ++pass) {
    bool any = false;
    for (std::size_t k = 0; k < pool_order_.size(); ++k)  // by index: observers may add pools
      any = pool_order_[k]->erase(*this, e) || any;
    if (!any) return;
  }
  core::contract_violation("observers stop adding components to an entity being destroyed",
                           "on_destroy observers kept adding components to an entity being destroyed (" +
                               std::to_string(kMaxPasses) + " passes)",
                           __FILE__, __LINE__);
}

void Registry::observer_took_component(const char* operation, std::string_view name) {
  core::contract_violation("on_construct observers leave the entity and component",
                           std::string(operation) + " " + std::string(name) +
                               ": an on_construct observer destroyed the entity or removed the component being added",
                           __FILE__, __LINE__);
}

void Registry::check_structural(const char* operation, std::string_view type) const {
  if (!structure_lock_.locked()) [[likely]]
    return;
  std::string message = std::string("structural change (") + operation;
  if (!type.empty()) message += " " + std::string(type);
  message +=
      ") while the registry is being iterated or a frame-graph phase is running; "
      "record it in an ecs::CommandBuffer and let the sync point apply it";
  core::contract_violation("!structure_locked()", message, __FILE__, __LINE__);
}

Entity Registry::create() {
  check_structural("create", {});
  std::uint32_t index;
  if (!free_slots_.empty()) {
    index = free_slots_.back();
    free_slots_.pop_back();
  } else {
    SPATIAL_ASSERT(versions_.size() < Entity::kNullIndex, "entity index space exhausted");
    index = static_cast<std::uint32_t>(versions_.size());
    versions_.push_back(0);
    alive_.push_back(0);
  }
  alive_[index] = 1;
  ++alive_count_;
  return Entity(index, versions_[index]);
}

void Registry::destroy(Entity e) {
  check_structural("destroy", {});
  SPATIAL_ASSERT(valid(e), "destroy() of an invalid (stale or null) entity handle");
  if (alive_[e.index()] == 2) return;  // an on_destroy observer of e destroying it again
  alive_[e.index()] = 2;
  erase_all(e);
  alive_[e.index()] = 0;
  ++versions_[e.index()];  // every outstanding handle becomes stale
  free_slots_.push_back(e.index());
  --alive_count_;
}

bool Registry::destroy_if_valid(Entity e) {
  if (!valid(e)) return false;
  destroy(e);
  return true;
}

void Registry::copy_components(Entity src, Entity dst) {
  check_structural("copy_components", {});
  SPATIAL_ASSERT(valid(src) && valid(dst), "copy_components() with an invalid entity handle");
  // Pools may be added by observers while copying: iterate a snapshot.
  const std::vector<PoolBase*> snapshot = pool_order_;
  for (PoolBase* p : snapshot)
    if (p->contains(src)) p->copy(*this, src, dst);
}

void Registry::pool_type_mismatch(const PoolBase& pool, std::string_view name) {
  core::contract_violation("pool type matches",
                           "component type '" + std::string(name) + "' maps to the pool of '" +
                               std::string(pool.name()) + "' (same name hash or one name used for two types)",
                           __FILE__, __LINE__);
}

PoolBase* Registry::find_pool(core::TypeId id) {
  auto it = pools_.find(id);
  return it == pools_.end() ? nullptr : it->second.get();
}

const PoolBase* Registry::find_pool(core::TypeId id) const {
  auto it = pools_.find(id);
  return it == pools_.end() ? nullptr : it->second.get();
}

PoolBase& Registry::add_pool(std::unique_ptr<PoolBase> pool) {
  SPATIAL_ASSERT(pool != nullptr, "add_pool(nullptr)");
  check_structural("add pool", pool->name());
  if (PoolBase* existing = find_pool(pool->id())) {
    SPATIAL_ASSERT(existing->name() == pool->name(), "two component types hash to the same id: '" +
                                                         std::string(existing->name()) + "' and '" +
                                                         std::string(pool->name()) + "'; rename one");
    SPATIAL_ASSERT(existing->value_size() == pool->value_size(),
                   "component name '" + std::string(pool->name()) + "' is used by two different types");
    return *existing;
  }
  PoolBase* raw = pool.get();
  pools_.emplace(raw->id(), std::move(pool));
  pool_order_.push_back(raw);
  return *raw;
}

std::vector<const PoolBase*> Registry::pools() const {
  return std::vector<const PoolBase*>(pool_order_.begin(), pool_order_.end());
}

}  // namespace spatial::ecs
