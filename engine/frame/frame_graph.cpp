#include "engine/frame/frame_graph.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <set>
#include <unordered_map>

#include "engine/frame/worker_pool.h"

namespace spatial::frame {

namespace {

bool declares(const std::vector<AccessEntry>& list, core::TypeId id) {
  return std::any_of(list.begin(), list.end(), [id](const AccessEntry& e) { return e.id == id; });
}

std::string join_names(const std::vector<AccessEntry>& list) {
  std::string out;
  for (const AccessEntry& e : list) out += (out.empty() ? "" : ", ") + e.name;
  return out;
}

double percentile(std::vector<double>& sorted, double q) {
  if (sorted.empty()) return 0.0;
  const auto rank = static_cast<std::size_t>(q * static_cast<double>(sorted.size() - 1) + 0.5);
  return sorted[std::min(rank, sorted.size() - 1)];
}

struct Stats {
  double last = 0, mean = 0, p50 = 0, p95 = 0, p99 = 0, max = 0;
};

Stats summarise(const std::vector<double>& ring, std::size_t valid, std::size_t last_index) {
  Stats s;
  if (valid == 0) return s;
  std::vector<double> v(ring.begin(), ring.begin() + static_cast<std::ptrdiff_t>(valid));
  s.last = ring[last_index];
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  std::sort(v.begin(), v.end());
  s.p50 = percentile(v, 0.50);
  s.p95 = percentile(v, 0.95);
  s.p99 = percentile(v, 0.99);
  s.max = v.back();
  return s;
}

}  // namespace

struct FrameGraph::Impl {
  struct Node {
    SystemDesc desc;
    SystemFn fn;
    std::uint32_t registration = 0;
  };
  struct PhasePlan {
    std::uint32_t begin = 0, end = 0;                    // range in nodes (serial order)
    std::vector<std::vector<std::uint32_t>> successors;  // local indices
    std::vector<std::uint32_t> indegree;
    std::vector<std::uint8_t> main_thread;  // per local index: ThreadAffinity::Main (empty: none in the phase)
    double last_work_us = -1.0;  // summed system time last frame; < 0 before the first
  };
  struct Edge {
    std::uint32_t from, to;  // indices in nodes
    std::string label;
  };

  std::vector<Node> nodes;
  std::array<PhasePlan, kPhaseCount> phases;
  std::vector<OrderingNote> notes;
  std::vector<Edge> edges;
  std::vector<ecs::CommandBuffer> buffers;
  std::unique_ptr<WorkerPool> pool;
  unsigned worker_threads = 0;
  double min_parallel_phase_us = 0.0;

  std::size_t window = 512;
  std::vector<std::vector<double>> system_us;  // [node][ring]
  std::vector<double> frame_us;
  std::uint64_t frames = 0;

