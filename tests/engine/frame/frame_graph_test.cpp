#include "engine/frame/frame_graph.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

namespace spatial::frame {
namespace {

struct A {
  static constexpr std::string_view kTypeName = "test.A";
  int value = 0;
};
struct B {
  static constexpr std::string_view kTypeName = "test.B";
  int value = 0;
};
struct C {
  static constexpr std::string_view kTypeName = "test.C";
  int value = 0;
};
struct Log {
  static constexpr std::string_view kTypeName = "test.Log";
  std::vector<std::string> lines;
};

SystemDesc desc(std::string name, Phase phase, std::vector<AccessEntry> reads, std::vector<AccessEntry> writes,
                std::vector<std::string> after = {}) {
  return SystemDesc{std::move(name), phase, std::move(reads), std::move(writes), std::move(after), ThreadAffinity::Any};
}

SystemFn noop() {
  return [](SystemContext&) {};
}

TEST(FrameGraph, PhasesComeFirst) {
  FrameGraphBuilder b;
  b.add(desc("render", Phase::Render, {}, {}), noop());
  b.add(desc("model", Phase::Modeling, {}, {}), noop());
  b.add(desc("input", Phase::Input, {}, {}), noop());
  b.add(desc("interact", Phase::Interaction, {}, {}), noop());
  b.add(desc("register", Phase::Registration, {}, {}), noop());
  b.add(desc("prep", Phase::RenderPrep, {}, {}), noop());
  auto g = b.compile();
  ASSERT_TRUE(g) << g.error().message;
  EXPECT_EQ(g->execution_order(),
            (std::vector<std::string>{"input", "register", "interact", "model", "prep", "render"}));
}

TEST(FrameGraph, ReaderRunsAfterWriterAndTheReversalIsReported) {
  FrameGraphBuilder b;
  b.add(desc("reader", Phase::Modeling, {access_entry<A>()}, {}), noop());
  b.add(desc("unrelated", Phase::Modeling, {}, {access_entry<C>()}), noop());
  b.add(desc("writer", Phase::Modeling, {}, {access_entry<A>()}), noop());
  auto g = b.compile();
  ASSERT_TRUE(g) << g.error().message;
  EXPECT_EQ(g->execution_order(), (std::vector<std::string>{"unrelated", "writer", "reader"}));
  ASSERT_EQ(g->report().size(), 1u);
  const OrderingNote& note = g->report()[0];
  EXPECT_EQ(note.first, "writer");
  EXPECT_EQ(note.second, "reader");
  EXPECT_EQ(note.item, "test.A");
  EXPECT_EQ(note.reason, "data flow");
  EXPECT_TRUE(note.ambiguous) << "registration order said reader first";
}

TEST(FrameGraph, TiesKeepRegistrationOrder) {
  FrameGraphBuilder b;
  for (const char* name : {"c", "a", "b"}) b.add(desc(name, Phase::Interaction, {access_entry<A>()}, {}), noop());
  auto g = b.compile();
  ASSERT_TRUE(g);
  EXPECT_EQ(g->execution_order(), (std::vector<std::string>{"c", "a", "b"}));
  EXPECT_TRUE(g->report().empty()) << "readers of the same item do not conflict";
}

TEST(FrameGraph, UnorderedConflictingWritesAreRefusedNamingBoth) {
  FrameGraphBuilder b;
  b.add(desc("mirror", Phase::Modeling, {}, {access_entry<A>()}), noop());
  b.add(desc("snap", Phase::Modeling, {}, {access_entry<A>()}), noop());
  auto g = b.compile();
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().message.find("'mirror' and 'snap' both write 'test.A'"), std::string::npos) << g.error().message;
}

TEST(FrameGraph, ConflictingWritesInDifferentPhasesAreFine) {
  FrameGraphBuilder b;
  b.add(desc("late", Phase::Modeling, {}, {access_entry<A>()}), noop());
  b.add(desc("early", Phase::Interaction, {}, {access_entry<A>()}), noop());
  auto g = b.compile();
  ASSERT_TRUE(g) << g.error().message;
  EXPECT_EQ(g->execution_order(), (std::vector<std::string>{"early", "late"}));
}

TEST(FrameGraph, ExplicitAfterOrdersWriters) {
  FrameGraphBuilder b;
  b.add(desc("second", Phase::Modeling, {}, {access_entry<A>()}, {"first"}), noop());
  b.add(desc("first", Phase::Modeling, {}, {access_entry<A>()}), noop());
  auto g = b.compile();
  ASSERT_TRUE(g) << g.error().message;
  EXPECT_EQ(g->execution_order(), (std::vector<std::string>{"first", "second"}));
  ASSERT_EQ(g->report().size(), 1u);
  EXPECT_EQ(g->report()[0].reason, "after");
}

TEST(FrameGraph, TwoSystemCycleIsRefusedNamingBoth) {
  FrameGraphBuilder b;
  b.add(desc("fit", Phase::Modeling, {access_entry<B>()}, {access_entry<A>()}), noop());
  b.add(desc("tessellate", Phase::Modeling, {access_entry<A>()}, {access_entry<B>()}), noop());
  auto g = b.compile();
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().message.find("cycle between systems 'fit' and 'tessellate'"), std::string::npos)
      << g.error().message;
}

