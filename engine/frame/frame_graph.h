#pragma once
// FrameGraph: the compiled schedule of all systems (and, later, GPU passes).
//
// Build it with FrameGraphBuilder, compile once, run every frame:
//
//   FrameGraphBuilder builder;
//   builder.add(TrailSpawnSystem{});                 // typed system
//   builder.add(desc, [](SystemContext& ctx) {...}); // declared at run time
//   Result<FrameGraph> graph = builder.compile({.worker_threads = 1});
//   graph->run_frame(registry, resources, frame_info);
//
// Ordering rules (docs/ARCHITECTURE.md has the rationale):
// 1. Phase order: input, registration, interaction, modeling, render-prep, render.
// 2. Within a phase, explicit `after` constraints, then data flow: a system
//    that reads X runs after the systems of its phase that write X.
// 3. Ties (no constraint) keep registration order in the serial order, and
//    may run in parallel.
// Refused at compile(), with both systems named: two systems of a phase
// writing the same item with no `after` between them; cycles; `after` naming
// an unknown system or one of a later phase; duplicate names. Every
// conflicting pair and how its order was decided is listed in report(), and
// the pairs whose data-flow order reverses registration order are flagged as
// ambiguous (the order is defined, but maybe not what the author expected).
//
// Execution: phase by phase; inside a phase, independent systems run on the
// worker pool. The registry's structure is locked during a phase; each
// system's command buffer is applied at the phase end in the serial order, so
// the outcome is the same as serial execution.
#include <cstdint>
#include <functional>
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "engine/frame/system.h"

namespace spatial::frame {

class WorkerPool;

using SystemFn = std::function<void(SystemContext&)>;

struct CompileOptions {
  // Threads besides the caller's for parallel systems; 0 runs everything serially.
  unsigned worker_threads = 1;
  // Per-system timing samples kept for percentiles.
  std::size_t timing_window = 512;
  // A phase is handed to the worker pool only when the summed time of its
  // systems in the previous frame reached this (handing off costs about half a
  // microsecond per system); the first frame always runs in parallel. 0 means
  // always parallel. The result is the same either way.
  double min_parallel_phase_us = 50.0;
};

// How the order of one conflicting pair was decided.
struct OrderingNote {
  std::string first;       // runs first
  std::string second;      // runs second
  std::string item;        // the conflicting component/resource
  std::string reason;      // "phase", "after", "data flow"
  bool ambiguous = false;  // data flow reversed registration order
};

struct SystemTimingStats {
  std::string name;
  Phase phase = Phase::Input;
  std::uint64_t samples = 0;
  double last_us = 0, mean_us = 0, p50_us = 0, p95_us = 0, p99_us = 0, max_us = 0;
};

class FrameGraph {
 public:
  FrameGraph(FrameGraph&&) noexcept;
  FrameGraph& operator=(FrameGraph&&) noexcept;
  ~FrameGraph();

  // Runs every system once. Precondition: the registry is not locked and no
  // other frame of this graph is running.
  void run_frame(ecs::Registry& registry, Resources& resources, const FrameInfo& frame);

  // The serial order (phase by phase), as system names.
  [[nodiscard]] std::vector<std::string> execution_order() const;
  [[nodiscard]] const std::vector<OrderingNote>& report() const;
  [[nodiscard]] std::size_t system_count() const;
  [[nodiscard]] unsigned worker_threads() const;

  [[nodiscard]] std::vector<SystemTimingStats> timing_stats() const;
  // {"frames":N,"frame_us":{...},"systems":[{"name":..,"phase":..,"mean_us":..,...}]}
  void write_timings_json(std::ostream& out) const;
  // Graphviz: one cluster per phase, edges labelled with what orders them.
  void write_dot(std::ostream& out) const;

 private:
  friend class FrameGraphBuilder;
  struct Impl;
  explicit FrameGraph(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

class FrameGraphBuilder {
 public:
  FrameGraphBuilder();
  ~FrameGraphBuilder();
  FrameGraphBuilder(FrameGraphBuilder&&) noexcept;
  FrameGraphBuilder& operator=(FrameGraphBuilder&&) noexcept;

  // Adds a typed system; the graph owns it (its members are its state).
  template <TypedSystem S>
  void add(S system) {
    auto shared = std::make_shared<S>(std::move(system));
    add(describe<S>(), [shared](SystemContext& raw) {
      Context<S> ctx(raw);
      shared->run(ctx);
    });
  }
  // Adds a system declared at run time.
  void add(SystemDesc desc, SystemFn fn);

  [[nodiscard]] std::size_t size() const;
  // Compiles the systems added so far; the builder is left empty.
  [[nodiscard]] Result<FrameGraph> compile(const CompileOptions& options = {});

 private:
  struct Entry {
    SystemDesc desc;
    SystemFn fn;
  };
  std::vector<Entry> entries_;
};

}  // namespace spatial::frame
