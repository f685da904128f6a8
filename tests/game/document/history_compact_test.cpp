// Compacting a history (game/document/history.h, compacted(); `spatial-sketch
// history DOC --compact`): on random sessions with branches, drags, settings
// changes and names, every kind of request keeps the document, keeps every
// surviving step's document state (undo to the empty document, redo along
// every surviving branch), keeps names, counts what it dropped, renumbers in
// the old order, refuses to drop the current step, saves and reopens equal,
// and makes a long history's file smaller.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <random>
#include <set>

#include "game/document/document_open.h"
#include "game/document/editor.h"
#include "game/document/history.h"
#include "game/document/store/document_store.h"

namespace spatial::document {
namespace {

using nlohmann::json;

std::string temp(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".ssk");
  for (const char* suffix : {"", "-wal", "-shm", ".bak1", ".tmp"}) std::filesystem::remove(p.string() + suffix);
  return p.string();
}

struct Session {
  ecs::Registry reg;
  Document doc{reg};
  Editor editor{doc};
  explicit Session(std::uint64_t seed = 1) { doc.seed_ids(seed); }
  const History& history() const { return editor.history(); }
  bool exec(const char* id, const json& p, std::string key = {}, double time_s = 0.0) {
    return static_cast<bool>(editor.execute(id, p, key, time_s));
  }
};

json stroke_samples(std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-100.0, 100.0);
  const double x = u(rng), y = u(rng), z = u(rng);
  json s = json::array();
  for (int k = 0; k < n; ++k)
    s.push_back({k / 120.0, x + 3.0 * k, y + 40.0 * std::sin(0.05 * k), z, 1.0, 0.0, 0.0, 0.0});
  return s;
}

std::vector<ObjectId> of_kind(const Document& doc, const char* kind) {
  std::vector<ObjectId> out;
  for (ObjectId id : doc.ids())
    if (doc.get(id)->value("kind", "") == kind) out.push_back(id);
  return out;
}

// A designer's random session: strokes, curves and their drags (merge keys),
// moves, mirror on and off (settings), layers, undo, redo, checkouts (so
// branches), names.
void random_session(Session& s, std::mt19937& rng, int actions, int samples = 16) {
  std::uniform_real_distribution<double> u(-50.0, 50.0);
  auto pick = [&](const std::vector<ObjectId>& ids) { return ids[rng() % ids.size()]; };
  int drags = 0, names = 0;
  for (int a = 0; a < actions; ++a) {
    const int r = static_cast<int>(rng() % 100);
    if (r < 18) {
      s.exec("stroke.draw", {{"samples", stroke_samples(rng, samples)}});
    } else if (r < 30) {
      s.exec("curve.create", {{"points", {{u(rng), u(rng), 0}, {u(rng), u(rng), 5}, {u(rng), u(rng), 10}}}});
    } else if (r < 42) {
      const auto curves = of_kind(s.doc, kCurve);
      if (curves.empty()) continue;
      const ObjectId c = pick(curves);
      const std::string key = "drag-" + std::to_string(++drags);
      for (int f = 0, frames = 2 + static_cast<int>(rng() % 6); f < frames; ++f)
        s.exec("curve.move_point", {{"curve", c}, {"index", 1}, {"position", {u(rng), u(rng), 5}}}, key, 0.01 * f);
    } else if (r < 48) {
      const auto strokes = of_kind(s.doc, kStroke);
      if (strokes.empty()) continue;
      s.exec("object.move", {{"objects", {pick(strokes)}}, {"offset", {u(rng), 0, 0}}});
    } else if (r < 52) {
      s.exec("mirror.toggle", json::object());
    } else if (r < 55) {
      s.exec("layer.create", {{"name", "layer " + std::to_string(a)}});
    } else if (r < 70) {
      for (int k = 1 + static_cast<int>(rng() % 3); k > 0 && s.history().can_undo(); --k) (void)s.editor.undo();
    } else if (r < 77) {
      if (s.history().can_redo()) (void)s.editor.redo();
    } else if (r < 86) {
      (void)s.editor.checkout(rng() % (s.history().size() + 1));
    } else if (s.history().size() > 0) {
      const NodeId n = 1 + rng() % s.history().size();
      (void)s.editor.name(n, "version " + std::to_string(++names));
    }
  }
}