TEST(FrameGraph, LongerCycleIsRefused) {
  FrameGraphBuilder b;
  b.add(desc("x", Phase::Modeling, {access_entry<C>()}, {access_entry<A>()}), noop());
  b.add(desc("y", Phase::Modeling, {access_entry<A>()}, {access_entry<B>()}), noop());
  b.add(desc("z", Phase::Modeling, {access_entry<B>()}, {access_entry<C>()}), noop());
  auto g = b.compile();
  ASSERT_FALSE(g);
  EXPECT_NE(g.error().message.find("cycle in phase modeling"), std::string::npos) << g.error().message;
}

TEST(FrameGraph, BadDeclarationsAreRefused) {
  {
    FrameGraphBuilder b;
    b.add(desc("same", Phase::Input, {}, {}), noop());
    b.add(desc("same", Phase::Render, {}, {}), noop());
    auto g = b.compile();
    ASSERT_FALSE(g);
    EXPECT_NE(g.error().message.find("two systems are named 'same'"), std::string::npos);
  }
  {
    FrameGraphBuilder b;
    b.add(desc("a", Phase::Input, {}, {}, {"ghost"}), noop());
    auto g = b.compile();
    ASSERT_FALSE(g);
    EXPECT_NE(g.error().message.find("'ghost', which does not exist"), std::string::npos);
  }
  {
    FrameGraphBuilder b;
    b.add(desc("early", Phase::Input, {}, {}, {"late"}), noop());
    b.add(desc("late", Phase::Render, {}, {}), noop());
    auto g = b.compile();
    ASSERT_FALSE(g);
    EXPECT_NE(g.error().message.find("of the later phase render"), std::string::npos) << g.error().message;
  }
}

TEST(FrameGraph, ReadersSeeThisFramesWrites) {
  ecs::Registry r;
  Resources res;
  res.emplace<A>();
  res.emplace<B>();
  FrameGraphBuilder b;
  b.add(desc("double", Phase::Modeling, {access_entry<A>()}, {access_entry<B>()}),
        [](SystemContext& ctx) { ctx.resource<B>().value = 2 * ctx.resource<const A>().value; });
  b.add(desc("count", Phase::Modeling, {}, {access_entry<A>()}), [](SystemContext& ctx) { ++ctx.resource<A>().value; });
  auto g = b.compile();
  ASSERT_TRUE(g);
  g->run_frame(r, res, {});
  EXPECT_EQ(res.get<B>().value, 2);
  g->run_frame(r, res, {});
  EXPECT_EQ(res.get<B>().value, 4);
}

