#pragma once
// Systems: plain structs run by the frame graph.
//
// A typed system declares itself with static members and type lists:
//
//   struct TrailFadeSystem {
//     static constexpr std::string_view kName = "example_marker.fade";
//     static constexpr frame::Phase kPhase = frame::Phase::Modeling;
//     using Reads = frame::TypeList<>;
//     using Writes = frame::TypeList<TrailPoint>;
//     // optional: using After = frame::TypeList<OtherSystem>;
//     void run(frame::Context<TrailFadeSystem>& ctx);
//   };
//
// Context<S>::view<C...>() refuses at compile time to give a writable C that
// S does not list in Writes, or any C it lists in neither Reads nor Writes;
// resources likewise. Systems declared at run time (SystemDesc + a function)
// get the same checks at run time, by SystemContext.
//
// Threading: systems of one phase whose declarations do not conflict run in
// parallel. A system may keep state in its own members (only it runs its
// run()), must not touch undeclared data, and makes structural changes only
// through ctx.commands() (applied at the end of the phase).
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/core/assert.h"
#include "engine/ecs/command_buffer.h"
#include "engine/ecs/registry.h"
#include "engine/frame/access.h"
#include "engine/frame/phase.h"
#include "engine/frame/resources.h"

namespace spatial::frame {

struct FrameInfo {
  std::uint64_t index = 0;  // frames since start
  double time_s = 0.0;      // the frame's time on the clock driving the graph (virtual in replay)
  double delta_s = 0.0;     // time since the previous frame
};

// Where a system may run. Any: on whichever thread of the worker pool is free
// (the default). Main: always on the thread that calls run_frame (the
// application's main thread), as window, input device and GLFW polling must;
// other systems of its phase still run beside it on the pool.
enum class ThreadAffinity : std::uint8_t { Any, Main };

struct SystemDesc {
  std::string name;
  Phase phase = Phase::Interaction;
  std::vector<AccessEntry> reads;
  std::vector<AccessEntry> writes;
  std::vector<std::string> after;  // names of systems of the same or an earlier phase
  ThreadAffinity thread = ThreadAffinity::Any;
};

// What a running system sees. Untyped: checks declarations at run time.
class SystemContext {
 public:
  SystemContext(const SystemDesc& desc, ecs::Registry& registry, Resources& resources, ecs::CommandBuffer& commands,
                const FrameInfo& frame)
      : desc_(&desc), registry_(&registry), resources_(&resources), commands_(&commands), frame_(&frame) {}

  template <class... C>
  [[nodiscard]] ecs::View<C...> view() {
    (check_access<C>(), ...);
    return registry_->view<C...>();
  }
  template <class T>
  [[nodiscard]] T& resource() {
    check_access<T>();
    return resources_->get<std::remove_const_t<T>>();
  }
  // Components of a given entity, with the same access rules.
  template <class T>
  [[nodiscard]] T* try_get(ecs::Entity e) {
    check_access<T>();
    return registry_->try_get<std::remove_const_t<T>>(e);
  }
  [[nodiscard]] bool valid(ecs::Entity e) const { return registry_->valid(e); }

  [[nodiscard]] ecs::CommandBuffer& commands() { return *commands_; }
  [[nodiscard]] const FrameInfo& frame() const { return *frame_; }
  [[nodiscard]] const SystemDesc& desc() const { return *desc_; }
  // Escape hatch for code that checks its own access (e.g. the typed Context).
  [[nodiscard]] ecs::Registry& registry_unchecked() { return *registry_; }
  [[nodiscard]] Resources& resources_unchecked() { return *resources_; }