// The document's hash at every node of `h` (checked out on a copy of `doc`, which is at h.current()).
std::vector<std::uint64_t> hashes_at(const Document& doc, History h) {
  ecs::Registry reg;
  Document d(reg);
  EXPECT_TRUE(d.from_json(doc.to_json()));
  std::vector<std::uint64_t> out(h.size() + 1);
  for (NodeId n = 0; n <= h.size(); ++n) {
    EXPECT_TRUE(h.checkout(d, n));
    out[n] = d.hash();
  }
  return out;
}

bool descends_from(const History& h, NodeId node, NodeId ancestor) {
  for (;; node = h.node(node).parent) {
    if (node == ancestor) return true;
    if (node == 0) return false;
  }
}

// Every property of a compaction, checked against the old history by brute force.
void check(const Document& doc, const History& old, const CompactRequest& request, const CompactedHistory& c,
           const std::string& what) {
  SCOPED_TRACE(what);
  const History& now = c.history;
  const std::size_t count = old.size() + 1;
  ASSERT_EQ(c.new_id.size(), count);
  // Which old steps survive, and which are folded into the new step 1.
  NodeId fold = request.kind == CompactKind::kBefore ? request.node
                : request.kind == CompactKind::kAll  ? old.current()
                                                     : 0;
  const std::vector<NodeId> fold_path = old.path_to(fold);
  std::vector<char> survives(count, 0);
  survives[0] = 1;
  NodeId tip = old.current();
  while (!old.node(tip).children.empty()) tip = old.node(tip).children.back();
  for (NodeId n = 1; n < count; ++n) {
    switch (request.kind) {
      case CompactKind::kBefore:
        survives[n] = descends_from(old, n, fold);
        break;
      case CompactKind::kBranches:
        survives[n] = descends_from(old, tip, n);
        break;
      case CompactKind::kAll:
        survives[n] = n == fold;
        break;
    }
  }
  std::size_t expect_dropped = 0;
  for (NodeId n = 1; n < count; ++n) {
    EXPECT_EQ(c.new_id[n] != kDroppedNode, survives[n] != 0) << "old step " << n;
    const bool on_fold_path = std::find(fold_path.begin(), fold_path.end(), n) != fold_path.end();
    if (!survives[n] && !on_fold_path) ++expect_dropped;
  }
  EXPECT_EQ(c.new_id[0], 0u);
  EXPECT_EQ(c.dropped, expect_dropped);
  EXPECT_EQ(c.folded, fold_path.size() >= 2 ? fold_path.size() : 0u);
  EXPECT_EQ(c.folded_into, fold_path.size() >= 2 ? fold : 0u);
  EXPECT_EQ(old.size(), now.size() + c.removed());
  EXPECT_EQ(c.changed, now.size() != old.size());
  // Renumbered 1..n in the old order, parents kept.
  std::vector<NodeId> old_of(now.size() + 1, kDroppedNode);
  NodeId last = 0;
  for (NodeId n = 1; n < count; ++n) {
    if (c.new_id[n] == kDroppedNode) continue;
    EXPECT_EQ(c.new_id[n], last + 1) << "old step " << n;
    last = c.new_id[n];
    old_of[last] = n;
  }
  EXPECT_EQ(last, now.size());
  for (NodeId k = 1; k <= now.size(); ++k) {
    const NodeId o = old_of[k];
    const HistoryNode& n = now.node(k);
    EXPECT_EQ(n.name, old.node(o).name) << "a surviving step keeps its name";
    if (o == c.folded_into) {
      EXPECT_EQ(k, 1u);
      EXPECT_EQ(n.parent, 0u);
      EXPECT_EQ(n.command, kCompactedCommand);
      EXPECT_EQ(n.params.json().value("steps", 0u), fold_path.size());
    } else {
      EXPECT_EQ(n.parent, c.new_id[old.node(o).parent]);
      EXPECT_EQ(n.command, old.node(o).command);
      EXPECT_EQ(n.params.json(), old.node(o).params.json());
    }
  }
  EXPECT_EQ(now.current(), c.new_id[old.current()]);
  // Names: the surviving ones kept (above), the others listed.
  std::vector<NodeId> gone;
  for (NodeId n = 1; n < count; ++n)
    if (!old.node(n).name.empty() && c.new_id[n] == kDroppedNode) gone.push_back(n);
  EXPECT_EQ(c.dropped_names, gone);
  std::vector<std::size_t> gone_alternatives;
  const auto alternatives = old.alternatives();
  for (std::size_t k = 0; k < alternatives.size(); ++k)
    if (c.new_id[alternatives[k].tip] == kDroppedNode) gone_alternatives.push_back(k);
  EXPECT_EQ(c.dropped_alternatives, gone_alternatives);
  // Every surviving step is the document it was; the root is the empty document.
  const auto old_hashes = hashes_at(doc, old), new_hashes = hashes_at(doc, now);
  EXPECT_EQ(new_hashes[now.current()], doc.hash()) << "compacting never changes the document";
  for (NodeId n = 0; n < count; ++n)
    if (c.new_id[n] != kDroppedNode) {
      EXPECT_EQ(new_hashes[c.new_id[n]], old_hashes[n]) << "old step " << n;
    }
  // Undo all (step by step) empties the document; redo, step by step, along
  // the current alternative's line reaches its tip (or, for `all`, the
  // current step) through the states the old steps had.
  ecs::Registry reg;
  Document d(reg);
  ASSERT_TRUE(d.from_json(doc.to_json()));
  History h = now;
  while (h.can_undo()) ASSERT_TRUE(h.undo(d));
  EXPECT_EQ(d.size(), 0u);
  EXPECT_EQ(d.hash(), old_hashes[0]);
  const NodeId target = c.new_id[tip] != kDroppedNode ? c.new_id[tip] : now.current();
  for (NodeId k : now.path_to(target)) {
    ASSERT_TRUE(h.redo(d, k));
    EXPECT_EQ(d.hash(), old_hashes[old_of[k]]) << "new step " << k << ", old " << old_of[k];
  }
  // And plain redo (the most recent branch each time) goes on to a surviving tip as it was.
  while (h.can_redo()) ASSERT_TRUE(h.redo(d));
  EXPECT_EQ(d.hash(), old_hashes[old_of[h.current()]]);
}