// A typed system, as tools write them.
struct SpawnSystem {
  static constexpr std::string_view kName = "test.spawn";
  static constexpr Phase kPhase = Phase::Interaction;
  using Reads = TypeList<>;
  using Writes = TypeList<A>;
  void run(Context<SpawnSystem>& ctx) {
    const auto e = ctx.create();
    ctx.emplace(e, A{static_cast<int>(ctx.frame().index)});
  }
};
struct CountSystem {
  static constexpr std::string_view kName = "test.count";
  static constexpr Phase kPhase = Phase::Modeling;
  using Reads = TypeList<A>;
  using Writes = TypeList<Log>;
  void run(Context<CountSystem>& ctx) {
    int n = 0;
    ctx.view<const A>().each([&](const A&) { ++n; });
    ctx.resource<Log>().lines.push_back(std::to_string(n));
  }
};

TEST(FrameGraph, TypedSystemsAndSyncPoints) {
  ecs::Registry r;
  Resources res;
  res.emplace<Log>();
  FrameGraphBuilder b;
  b.add(CountSystem{});
  b.add(SpawnSystem{});
  auto g = b.compile();
  ASSERT_TRUE(g);
  for (std::uint64_t i = 0; i < 3; ++i) g->run_frame(r, res, {i, 0.0, 0.0});
  // Entities created in the interaction phase are visible in the modeling phase of the same frame.
  EXPECT_EQ(res.get<Log>().lines, (std::vector<std::string>{"1", "2", "3"}));
}

// Deterministic work spread over many systems, some conflicting, some not.
FrameGraphBuilder make_busy_graph() {
  FrameGraphBuilder b;
  b.add(desc("spawn", Phase::Interaction, {}, {access_entry<A>(), access_entry<B>()}), [](SystemContext& ctx) {
    for (int i = 0; i < 20; ++i) {
      auto e = ctx.commands().create();
      ctx.commands().emplace(e, A{int(ctx.frame().index) * 100 + i});
      if (i % 2 == 0) ctx.commands().emplace(e, B{i});
    }
  });
  for (int k = 0; k < 8; ++k) {
    // Eight independent readers of A each emitting C entities (structural writes of C).
    b.add(desc("emit" + std::to_string(k), Phase::Modeling, {access_entry<A>()}, {access_entry<C>()},
               k == 0 ? std::vector<std::string>{} : std::vector<std::string>{"emit" + std::to_string(k - 1)}),
          [k](SystemContext& ctx) {
            ctx.view<const A>().each([&](ecs::Entity, const A& a) {
              if ((a.value + k) % 7 == 0) ctx.commands().emplace(ctx.commands().create(), C{a.value * 10 + k});
            });
          });
  }
  for (int k = 0; k < 4; ++k) {
    b.add(desc("bump" + std::to_string(k), Phase::Modeling, {}, {access_entry<B>()},
               k == 0 ? std::vector<std::string>{} : std::vector<std::string>{"bump" + std::to_string(k - 1)}),
          [k](SystemContext& ctx) { ctx.view<B>().each([&](B& v) { v.value = (v.value * 3 + k) % 1000003; }); });
  }
  b.add(desc("parallel_a", Phase::RenderPrep, {access_entry<A>()}, {}), [](SystemContext&) {});
  b.add(desc("parallel_b", Phase::RenderPrep, {access_entry<B>()}, {}), [](SystemContext&) {});
  return b;
}

std::vector<std::string> snapshot(ecs::Registry& r) {
  std::vector<std::string> out;
  r.each_entity([&](ecs::Entity e) {
    std::string s = std::to_string(e.raw());
    if (auto* a = r.try_get<A>(e)) s += " A" + std::to_string(a->value);
    if (auto* b = r.try_get<B>(e)) s += " B" + std::to_string(b->value);
    if (auto* c = r.try_get<C>(e)) s += " C" + std::to_string(c->value);
    out.push_back(s);
  });
  return out;
}