 private:
  template <class C>
  void check_access() const {
    const core::TypeId id = core::type_id<C>();
    auto declared = [id](const std::vector<AccessEntry>& list) {
      for (const AccessEntry& e : list)
        if (e.id == id) return true;
      return false;
    };
    if constexpr (std::is_const_v<C>) {
      if (!declared(desc_->reads) && !declared(desc_->writes)) undeclared("reads", core::type_name<C>());
    } else {
      if (!declared(desc_->writes)) undeclared("writes", core::type_name<C>());
    }
  }
  [[noreturn]] void undeclared(const char* what, std::string_view type) const {
    core::contract_violation("declared access",
                             "system '" + desc_->name + "' " + what + " '" + std::string(type) +
                                 "' without declaring it (add it to its " +
                                 (std::string_view(what) == "reads" ? "Reads" : "Writes") + ")",
                             __FILE__, __LINE__);
  }

  const SystemDesc* desc_;
  ecs::Registry* registry_;
  Resources* resources_;
  ecs::CommandBuffer* commands_;
  const FrameInfo* frame_;
};

template <class S>
concept TypedSystem = requires(S s) {
  { S::kName } -> std::convertible_to<std::string_view>;
  { S::kPhase } -> std::convertible_to<Phase>;
  typename S::Reads;
  typename S::Writes;
};

template <class S>
class Context {
 public:
  explicit Context(SystemContext& raw) : raw_(&raw) {}

  template <class... C>
  [[nodiscard]] ecs::View<C...> view() {
    (static_check<C>(), ...);
    return raw_->registry_unchecked().template view<C...>();
  }
  template <class T>
  [[nodiscard]] T& resource() {
    static_check<T>();
    return raw_->resources_unchecked().template get<std::remove_const_t<T>>();
  }
  template <class T>
  [[nodiscard]] T* try_get(ecs::Entity e) {
    static_check<T>();
    return raw_->registry_unchecked().template try_get<std::remove_const_t<T>>(e);
  }
  [[nodiscard]] bool valid(ecs::Entity e) const { return raw_->valid(e); }

  // Structural changes, recorded for the sync point. Adding or removing a
  // component is a write of its type.
  ecs::CommandBuffer::Pending create() { return raw_->commands().create(); }
  void destroy(ecs::CommandBuffer::Target target) { raw_->commands().destroy(target); }
  template <class T>
  void emplace(ecs::CommandBuffer::Target target, T value) {
    static_assert(list_contains_v<typename S::Writes, T>, "emplace<T>: the system must list T in Writes");
    raw_->commands().emplace<T>(target, std::move(value));
  }
  template <class T>
  void remove(ecs::CommandBuffer::Target target) {
    static_assert(list_contains_v<typename S::Writes, T>, "remove<T>: the system must list T in Writes");
    raw_->commands().remove<T>(target);
  }

  [[nodiscard]] const FrameInfo& frame() const { return raw_->frame(); }

 private:
  template <class C>
  static constexpr void static_check() {
    if constexpr (std::is_const_v<C>) {
      static_assert(list_contains_v<typename S::Reads, C> || list_contains_v<typename S::Writes, C>,
                    "read access to a type the system lists in neither Reads nor Writes");
    } else {
      static_assert(list_contains_v<typename S::Writes, C>,
                    "write access to a type the system does not list in Writes (use const C for reading)");
    }
  }
  SystemContext* raw_;
};

template <class S>
struct AfterOf {
  static std::vector<std::string> names() { return {}; }
};
template <class S>
requires requires { typename S::After; }
struct AfterOf<S> {
  template <class... T>
  static std::vector<std::string> from(TypeList<T...>) {
    return {std::string(T::kName)...};
  }
  static std::vector<std::string> names() { return from(typename S::After{}); }
};

// A typed system declares its thread with `static constexpr frame::ThreadAffinity kThread = ...;` (default Any).
template <class S>
constexpr ThreadAffinity thread_of() {
  if constexpr (requires { S::kThread; })
    return S::kThread;
  else
    return ThreadAffinity::Any;
}

template <TypedSystem S>
SystemDesc describe() {
  return SystemDesc{std::string(S::kName),         S::kPhase,           access_entries(typename S::Reads{}),
                    access_entries(typename S::Writes{}), AfterOf<S>::names(), thread_of<S>()};
}

}  // namespace spatial::frame