CompactRequest before(NodeId n) { return {CompactKind::kBefore, n}; }

TEST(HistoryCompact, RandomSessionsEveryKind) {
  int branched = 0, named = 0, refused = 0, folded = 0;  // what the sessions exercised
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    std::mt19937 rng(seed);
    Session s(seed);
    random_session(s, rng, 70);
    const History& old = s.history();
    const std::uint64_t hash = s.doc.hash();
    const json old_json = old.to_json();
    const std::string tag = "seed " + std::to_string(seed) + ", " + std::to_string(old.size()) + " steps";
    // Before every step on the current one's path, the root and the current step included.
    std::vector<NodeId> on_path = old.path_to(old.current());
    on_path.insert(on_path.begin(), 0);
    for (NodeId n : on_path) {
      auto c = compacted(old, s.doc, before(n));
      ASSERT_TRUE(c) << tag << ": " << c.error().message;
      check(s.doc, old, before(n), *c, tag + ", before:" + std::to_string(n));
      folded += c->folded > 2 && !c->dropped_alternatives.empty();
    }
    for (CompactKind kind : {CompactKind::kBranches, CompactKind::kAll}) {
      auto c = compacted(old, s.doc, {kind, 0});
      ASSERT_TRUE(c) << tag << ": " << c.error().message;
      check(s.doc, old, {kind, 0}, *c, tag + (kind == CompactKind::kAll ? ", all" : ", branches"));
      // Compacting again changes nothing more.
      auto again = compacted(c->history, s.doc, {kind, 0});
      ASSERT_TRUE(again);
      EXPECT_FALSE(again->changed) << tag;
      EXPECT_EQ(again->history.to_json(), c->history.to_json());
    }
    // A step off the current one's path: refused when the current step is not at or after it.
    for (NodeId n = 1; n <= old.size(); ++n) {
      if (descends_from(old, old.current(), n)) continue;
      auto c = compacted(old, s.doc, before(n));
      ASSERT_FALSE(c) << tag << ", before:" << n;
      ++refused;
      EXPECT_NE(c.error().message.find("would drop the current step " + std::to_string(old.current())),
                std::string::npos)
          << c.error().message;
      EXPECT_NE(c.error().message.find("check out step " + std::to_string(n)), std::string::npos) << c.error().message;
    }
    EXPECT_EQ(s.doc.hash(), hash);
    EXPECT_EQ(old.to_json(), old_json) << "compacting never changes the history it is given";
    branched += old.alternatives().size() >= 3;
    for (NodeId n = 1; n <= old.size(); ++n) named += !old.node(n).name.empty();
  }
  EXPECT_GE(branched, 4);
  EXPECT_GE(named, 8);
  EXPECT_GE(refused, 20);
  EXPECT_GE(folded, 8);
}