TEST(FrameGraph, ParallelExecutionGivesTheSerialResult) {
  ecs::Registry serial_world, parallel_world;
  Resources serial_res, parallel_res;
  auto serial = make_busy_graph().compile({.worker_threads = 0});
  auto parallel = make_busy_graph().compile({.worker_threads = 3, .min_parallel_phase_us = 0.0});
  ASSERT_TRUE(serial) << serial.error().message;
  ASSERT_TRUE(parallel) << parallel.error().message;
  EXPECT_EQ(serial->execution_order(), parallel->execution_order());
  for (std::uint64_t f = 0; f < 25; ++f) {
    serial->run_frame(serial_world, serial_res, {f, f / 90.0, 1 / 90.0});
    parallel->run_frame(parallel_world, parallel_res, {f, f / 90.0, 1 / 90.0});
  }
  EXPECT_GT(serial_world.alive_count(), 500u);
  EXPECT_EQ(snapshot(serial_world), snapshot(parallel_world));
}

TEST(FrameGraph, IndependentSystemsRunConcurrently) {
  std::atomic<int> inside{0};
  std::atomic<int> saw_both{0};
  auto rendezvous = [&](SystemContext&) {
    ++inside;
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
    while (inside.load() < 2 && std::chrono::steady_clock::now() < deadline) std::this_thread::yield();
    if (inside.load() >= 2) ++saw_both;
  };
  FrameGraphBuilder b;
  b.add(desc("left", Phase::RenderPrep, {access_entry<A>()}, {access_entry<B>()}), rendezvous);
  b.add(desc("right", Phase::RenderPrep, {access_entry<A>()}, {access_entry<C>()}), rendezvous);
  auto g = b.compile({.worker_threads = 1, .min_parallel_phase_us = 0.0});
  ASSERT_TRUE(g);
  ecs::Registry r;
  Resources res;
  for (int frame = 0; frame < 3; ++frame) {
    saw_both = 0;
    inside = 0;
    g->run_frame(r, res, {});
    EXPECT_EQ(saw_both.load(), 2) << "both systems were inside at the same time, frame " << frame;
  }
}

TEST(FrameGraphDeathTest, StructuralChangeInsideASystemIsRefused) {
  FrameGraphBuilder b;
  b.add(desc("rogue", Phase::Modeling, {}, {}), [](SystemContext& ctx) { (void)ctx.registry_unchecked().create(); });
  auto g = b.compile({.worker_threads = 0});
  ASSERT_TRUE(g);
  ecs::Registry r;
  Resources res;
  EXPECT_DEATH(g->run_frame(r, res, {}), "structural change \\(create\\)");
}

TEST(FrameGraphDeathTest, UndeclaredAccessIsRefusedNamingTheSystem) {
  FrameGraphBuilder b;
  b.add(desc("sneaky", Phase::Modeling, {access_entry<A>()}, {}),
        [](SystemContext& ctx) { ctx.view<A>().each([](A& a) { a.value = 1; }); });
  auto g = b.compile({.worker_threads = 0});
  ASSERT_TRUE(g);
  ecs::Registry r;
  Resources res;
  EXPECT_DEATH(g->run_frame(r, res, {}), "system 'sneaky' writes 'test.A' without declaring it");
}

TEST(FrameGraph, TimingsAndDot) {
  FrameGraphBuilder b;
  b.add(desc("input.pen", Phase::Input, {}, {access_entry<A>()}), noop());
  b.add(desc("tool.draw", Phase::Interaction, {access_entry<A>()}, {access_entry<B>()}), noop());
  b.add(desc("tool.mirror", Phase::Interaction, {access_entry<B>()}, {access_entry<C>()}), noop());
  auto g = b.compile({.worker_threads = 0, .timing_window = 8});
  ASSERT_TRUE(g);
  ecs::Registry r;
  Resources res;
  for (std::uint64_t i = 0; i < 12; ++i) g->run_frame(r, res, {i, 0, 0});

  const auto stats = g->timing_stats();
  ASSERT_EQ(stats.size(), 3u);
  EXPECT_EQ(stats[1].name, "tool.draw");
  EXPECT_EQ(stats[1].samples, 12u);
  EXPECT_LE(stats[1].p50_us, stats[1].max_us);

  std::ostringstream json_text;
  g->write_timings_json(json_text);
  const auto json = nlohmann::json::parse(json_text.str());
  EXPECT_EQ(json["frames"], 12);
  EXPECT_EQ(json["window"], 8);
  ASSERT_EQ(json["systems"].size(), 3u);
  EXPECT_EQ(json["systems"][2]["name"], "tool.mirror");
  EXPECT_EQ(json["systems"][2]["phase"], "interaction");
  EXPECT_TRUE(json["systems"][0].contains("p95_us"));

  std::ostringstream dot;
  g->write_dot(dot);
  const std::string text = dot.str();
  EXPECT_NE(text.find("digraph frame_graph"), std::string::npos);
  EXPECT_NE(text.find("label=\"interaction\""), std::string::npos);
  EXPECT_NE(text.find("s1 -> s2 [label=\"test.B\"]"), std::string::npos) << text;
  EXPECT_NE(text.find("reads: test.A\\nwrites: test.B"), std::string::npos) << text;
}