  void record(std::uint32_t node, double us) { system_us[node][frames % window] = us; }
};

FrameGraph::FrameGraph(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
FrameGraph::FrameGraph(FrameGraph&&) noexcept = default;
FrameGraph& FrameGraph::operator=(FrameGraph&&) noexcept = default;
FrameGraph::~FrameGraph() = default;

void FrameGraph::run_frame(ecs::Registry& registry, Resources& resources, const FrameInfo& frame) {
  Impl& g = *impl_;
  using Clock = std::chrono::steady_clock;
  const auto frame_start = Clock::now();

  // Pools must exist before systems run in parallel: creating one mutates the
  // registry's pool table.
  for (const Impl::Node& node : g.nodes)
    for (const auto* list : {&node.desc.reads, &node.desc.writes})
      for (const AccessEntry& e : *list)
        if (e.make_pool != nullptr && registry.find_pool(e.id) == nullptr) registry.add_pool(e.make_pool());

  for (Impl::PhasePlan& plan : g.phases) {
    const std::uint32_t count = plan.end - plan.begin;
    if (count == 0) continue;
    auto run_system = [&](std::uint32_t local) {
      const std::uint32_t index = plan.begin + local;
      Impl::Node& node = g.nodes[index];
      SystemContext ctx(node.desc, registry, resources, g.buffers[index], frame);
      const auto start = Clock::now();
      node.fn(ctx);
      g.record(index, std::chrono::duration<double, std::micro>(Clock::now() - start).count());
    };
    {
      const ecs::StructureLock::Scope locked(registry.structure_lock());
      const bool worth_parallel = plan.last_work_us < 0.0 || plan.last_work_us >= g.min_parallel_phase_us;
      if (g.pool && count > 1 && worth_parallel) {
        const std::function<void(std::uint32_t)> task = run_system;
        g.pool->run_graph(plan.successors, plan.indegree, task, plan.main_thread);
      } else {
        for (std::uint32_t local = 0; local < count; ++local) run_system(local);
      }
    }
    double work_us = 0.0;
    for (std::uint32_t index = plan.begin; index < plan.end; ++index)
      work_us += g.system_us[index][g.frames % g.window];
    plan.last_work_us = work_us;
    // Sync point: structural changes in the serial order.
    for (std::uint32_t index = plan.begin; index < plan.end; ++index)
      if (!g.buffers[index].empty()) (void)g.buffers[index].apply(registry);
  }

  g.frame_us[g.frames % g.window] = std::chrono::duration<double, std::micro>(Clock::now() - frame_start).count();
  ++g.frames;
}

std::vector<std::string> FrameGraph::execution_order() const {
  std::vector<std::string> names;
  for (const Impl::Node& n : impl_->nodes) names.push_back(n.desc.name);
  return names;
}

const std::vector<OrderingNote>& FrameGraph::report() const { return impl_->notes; }
std::size_t FrameGraph::system_count() const { return impl_->nodes.size(); }
unsigned FrameGraph::worker_threads() const { return impl_->worker_threads; }

std::vector<SystemTimingStats> FrameGraph::timing_stats() const {
  const Impl& g = *impl_;
  const std::size_t valid = std::min<std::uint64_t>(g.frames, g.window);
  const std::size_t last = g.frames == 0 ? 0 : (g.frames - 1) % g.window;
  std::vector<SystemTimingStats> out;
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    const Stats s = summarise(g.system_us[i], valid, last);
    out.push_back({g.nodes[i].desc.name, g.nodes[i].desc.phase, g.frames, s.last, s.mean, s.p50, s.p95, s.p99, s.max});
  }
  return out;
}

void FrameGraph::write_timings_json(std::ostream& out) const {
  const Impl& g = *impl_;
  const std::size_t valid = std::min<std::uint64_t>(g.frames, g.window);
  const std::size_t last = g.frames == 0 ? 0 : (g.frames - 1) % g.window;
  auto stats_json = [](const Stats& s) {
    return nlohmann::json{{"last_us", s.last}, {"mean_us", s.mean}, {"p50_us", s.p50},
                          {"p95_us", s.p95},   {"p99_us", s.p99},   {"max_us", s.max}};
  };
  nlohmann::json doc;
  doc["frames"] = g.frames;
  doc["window"] = valid;
  doc["worker_threads"] = g.worker_threads;
  doc["frame"] = stats_json(summarise(g.frame_us, valid, last));
  nlohmann::json systems = nlohmann::json::array();
  for (std::size_t i = 0; i < g.nodes.size(); ++i) {
    nlohmann::json s = stats_json(summarise(g.system_us[i], valid, last));
    s["name"] = g.nodes[i].desc.name;
    s["phase"] = std::string(phase_name(g.nodes[i].desc.phase));
    if (g.nodes[i].desc.thread == ThreadAffinity::Main) s["thread"] = "main";
    systems.push_back(std::move(s));
  }
  doc["systems"] = std::move(systems);
  out << doc.dump(2) << '\n';
}

void FrameGraph::write_dot(std::ostream& out) const {
  const Impl& g = *impl_;
  auto escape = [](const std::string& s) {
    std::string r;
    for (char c : s) {
      if (c == '"' || c == '\\') r += '\\';
      r += c;
    }
    return r;
  };
  out << "digraph frame_graph {\n  rankdir=LR;\n  compound=true;\n  node [shape=box, fontname=\"monospace\"];\n";
  std::vector<int> phase_anchor(kPhaseCount, -1);
  for (std::size_t p = 0; p < kPhaseCount; ++p) {
    const Impl::PhasePlan& plan = g.phases[p];
    out << "  subgraph cluster_" << p << " {\n    label=\"" << phase_name(kAllPhases[p]) << "\";\n";
    if (plan.begin == plan.end) {
      out << "    phase_" << p << "_empty [label=\"(no systems)\", shape=plaintext];\n";
    }
    for (std::uint32_t i = plan.begin; i < plan.end; ++i) {
      const SystemDesc& d = g.nodes[i].desc;
      out << "    s" << i << " [label=\"" << escape(d.name);
      if (!d.reads.empty()) out << "\\nreads: " << escape(join_names(d.reads));
      if (!d.writes.empty()) out << "\\nwrites: " << escape(join_names(d.writes));
      out << "\"];\n";
    }
    out << "  }\n";
  }
  for (const Impl::Edge& e : g.edges)
    out << "  s" << e.from << " -> s" << e.to << " [label=\"" << escape(e.label) << "\"];\n";
  // Phase barriers: dashed edges between consecutive non-empty clusters.
  int previous = -1;
  for (std::size_t p = 0; p < kPhaseCount; ++p) {
    const Impl::PhasePlan& plan = g.phases[p];
    if (plan.begin == plan.end) continue;
    if (previous >= 0) {
      out << "  s" << g.phases[static_cast<std::size_t>(previous)].end - 1 << " -> s" << plan.begin
          << " [style=dashed, ltail=cluster_" << previous << ", lhead=cluster_" << p << ", label=\"sync\"];\n";
    }
    previous = static_cast<int>(p);
  }
  out << "}\n";
}

// ---------------------------------------------------------------------------

FrameGraphBuilder::FrameGraphBuilder() = default;
FrameGraphBuilder::~FrameGraphBuilder() = default;
FrameGraphBuilder::FrameGraphBuilder(FrameGraphBuilder&&) noexcept = default;
FrameGraphBuilder& FrameGraphBuilder::operator=(FrameGraphBuilder&&) noexcept = default;

void FrameGraphBuilder::add(SystemDesc desc, SystemFn fn) {
  SPATIAL_ASSERT(fn != nullptr, "FrameGraphBuilder::add: system '" + desc.name + "' has no function");
  entries_.push_back({std::move(desc), std::move(fn)});
}

std::size_t FrameGraphBuilder::size() const { return entries_.size(); }

Result<FrameGraph> FrameGraphBuilder::compile(const CompileOptions& options) {
  std::vector<Entry> entries = std::move(entries_);
  entries_.clear();
  const auto n = static_cast<std::uint32_t>(entries.size());

  std::unordered_map<std::string, std::uint32_t> by_name;
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::string& name = entries[i].desc.name;
    if (name.empty()) return make_error("frame graph: system #" + std::to_string(i) + " has no name");
    if (!by_name.emplace(name, i).second) return make_error("frame graph: two systems are named '" + name + "'");
  }