TEST(HistoryCompact, BeforeANamedStepKeepsItsLineAndTheNames) {
  // 1 body, 2 roof (undone: alternative 1), 3 door "version B", 4 wheel, 5 hood (undone), 6 seat "seat".
  Session s;
  ASSERT_TRUE(s.exec("layer.create", {{"name", "body"}}));
  ASSERT_TRUE(s.exec("layer.create", {{"name", "roof"}}));
  ASSERT_TRUE(s.editor.undo());
  ASSERT_TRUE(s.exec("mirror.toggle", json::object()));  // 3: a settings change
  ASSERT_TRUE(s.editor.name(3, "version B"));
  ASSERT_TRUE(s.exec("layer.create", {{"name", "wheel"}}));  // 4
  ASSERT_TRUE(s.exec("layer.create", {{"name", "hood"}}));   // 5
  ASSERT_TRUE(s.editor.undo());
  ASSERT_TRUE(s.exec("layer.create", {{"name", "seat"}}));  // 6
  ASSERT_TRUE(s.editor.name(6, "seat"));
  ASSERT_TRUE(s.editor.name(2, "roof"));
  const History& old = s.history();
  ASSERT_EQ(old.size(), 6u);
  auto request = parse_compact_request(old, "before:version B");
  ASSERT_TRUE(request) << request.error().message;
  EXPECT_EQ(request->kind, CompactKind::kBefore);
  EXPECT_EQ(request->node, 3u);
  auto c = compacted(old, s.doc, *request);
  ASSERT_TRUE(c) << c.error().message;
  check(s.doc, old, *request, *c, "before:version B");
  const History& h = c->history;
  ASSERT_EQ(h.size(), 4u);  // history.compacted, wheel, hood, seat
  EXPECT_EQ(h.node(1).command, kCompactedCommand);
  EXPECT_EQ(h.node(1).name, "version B");
  EXPECT_EQ(h.node(1).params.json(), json({{"steps", 2}}));
  EXPECT_FALSE(h.node(1).delta.settings_after.is_null()) << "mirror on, as at step 3";
  EXPECT_EQ(h.node(1).delta.objects.size(), 1u) << "the body layer";
  EXPECT_EQ(h.node(4).name, "seat");
  EXPECT_EQ(h.current(), 4u);
  EXPECT_EQ(c->renumbered(6), 4u);
  EXPECT_EQ(c->renumbered(5), 3u);
  EXPECT_EQ(c->renumbered(2), kDroppedNode);
  EXPECT_EQ(c->folded, 2u);
  EXPECT_EQ(c->dropped, 1u);  // roof
  EXPECT_EQ(c->removed(), 2u);
  EXPECT_EQ(c->dropped_names, std::vector<NodeId>{2});
  EXPECT_EQ(c->dropped_alternatives, std::vector<std::size_t>{0});
  ASSERT_EQ(h.alternatives().size(), 2u);
  EXPECT_EQ(History::display_name(h.alternatives(), 0), "version B");
  EXPECT_EQ(History::display_name(h.alternatives(), 1), "seat");
  EXPECT_EQ(*h.resolve("version B"), 1u);
  // The editor goes on from the compacted history: new steps are numbered after it.
  Editor editor(s.doc, h);
  ASSERT_TRUE(editor.execute("layer.create", {{"name", "later"}}));
  EXPECT_EQ(editor.history().current(), 5u);
  ASSERT_TRUE(editor.checkout(0));
  EXPECT_EQ(s.doc.size(), 0u);
  EXPECT_FALSE(s.doc.settings().mirror);
  ASSERT_TRUE(editor.checkout(1));
  EXPECT_TRUE(s.doc.settings().mirror);
  EXPECT_EQ(s.doc.size(), 1u);
}