TEST(FrameGraph, DeclaredPoolsExistBeforeSystemsRun) {
  FrameGraphBuilder b;
  bool had_pool = false;
  b.add(desc("check", Phase::Modeling, {access_entry<C>()}, {}),
        [&](SystemContext& ctx) { had_pool = ctx.registry_unchecked().find_pool<C>() != nullptr; });
  auto g = b.compile({.worker_threads = 0});
  ASSERT_TRUE(g);
  ecs::Registry r;
  Resources res;
  g->run_frame(r, res, {});
  EXPECT_TRUE(had_pool);
}

}  // namespace
}  // namespace spatial::frame

namespace spatial::frame {
namespace {

// Main-thread systems (window and input polling) run on the thread that calls run_frame,
// while the other systems of their phase run on the pool beside them.
TEST(FrameGraph, MainThreadSystemsRunOnTheCallersThreadOthersStillInParallel) {
  const std::thread::id caller = std::this_thread::get_id();
  std::atomic<int> on_caller{0}, main_runs{0}, other_runs{0};
  FrameGraphBuilder b;
  for (int i = 0; i < 4; ++i) {
    SystemDesc d = desc("poll_" + std::to_string(i), Phase::Input, {}, {});
    d.thread = ThreadAffinity::Main;
    b.add(d, [&](SystemContext&) {
      ++main_runs;
      if (std::this_thread::get_id() == caller) ++on_caller;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    });
  }
  std::atomic<int> off_caller{0};
  for (int i = 0; i < 4; ++i)
    b.add(desc("work_" + std::to_string(i), Phase::Input, {}, {}), [&](SystemContext&) {
      ++other_runs;
      if (std::this_thread::get_id() != caller) ++off_caller;
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    });
  auto g = b.compile({.worker_threads = 2, .min_parallel_phase_us = 0.0});
  ASSERT_TRUE(g) << g.error().message;
  ecs::Registry r;
  Resources res;
  for (std::uint64_t f = 0; f < 20; ++f) g->run_frame(r, res, {f, f / 90.0, 1 / 90.0});
  EXPECT_EQ(main_runs.load(), 80);
  EXPECT_EQ(on_caller.load(), 80);  // every one of them, every frame
  EXPECT_EQ(other_runs.load(), 80);
  EXPECT_GT(off_caller.load(), 0);  // the others went to the pool's threads
  // The graph's description says so.
  std::ostringstream json;
  g->write_timings_json(json);
  EXPECT_NE(json.str().find("\"thread\": \"main\""), std::string::npos) << json.str().substr(0, 400);
}

// The typed form: kThread.
struct PollSystem {
  static constexpr std::string_view kName = "test.poll";
  static constexpr Phase kPhase = Phase::Input;
  static constexpr ThreadAffinity kThread = ThreadAffinity::Main;
  using Reads = TypeList<>;
  using Writes = TypeList<>;
  void run(Context<PollSystem>&) {}
};
TEST(FrameGraph, TypedSystemsDeclareTheirThread) {
  EXPECT_EQ(describe<PollSystem>().thread, ThreadAffinity::Main);
  EXPECT_EQ(describe<PollSystem>().name, "test.poll");
}

}  // namespace
}  // namespace spatial::frame