  // Explicit constraints: after[i] holds j when i must run after j (same phase).
  std::vector<std::set<std::uint32_t>> after(n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const SystemDesc& d = entries[i].desc;
    for (const std::string& other : d.after) {
      auto it = by_name.find(other);
      if (it == by_name.end())
        return make_error("frame graph: system '" + d.name + "' runs after '" + other + "', which does not exist");
      const SystemDesc& o = entries[it->second].desc;
      if (o.phase > d.phase)
        return make_error("frame graph: system '" + d.name + "' (phase " + std::string(phase_name(d.phase)) +
                          ") cannot run after '" + other + "' of the later phase " + std::string(phase_name(o.phase)));
      if (it->second == i) return make_error("frame graph: system '" + d.name + "' runs after itself");
      if (o.phase == d.phase) after[i].insert(it->second);
    }
  }

  auto impl = std::make_unique<FrameGraph::Impl>();
  std::vector<std::uint32_t> serial;  // registration indices in serial order
  std::vector<std::uint32_t> position(n);
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::string>> edge_list;  // registration indices

  for (std::size_t p = 0; p < kPhaseCount; ++p) {
    const Phase phase = kAllPhases[p];
    std::vector<std::uint32_t> members;
    for (std::uint32_t i = 0; i < n; ++i)
      if (entries[i].desc.phase == phase) members.push_back(i);

    // Edges among members: preds[j] = systems that must finish before j.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::string> edges;
    struct WritePair {
      std::uint32_t first, second;
      std::string item;
    };
    std::vector<WritePair> unresolved_writes;
    auto add_edge = [&](std::uint32_t from, std::uint32_t to, const std::string& label) {
      auto [it, inserted] = edges.emplace(std::make_pair(from, to), label);
      if (!inserted && it->second.find(label) == std::string::npos) it->second += ", " + label;
    };
    for (std::size_t a = 0; a < members.size(); ++a) {
      for (std::size_t b = a + 1; b < members.size(); ++b) {
        const std::uint32_t i = members[a], j = members[b];
        const SystemDesc& di = entries[i].desc;
        const SystemDesc& dj = entries[j].desc;
        const bool j_after_i = after[j].contains(i);
        const bool i_after_j = after[i].contains(j);
        std::vector<std::string> ww, forward, backward;  // forward: i writes, j reads
        for (const AccessEntry& w : di.writes) {
          if (declares(dj.writes, w.id))
            ww.push_back(w.name);
          else if (declares(dj.reads, w.id))
            forward.push_back(w.name);
        }
        for (const AccessEntry& w : dj.writes)
          if (!declares(di.writes, w.id) && declares(di.reads, w.id)) backward.push_back(w.name);

        auto note_all = [&](std::uint32_t first, std::uint32_t second, const std::vector<std::string>& items,
                            const char* reason, bool ambiguous) {
          for (const std::string& item : items)
            impl->notes.push_back({entries[first].desc.name, entries[second].desc.name, item, reason, ambiguous});
        };
        std::vector<std::string> all = ww;
        all.insert(all.end(), forward.begin(), forward.end());
        all.insert(all.end(), backward.begin(), backward.end());

        if (j_after_i || i_after_j) {
          const std::uint32_t first = j_after_i ? i : j, second = j_after_i ? j : i;
          add_edge(first, second, "after");
          note_all(first, second, all, "after", false);
          continue;
        }
        if (!forward.empty() && !backward.empty())
          return make_error("frame graph: cycle between systems '" + di.name + "' and '" + dj.name + "': '" + di.name +
                            "' writes '" + forward.front() + "' which '" + dj.name + "' reads, and '" + dj.name +
                            "' writes '" + backward.front() + "' which '" + di.name + "' reads");
        for (const std::string& item : forward) add_edge(i, j, item);
        for (const std::string& item : backward) add_edge(j, i, item);
        note_all(i, j, forward, "data flow", false);
        note_all(j, i, backward, "data flow", true);
        for (const std::string& item : ww) unresolved_writes.push_back({i, j, item});
      }
    }

    // Two writers of one item are fine when other constraints already order
    // them (directly or through a chain); otherwise the order would be a guess.
    if (!unresolved_writes.empty()) {
      std::map<std::uint32_t, std::vector<std::uint32_t>> adjacency;
      for (const auto& [key, label] : edges) adjacency[key.first].push_back(key.second);
      auto reaches = [&](std::uint32_t from, std::uint32_t to) {
        std::vector<std::uint32_t> stack{from};
        std::set<std::uint32_t> seen{from};
        while (!stack.empty()) {
          const std::uint32_t at = stack.back();
          stack.pop_back();
          if (at == to) return true;
          for (std::uint32_t next : adjacency[at])
            if (seen.insert(next).second) stack.push_back(next);
        }
        return false;
      };
      for (const auto& [i, j, item] : unresolved_writes) {
        if (reaches(i, j)) {
          impl->notes.push_back({entries[i].desc.name, entries[j].desc.name, item, "after (transitive)", false});
        } else if (reaches(j, i)) {
          impl->notes.push_back({entries[j].desc.name, entries[i].desc.name, item, "after (transitive)", false});
        } else {
          return make_error("frame graph: systems '" + entries[i].desc.name + "' and '" + entries[j].desc.name +
                            "' both write '" + item + "' in phase " + std::string(phase_name(phase)) +
                            " with no order between them; declare one to run after the other");
        }
      }
    }

    // Kahn's algorithm; among ready systems the earliest registered goes first.
    std::map<std::uint32_t, std::vector<std::uint32_t>> succ;
    std::map<std::uint32_t, std::uint32_t> indegree;
    for (std::uint32_t m : members) indegree[m] = 0;
    for (const auto& [key, label] : edges) {
      succ[key.first].push_back(key.second);
      ++indegree[key.second];
    }
    std::set<std::uint32_t> ready;
    for (std::uint32_t m : members)
      if (indegree[m] == 0) ready.insert(m);
    std::vector<std::uint32_t> order;
    while (!ready.empty()) {
      const std::uint32_t m = *ready.begin();
      ready.erase(ready.begin());
      order.push_back(m);
      for (std::uint32_t s : succ[m])
        if (--indegree[s] == 0) ready.insert(s);
    }
    if (order.size() != members.size()) {
      // Name two systems on the cycle: a leftover one and a leftover predecessor.
      std::uint32_t stuck = 0;
      for (std::uint32_t m : members)
        if (indegree[m] > 0) {
          stuck = m;
          break;
        }
      std::string pred_name;
      for (const auto& [key, label] : edges)
        if (key.second == stuck && indegree[key.first] > 0) {
          pred_name = entries[key.first].desc.name;
          break;
        }
      return make_error("frame graph: cycle in phase " + std::string(phase_name(phase)) + " through systems '" +
                        pred_name + "' and '" + entries[stuck].desc.name + "'");
    }

    FrameGraph::Impl::PhasePlan& plan = impl->phases[p];
    plan.begin = static_cast<std::uint32_t>(serial.size());
    for (std::uint32_t m : order) {
      position[m] = static_cast<std::uint32_t>(serial.size());
      serial.push_back(m);
    }
    plan.end = static_cast<std::uint32_t>(serial.size());
    plan.successors.assign(order.size(), {});
    plan.indegree.assign(order.size(), 0);
    for (const auto& [key, label] : edges) {
      plan.successors[position[key.first] - plan.begin].push_back(position[key.second] - plan.begin);
      ++plan.indegree[position[key.second] - plan.begin];
      edge_list.emplace_back(key.first, key.second, label);
    }
  }