TEST(HistoryCompact, BeforeAFirstStepKeepsItAsItIs) {
  Session s;
  ASSERT_TRUE(s.exec("layer.create", {{"name", "a"}}));
  ASSERT_TRUE(s.exec("layer.create", {{"name", "b"}}));
  ASSERT_TRUE(s.editor.checkout(0));
  ASSERT_TRUE(s.exec("layer.create", {{"name", "c"}}));  // 3: a second first step
  ASSERT_TRUE(s.exec("layer.create", {{"name", "d"}}));  // 4
  auto c = compacted(s.history(), s.doc, before(3));
  ASSERT_TRUE(c);
  check(s.doc, s.history(), before(3), *c, "before:3");
  EXPECT_EQ(c->folded, 0u);
  EXPECT_EQ(c->history.node(1).command, "layer.create");
  EXPECT_EQ(c->dropped, 2u);
  // Nothing to drop: unchanged.
  auto none = compacted(s.history(), s.doc, before(0));
  ASSERT_TRUE(none);
  EXPECT_FALSE(none->changed);
  EXPECT_EQ(none->history.to_json(), s.history().to_json());
}

TEST(HistoryCompact, AllAtTheRootEmptiesTheHistory) {
  Session s;
  ASSERT_TRUE(s.exec("layer.create", {{"name", "a"}}));
  ASSERT_TRUE(s.editor.undo());
  auto c = compacted(s.history(), s.doc, {CompactKind::kAll, 0});
  ASSERT_TRUE(c);
  EXPECT_EQ(c->history.size(), 0u);
  EXPECT_EQ(c->history.current(), 0u);
  EXPECT_EQ(c->dropped, 1u);
  History empty;
  auto again = compacted(empty, s.doc, {CompactKind::kAll, 0});
  ASSERT_TRUE(again);
  EXPECT_FALSE(again->changed);
}

TEST(HistoryCompact, RequestsAreParsedAndBadOnesNamed) {
  Session s;
  ASSERT_TRUE(s.exec("layer.create", {{"name", "a"}}));
  ASSERT_TRUE(s.editor.name(1, "first"));
  EXPECT_EQ(parse_compact_request(s.history(), "before:1")->node, 1u);
  EXPECT_EQ(parse_compact_request(s.history(), "before:first")->node, 1u);
  EXPECT_EQ(parse_compact_request(s.history(), "branches")->kind, CompactKind::kBranches);
  EXPECT_EQ(parse_compact_request(s.history(), "all")->kind, CompactKind::kAll);
  auto missing = parse_compact_request(s.history(), "before:9");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("there is no step 9"), std::string::npos) << missing.error().message;
  auto unnamed = parse_compact_request(s.history(), "before:second");
  ASSERT_FALSE(unnamed);
  EXPECT_NE(unnamed.error().message.find("no step is named 'second'"), std::string::npos);
  auto bad = parse_compact_request(s.history(), "everything");
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("before:NODE"), std::string::npos) << bad.error().message;
  EXPECT_FALSE(compacted(s.history(), s.doc, before(7))) << "a step that is not there";
}