  for (std::uint32_t r : serial) impl->nodes.push_back({std::move(entries[r].desc), std::move(entries[r].fn), r});
  for (FrameGraph::Impl::PhasePlan& plan : impl->phases) {
    bool any = false;
    for (std::uint32_t i = plan.begin; i < plan.end; ++i) any = any || impl->nodes[i].desc.thread == ThreadAffinity::Main;
    if (!any) continue;
    plan.main_thread.assign(plan.end - plan.begin, 0);
    for (std::uint32_t i = plan.begin; i < plan.end; ++i)
      plan.main_thread[i - plan.begin] = impl->nodes[i].desc.thread == ThreadAffinity::Main ? 1 : 0;
  }
  for (auto& [from, to, label] : edge_list) impl->edges.push_back({position[from], position[to], label});
  impl->buffers.resize(n);
  impl->window = std::max<std::size_t>(1, options.timing_window);
  impl->system_us.assign(n, std::vector<double>(impl->window, 0.0));
  impl->frame_us.assign(impl->window, 0.0);
  impl->worker_threads = options.worker_threads;
  impl->min_parallel_phase_us = options.min_parallel_phase_us;
  if (options.worker_threads > 0) impl->pool = std::make_unique<WorkerPool>(options.worker_threads);
  return FrameGraph(std::move(impl));
}

}  // namespace spatial::frame