// Saved to an .ssk and opened again: the same document and the same (compacted) history.
TEST(HistoryCompact, SavedAndReopenedEqual) {
  for (std::uint32_t seed = 11; seed <= 13; ++seed) {
    std::mt19937 rng(seed);
    Session s(seed);
    random_session(s, rng, 60);
    const std::vector<NodeId> path = s.history().path_to(s.history().current());
    for (const CompactRequest request :
         {before(path.empty() ? 0 : path[path.size() / 2]), CompactRequest{CompactKind::kBranches, 0},
          CompactRequest{CompactKind::kAll, 0}}) {
      auto c = compacted(s.history(), s.doc, request);
      ASSERT_TRUE(c) << c.error().message;
      const std::string file = temp("history_compact_" + std::to_string(seed));
      ASSERT_TRUE(write_database(file, s.doc, c->history));
      ecs::Registry reg;
      Document doc(reg);
      History history;
      store::StoreLoad load;
      auto opened = store::DocumentStore::open(file, doc, history, &load);
      ASSERT_TRUE(opened) << opened.error().message;
      EXPECT_TRUE(load.problems.empty());
      EXPECT_EQ(doc.hash(), s.doc.hash());
      EXPECT_EQ(doc.header_json(), s.doc.header_json());
      EXPECT_EQ(history.to_json(), c->history.to_json());
      while (history.can_undo()) ASSERT_TRUE(history.undo(doc));
      EXPECT_EQ(doc.size(), 0u) << "undo all of the reopened file reaches the empty document";
      opened->reset();
      for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(file + suffix);
    }
  }
}

// A long day (strokes moved again and again, abandoned branches): compacted, the file is much smaller.
TEST(HistoryCompact, ALongHistorysFileShrinks) {
  std::mt19937 rng(5);
  Session s(5);
  for (int k = 0; k < 30; ++k) ASSERT_TRUE(s.exec("stroke.draw", {{"samples", stroke_samples(rng, 200)}}));
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(s.editor.undo());
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(s.exec("stroke.draw", {{"samples", stroke_samples(rng, 200)}}));  // a branch
  const auto strokes = of_kind(s.doc, kStroke);
  for (int round = 0; round < 4; ++round)
    for (ObjectId id : strokes) ASSERT_TRUE(s.exec("object.move", {{"objects", {id}}, {"offset", {1.0, 0, 0}}}));
  auto size_of = [&](const History& h, const std::string& name) {
    const std::string file = temp(name);
    EXPECT_TRUE(write_database(file, s.doc, h));
    const auto bytes = std::filesystem::file_size(file);
    std::filesystem::remove(file);
    return bytes;
  };
  const auto full = size_of(s.history(), "history_compact_full");
  auto all = compacted(s.history(), s.doc, {CompactKind::kAll, 0});
  auto branches = compacted(s.history(), s.doc, {CompactKind::kBranches, 0});
  const NodeId mid = s.history().path_to(s.history().current())[29];  // the last stroke, before the moves
  auto half = compacted(s.history(), s.doc, before(mid));
  ASSERT_TRUE(all && branches && half);
  EXPECT_EQ(all->history.size(), 1u);
  EXPECT_EQ(branches->dropped, 10u);
  const auto all_bytes = size_of(all->history, "history_compact_all");
  const auto branches_bytes = size_of(branches->history, "history_compact_branches");
  const auto half_bytes = size_of(half->history, "history_compact_half");
  EXPECT_LT(all_bytes * 3, full) << all_bytes << " of " << full;
  EXPECT_LT(branches_bytes, full);
  EXPECT_LT(half_bytes, full);
  EXPECT_LE(all_bytes, half_bytes);
}

}  // namespace
}  // namespace spatial::document
