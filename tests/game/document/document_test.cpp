#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <limits>
#include <random>
#include <set>

#include "game/document/document_file.h"
#include "game/document/editor.h"
#include "game/document/journal.h"

namespace spatial::document {
namespace {

using nlohmann::json;

json stroke_samples(double y0, int n = 30) {
  json s = json::array();
  for (int k = 0; k < n; ++k) s.push_back({k / 120.0, 3.0 * k, y0 + 10.0 * std::sin(k * 0.2), 0.5 * k});
  return s;
}

struct World {
  ecs::Registry registry;
  Document doc{registry};
  Editor editor{doc};
};

TEST(Document, CommandsUndoRedo) {
  World w;
  const std::uint64_t empty = w.doc.hash();
  auto layer = w.editor.execute("layer.create", {{"name", "body"}});
  ASSERT_TRUE(layer) << layer.error().message;
  auto stroke = w.editor.execute("stroke.draw", {{"samples", stroke_samples(0)}, {"colour", {1, 0, 0, 1}}});
  ASSERT_TRUE(stroke) << stroke.error().message;
  ASSERT_EQ(stroke->created.size(), 1u);
  const json s = *w.doc.get(stroke->created[0]);
  EXPECT_EQ(s["kind"], "stroke");
  EXPECT_EQ(s["layer"], layer->created[0]);
  EXPECT_EQ(s["samples"].size(), 30u);
  EXPECT_TRUE(curve_from_json(s["curve"], "c"));
  const std::uint64_t full = w.doc.hash();
  ASSERT_TRUE(w.editor.undo());
  ASSERT_TRUE(w.editor.undo());
  EXPECT_EQ(w.doc.hash(), empty);
  EXPECT_FALSE(w.editor.undo());
  ASSERT_TRUE(w.editor.redo());
  ASSERT_TRUE(w.editor.redo());
  EXPECT_EQ(w.doc.hash(), full);
}

TEST(Document, FailedCommandsChangeNothing) {
  World w;
  auto l = w.editor.execute("layer.create", {{"name", "a"}});
  auto c = w.editor.execute("curve.create", {{"points", {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}}}});
  ASSERT_TRUE(c);
  const std::uint64_t before = w.doc.hash();
  const std::size_t steps = w.editor.history().size();
  auto bad = w.editor.execute("object.delete", {{"objects", {c->created[0], 999}}});
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().message.find("no object 999"), std::string::npos);
  EXPECT_EQ(w.doc.hash(), before);
  EXPECT_EQ(w.editor.history().size(), steps);
  EXPECT_FALSE(w.editor.execute("magic.wand"));
  EXPECT_FALSE(w.editor.execute("curve.create", {{"points", "nope"}}));
  // A locked layer refuses edits of its objects.
  ASSERT_TRUE(w.editor.execute("layer.set_locked", {{"layer", l->created[0]}, {"locked", true}}));
  auto locked = w.editor.execute("object.move", {{"objects", c->created[0]}, {"offset", {1, 0, 0}}});
  ASSERT_FALSE(locked);
  EXPECT_NE(locked.error().message.find("locked"), std::string::npos);
}

TEST(Document, OneDragIsOneUndoStep) {
  World w;
  auto c = w.editor.execute("curve.create", {{"points", {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}}}});
  ASSERT_TRUE(c);
  const std::uint64_t before = w.doc.hash();
  const std::size_t steps = w.editor.history().size();
  for (int k = 1; k <= 10; ++k)
    ASSERT_TRUE(w.editor.execute("curve.move_point",
                                 {{"curve", c->created[0]}, {"index", 1}, {"position", {10, 5 + k, 0}}}, "drag-1"));
  EXPECT_EQ(w.editor.history().size(), steps + 1);
  EXPECT_EQ((*w.doc.get(c->created[0]))["passage"][1][1], 15.0);
  ASSERT_TRUE(w.editor.undo());
  EXPECT_EQ(w.doc.hash(), before);
}

TEST(Document, BranchesAreKeptAndNamed) {
  World w;
  ASSERT_TRUE(w.editor.execute("layer.create", {{"name", "base"}}));
  auto a = w.editor.execute("curve.create", {{"points", {{0, 0, 0}, {10, 0, 0}}}});
  const std::uint64_t version_a = w.doc.hash();
  ASSERT_TRUE(w.editor.history().name(a->node, "version A"));
  ASSERT_TRUE(w.editor.undo());
  auto b = w.editor.execute("curve.create", {{"points", {{0, 0, 0}, {0, 10, 0}}}});
  const std::uint64_t version_b = w.doc.hash();
  EXPECT_EQ(w.editor.history().branch_tips().size(), 2u);
  ASSERT_TRUE(w.editor.checkout(*w.editor.history().find("version A")));
  EXPECT_EQ(w.doc.hash(), version_a);
  ASSERT_TRUE(w.editor.checkout(b->node));
  EXPECT_EQ(w.doc.hash(), version_b);
  EXPECT_FALSE(w.editor.history().name(b->node, "version A"));  // names are unique
}

// Random command sequences: undo all gives the empty document, redo all the
// same state, and saving and loading at any point the same hash and history.
TEST(Document, RandomCommandSequencesRoundTrip) {
  const auto dir = std::filesystem::temp_directory_path() / ("doc_prop_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  for (std::uint32_t seed = 1; seed <= 12; ++seed) {
    std::mt19937 rng(seed);
    World w;
    const std::uint64_t empty = w.doc.hash();
    std::vector<std::uint64_t> hashes{empty};
    for (int step = 0; step < 30; ++step) {
      const auto ids = w.doc.ids();
      std::vector<ObjectId> drawable;
      for (ObjectId id : ids)
        if ((*w.doc.get(id))["kind"] != "layer") drawable.push_back(id);
      const std::size_t steps_before = w.editor.history().size();
      const int pick = std::uniform_int_distribution<int>(0, 7)(rng);
      std::uniform_real_distribution<double> u(-100, 100);
      Result<Editor::Executed> r = make_error("skipped");
      if (pick == 0)
        r = w.editor.execute("layer.create", {{"name", "L" + std::to_string(step)}});
      else if (pick == 1)
        r = w.editor.execute("stroke.draw", {{"samples", stroke_samples(u(rng))}});
      else if (pick == 2)
        r = w.editor.execute("curve.create",
                             {{"points", {{u(rng), u(rng), 0}, {u(rng), u(rng), 50}, {u(rng), u(rng), 100}}}});
      else if (pick == 3)
        r = w.editor.execute("mirror.toggle");
      else if (!drawable.empty()) {
        const ObjectId target = drawable[std::uniform_int_distribution<std::size_t>(0, drawable.size() - 1)(rng)];
        if (pick == 4)
          r = w.editor.execute("object.move", {{"objects", target}, {"offset", {u(rng), 0, 0}}});
        else if (pick == 5)
          r = w.editor.execute("object.copy", {{"objects", target}, {"offset", {0, 20, 0}}});
        else if (pick == 6)
          r = w.editor.execute("object.delete", {{"objects", target}});
        else
          r = w.editor.execute("object.set_style", {{"objects", target}, {"width_mm", 2.5}});
      }
      // A command that changed nothing records no step.
      if (r && w.editor.history().size() > steps_before) hashes.push_back(w.doc.hash());
      // Save and load at a random moment: the same document and history.
      if (step % 7 == 3) {
        const std::string path = (dir / "d.json").string();
        ASSERT_TRUE(save_document(path, w.doc, w.editor.history()));
        ecs::Registry reg2;
        Document doc2(reg2);
        History h2;
        auto report = load_document(path, doc2, h2);
        ASSERT_TRUE(report) << report.error().message;
        EXPECT_TRUE(report->problems.empty());
        EXPECT_EQ(doc2.hash(), w.doc.hash());
        EXPECT_EQ(h2.size(), w.editor.history().size());
        EXPECT_EQ(h2.current(), w.editor.history().current());
        EXPECT_EQ(h2.to_json(), w.editor.history().to_json());
      }
    }
    const std::uint64_t final_hash = w.doc.hash();
    for (std::size_t k = hashes.size() - 1; k > 0; --k) {
      ASSERT_TRUE(w.editor.undo()) << seed;
      EXPECT_EQ(w.doc.hash(), hashes[k - 1]) << "seed " << seed << " step " << k;
    }
    EXPECT_EQ(w.doc.hash(), empty);
    while (w.editor.history().can_redo()) ASSERT_TRUE(w.editor.redo());
    EXPECT_EQ(w.doc.hash(), final_hash) << seed;
  }
  std::filesystem::remove_all(dir);
}

TEST(Document, KeepsWhatNewerVersionsWrote) {
  World w;
  ASSERT_TRUE(
      w.doc.put({{"id", 5}, {"kind", "layer"}, {"name", "x"}, {"visible", true}, {"locked", false}, {"opacity", 0.5}}));
  ASSERT_TRUE(w.doc.put({{"id", 6}, {"kind", "hologram"}, {"beams", {1, 2, 3}}}));
  EXPECT_EQ((*w.doc.get(5))["opacity"], 0.5);
  EXPECT_EQ((*w.doc.get(6))["beams"], json({1, 2, 3}));
  const std::string text = json{
      {"format", "spatial-sketch-document"},
      {"version", 2},
      {"document", w.doc.to_json()},
      {"history", History().to_json()},
      {"plugins", {{"a", 1}}}}.dump();
  ecs::Registry reg2;
  Document doc2(reg2);
  History h2;
  auto report = load_document_text(text, "new.json", doc2, h2);
  ASSERT_TRUE(report);
  EXPECT_EQ(doc2.hash(), w.doc.hash());
  EXPECT_EQ(report->unknown_fields["plugins"]["a"], 1);
  ASSERT_FALSE(report->problems.empty());  // says it came from a newer version
}

TEST(Document, DamagedPartsAreReportedAndTheRestLoads) {
  World w;
  ASSERT_TRUE(w.editor.execute("curve.create", {{"points", {{0, 0, 0}, {10, 0, 0}, {20, 5, 0}}}}));
  json file = {{"format", "spatial-sketch-document"},
               {"version", 1},
               {"document", w.doc.to_json()},
               {"history", {{"nodes", 5}}}};
  file["document"]["objects"].push_back(
      {{"id", 77}, {"kind", "curve"}, {"passage", {{0, 0, 0}}}, {"curve", {{"degree", 3}, {"knots", {0, 1}}}}});
  ecs::Registry reg2;
  Document doc2(reg2);
  History h2;
  auto report = load_document_text(file.dump(), "damaged.json", doc2, h2);
  ASSERT_TRUE(report);
  EXPECT_EQ(doc2.size(), w.doc.size());    // the good objects
  ASSERT_GE(report->problems.size(), 2u);  // the bad curve and the bad history
  EXPECT_NE(report->problems[0].find("curve 77"), std::string::npos);
  // The damaged object survives a re-save verbatim.
  EXPECT_EQ(doc2.to_json()["objects"].back()["id"], 77);
  EXPECT_FALSE(load_document_text("{not json", "x.json", doc2, h2));
  EXPECT_FALSE(load_document_text("{\"format\": \"other\"}", "x.json", doc2, h2));
}

TEST(Document, AFullDiskLeavesTheOldFileAndTheDocumentUnsaved) {
  const auto path =
      (std::filesystem::temp_directory_path() / ("full_" + std::to_string(::getpid()) + ".json")).string();
  World w;
  ASSERT_TRUE(w.editor.execute("curve.create", {{"points", {{0, 0, 0}, {10, 0, 0}}}}));
  ASSERT_TRUE(save_document(path, w.doc, w.editor.history()));
  w.editor.mark_saved();
  std::ifstream a(path);
  const std::string old_bytes((std::istreambuf_iterator<char>(a)), {});
  ASSERT_TRUE(w.editor.execute("curve.create", {{"points", {{0, 0, 0}, {0, 10, 0}}}}));
  SaveOptions full;
  long budget = 100;
  full.write_fn = [&](int fd, const void* data, unsigned long size) -> long {
    if (budget <= 0) {
      errno = ENOSPC;
      return -1;
    }
    const long n = std::min<long>(budget, static_cast<long>(size));
    budget -= n;
    return ::write(fd, data, static_cast<std::size_t>(n));
  };
  Status s = save_document(path, w.doc, w.editor.history(), full);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("No space left"), std::string::npos) << s.error().message;
  EXPECT_NE(s.error().message.find("previous version is untouched"), std::string::npos);
  std::ifstream b(path);
  EXPECT_EQ(std::string((std::istreambuf_iterator<char>(b)), {}), old_bytes);
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
  EXPECT_TRUE(w.editor.modified());
  // Backups rotate on successful saves.
  ASSERT_TRUE(save_document(path, w.doc, w.editor.history()));
  EXPECT_TRUE(std::filesystem::exists(path + ".bak1"));
  for (const char* suffix : {"", ".bak1", ".bak2", ".bak3"}) std::filesystem::remove(path + suffix);
}

// kill -9 while saving, many times: the file is always a complete version.
TEST(Document, KillDuringSaveNeverLeavesAHalfFile) {
  const auto path =
      (std::filesystem::temp_directory_path() / ("kill_" + std::to_string(::getpid()) + ".json")).string();
  World a, b;
  ASSERT_TRUE(a.editor.execute("stroke.draw", {{"samples", stroke_samples(0, 200)}}));
  for (int k = 0; k < 20; ++k) ASSERT_TRUE(b.editor.execute("stroke.draw", {{"samples", stroke_samples(k, 200)}}));
  const std::uint64_t ha = a.doc.hash(), hb = b.doc.hash();
  ASSERT_TRUE(save_document(path, a.doc, a.editor.history()));
  std::mt19937 rng(7);
  for (int round = 0; round < 25; ++round) {
    const pid_t child = ::fork();
    ASSERT_GE(child, 0);
    if (child == 0) {
      for (int k = 0;; ++k)
        (void)save_document(path, k % 2 ? a.doc : b.doc, k % 2 ? a.editor.history() : b.editor.history());
    }
    ::usleep(std::uniform_int_distribution<int>(1000, 30000)(rng));
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    ecs::Registry reg;
    Document doc(reg);
    History h;
    auto report = load_document(path, doc, h);
    ASSERT_TRUE(report) << "round " << round << ": " << report.error().message;
    EXPECT_TRUE(doc.hash() == ha || doc.hash() == hb) << "round " << round;
  }
  for (const char* suffix : {"", ".tmp", ".bak1", ".bak2", ".bak3"}) std::filesystem::remove(path + suffix);
}

// --- ids for more than one writer (document.h, "Object ids") -----------------

std::string temp_path(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".ssk")).string();
}

json three_points(double z) { return {{0, 0, z}, {10, 5, z}, {20, 0, z + 3}}; }

TEST(ObjectIds, CarryTheDocumentsSiteAndTheSessionsBlock) {
  World w;
  w.doc.seed_ids(11);
  auto a = w.editor.execute("curve.create", {{"points", three_points(0)}});
  auto b = w.editor.execute("curve.create", {{"points", three_points(10)}});
  ASSERT_TRUE(a && b);
  const ObjectId first = a->created[0], second = b->created[0];
  EXPECT_GE(first, kFirstSitedId);
  EXPECT_LT(second, kMaxObjectId);
  EXPECT_GE(w.doc.site(), 1u);
  EXPECT_LE(w.doc.site(), kMaxSite);
  EXPECT_EQ(id_site(first), w.doc.site());
  EXPECT_EQ(id_block(first), id_block(second));  // one session, one block, counted on
  EXPECT_EQ(second, first + 1);
  EXPECT_EQ(double(first), first);  // exact in a double
  const json saved = w.doc.to_json();
  EXPECT_EQ(saved["site"], w.doc.site());
  EXPECT_EQ(saved["id_blocks"], json::array({id_block(first)}));
}

TEST(ObjectIds, ANewSessionNeverRepeatsAnIdTheHistoryHolds) {
  const std::string path = temp_path("ids_sessions");
  std::vector<ObjectId> made;
  std::uint64_t site = 0;
  {
    World w;
    w.doc.seed_ids(3);
    auto a = w.editor.execute("curve.create", {{"points", three_points(0)}});
    auto gone = w.editor.execute("curve.create", {{"points", three_points(5)}});
    ASSERT_TRUE(a && gone);
    ASSERT_TRUE(w.editor.undo());  // its id lives on in the history only
    made = {a->created[0], gone->created[0]};
    site = w.doc.site();
    ASSERT_TRUE(save_document(path, w.doc, w.editor.history()));
  }
  // The next sessions, with the same seed (the worst case: the same draws), on the saved file.
  for (int session = 0; session < 3; ++session) {
    ecs::Registry reg;
    Document doc(reg);
    doc.seed_ids(3);
    History history;
    ASSERT_TRUE(load_document(path, doc, history));
    EXPECT_EQ(doc.site(), site);  // kept in the file
    Editor editor(doc, std::move(history));
    auto c = editor.execute("curve.create", {{"points", three_points(20)}});
    ASSERT_TRUE(c);
    const ObjectId id = c->created[0];
    EXPECT_EQ(id_site(id), site);
    for (const ObjectId old : made) EXPECT_NE(id_block(id), id_block(old)) << "session " << session;
    made.push_back(id);
    ASSERT_TRUE(save_document(path, doc, editor.history()));
  }
  // Redoing the undone curve brings back its own id, next to all of them.
  ecs::Registry reg;
  Document doc(reg);
  History history;
  ASSERT_TRUE(load_document(path, doc, history));
  ASSERT_TRUE(history.checkout(doc, 2));
  EXPECT_TRUE(doc.contains(made[1]));
  for (const char* suffix : {"", ".bak1", ".bak2", ".bak3"}) std::filesystem::remove(path + suffix);
}

TEST(ObjectIds, OldDocumentsKeepTheirIdsAndNewOnesNeverMeetThem) {
  World old;
  // A file from before the scheme: a counter from 1 (a layer, a curve; next_id 3).
  json legacy = {{"next_id", 3},
                 {"settings", {{"active_layer", 1}}},
                 {"objects", json::array({{{"id", 1}, {"kind", "layer"}, {"name", "body"}}})}};
  ASSERT_TRUE(old.editor.execute("curve.create", {{"points", three_points(0)}}));
  json curve = *old.doc.get(old.doc.ids()[1]);
  curve["id"] = 2, curve["layer"] = 1;
  legacy["objects"].push_back(curve);
  ecs::Registry reg;
  Document doc(reg);
  std::vector<std::string> problems;
  ASSERT_TRUE(doc.from_json(legacy, &problems));
  EXPECT_TRUE(problems.empty());
  EXPECT_EQ(doc.ids(), (std::vector<ObjectId>{1, 2}));
  EXPECT_EQ(doc.site(), 0u);  // chosen at its first new id
  Editor editor(doc);
  auto c = editor.execute("curve.create", {{"points", three_points(9)}});
  ASSERT_TRUE(c);
  EXPECT_GE(c->created[0], kFirstSitedId);
  EXPECT_EQ(doc.ids().size(), 3u);
  EXPECT_EQ((*doc.get(c->created[0]))["layer"], 1);
  EXPECT_NE(doc.to_json()["site"], nullptr);
}

TEST(ObjectIds, CopiesEditedAtOnceAndSeparateDocumentsDoNotCollide) {
  const std::string path = temp_path("ids_copies");
  {
    World base;
    ASSERT_TRUE(base.editor.execute("layer.create", {{"name", "body"}}));
    ASSERT_TRUE(save_document(path, base.doc, base.editor.history()));
  }
  // Two walls open copies of the same file and both draw (seeded, so the test is the same every
  // run; in use the draws are random, and two walls share a block with a chance of 1 in 2^21).
  std::set<ObjectId> all;
  std::size_t made = 0;
  for (int wall = 0; wall < 2; ++wall) {
    ecs::Registry reg;
    Document doc(reg);
    doc.seed_ids(100 + wall);
    History history;
    ASSERT_TRUE(load_document(path, doc, history));
    Editor editor(doc, std::move(history));
    for (int k = 0; k < 5; ++k) {
      auto c = editor.execute("curve.create", {{"points", three_points(k)}});
      ASSERT_TRUE(c);
      all.insert(c->created.begin(), c->created.end());
      made += c->created.size();
    }
  }
  // Two new documents: different sites.
  World a, b;
  a.doc.seed_ids(1), b.doc.seed_ids(2);
  ASSERT_TRUE(a.editor.execute("layer.create") && b.editor.execute("layer.create"));
  EXPECT_NE(a.doc.site(), b.doc.site());  // random in use: 1 in 65535 that two share one (the writers differ then)
  all.insert(a.doc.ids()[0]), all.insert(b.doc.ids()[0]);
  EXPECT_EQ(all.size(), made + 2);
  for (const char* suffix : {"", ".bak1"}) std::filesystem::remove(path + suffix);
}

TEST(ObjectIds, TheSameSeedMakesTheSameIdsAndABlockUsedUpOpensAnother) {
  World a, b;
  a.doc.seed_ids(42), b.doc.seed_ids(42);
  auto x = a.editor.execute("layer.create"), y = b.editor.execute("layer.create");
  ASSERT_TRUE(x && y);
  EXPECT_EQ(x->created, y->created);                          // a replay makes the same document
  EXPECT_EQ((*a.doc.get(x->created[0]))["name"], "Layer 1");  // named by count, not by id
  // 65,536 ids to a block; the next comes from another, never one already used.
  std::set<ObjectId> ids;
  for (int k = 0; k < (1 << kIdCounterBits) + 10; ++k) ids.insert(a.doc.allocate_id());
  EXPECT_EQ(ids.size(), std::size_t((1 << kIdCounterBits) + 10));
  std::set<std::uint64_t> blocks;
  for (const ObjectId id : ids) blocks.insert(id_block(id));
  EXPECT_EQ(blocks.size(), 2u);
  EXPECT_EQ(a.doc.to_json()["id_blocks"].size(), 2u);
  EXPECT_LT(*ids.rbegin(), kMaxObjectId);
}

TEST(ObjectIds, ARecoveredJournalsBlockIsNeverDrawnAgain) {
  const std::string journal_path = temp_path("ids_journal") + ".journal";
  ObjectId crashed = 0;
  {
    World w;
    w.doc.seed_ids(9);
    auto journal = Journal::start(journal_path, w.doc, w.editor.history());
    ASSERT_TRUE(journal);
    w.editor.set_observer(&*journal);
    auto c = w.editor.execute("curve.create", {{"points", three_points(0)}});
    ASSERT_TRUE(c);
    crashed = c->created[0];
    w.editor.set_observer(nullptr);
  }  // "killed": never saved
  World w;
  w.doc.seed_ids(9);  // the same draws the crashed session made
  History history;
  ASSERT_TRUE(recover_journal(journal_path, w.doc, history));
  ASSERT_TRUE(w.doc.contains(crashed));
  Editor editor(w.doc, std::move(history));
  auto next = editor.execute("curve.create", {{"points", three_points(4)}});
  ASSERT_TRUE(next);
  EXPECT_NE(id_block(next->created[0]), id_block(crashed));
  std::filesystem::remove(journal_path);
}

// --- merge keys are scoped to the session (history.h, History::record) --------

json move_to(ObjectId curve, double y) { return {{"curve", curve}, {"index", 1}, {"position", {10, y, 0}}}; }

TEST(MergeKeys, ADragIsStillOneNodeAndItsKeyCarriesTheSessionsPrefix) {
  World w;
  auto c = w.editor.execute("curve.create", {{"points", three_points(0)}});
  ASSERT_TRUE(c);
  for (int k = 1; k <= 5; ++k) ASSERT_TRUE(w.editor.execute("curve.move_point", move_to(c->created[0], k), "drag"));
  EXPECT_EQ(w.editor.history().size(), 2u);
  const HistoryNode& drag = w.editor.history().node(w.editor.history().current());
  EXPECT_EQ(drag.merge_key, w.editor.merge_key_prefix() + "drag");
  EXPECT_EQ(drag.params.json()["position"][1], 5);
  World other;
  EXPECT_NE(other.editor.merge_key_prefix(), w.editor.merge_key_prefix());
}

TEST(MergeKeys, AReopenedDocumentsLastStepIsNeverMergedInto) {
  const std::string path = temp_path("merge_reopen");
  ObjectId curve = 0;
  std::string stored_key;
  {
    World w;
    auto c = w.editor.execute("curve.create", {{"points", three_points(0)}});
    ASSERT_TRUE(c);
    curve = c->created[0];
    ASSERT_TRUE(w.editor.execute("curve.move_point", move_to(curve, 7), "drag-1"));
    stored_key = w.editor.history().node(2).merge_key;
    ASSERT_TRUE(save_document(path, w.doc, w.editor.history()));
  }
  ecs::Registry reg;
  Document doc(reg);
  History history;
  ASSERT_TRUE(load_document(path, doc, history));
  EXPECT_EQ(history.merging_into(), 0u);  // loading closes it
  EXPECT_EQ(history.node(2).merge_key, stored_key);
  // Even the exact stored key does not merge into a loaded node...
  Delta none;
  History raw = history;
  raw.record("curve.move_point", move_to(curve, 8), std::move(none), stored_key);
  EXPECT_EQ(raw.size(), 3u);
  // ... and the editor's keys are this session's: the same tool key is a step of its own.
  Editor editor(doc, std::move(history));
  ASSERT_TRUE(editor.execute("curve.move_point", move_to(curve, 9), "drag-1"));
  EXPECT_EQ(editor.history().size(), 3u);
  ASSERT_TRUE(editor.undo());
  EXPECT_EQ((*doc.get(curve))["passage"][1][1], 7);  // the earlier session's drag is untouched
  for (const char* suffix : {"", ".bak1"}) std::filesystem::remove(path + suffix);
}

TEST(MergeKeys, UndoRedoAndCheckoutCloseTheStepForMerging) {
  World w;
  auto c = w.editor.execute("curve.create", {{"points", three_points(0)}});
  ASSERT_TRUE(c);
  const ObjectId curve = c->created[0];
  ASSERT_TRUE(w.editor.execute("curve.move_point", move_to(curve, 6), "drag"));
  ASSERT_EQ(w.editor.history().size(), 2u);
  // Undo, then the same key: a new node (a branch), not the undone one.
  ASSERT_TRUE(w.editor.undo());
  ASSERT_TRUE(w.editor.execute("curve.move_point", move_to(curve, 7), "drag"));
  EXPECT_EQ(w.editor.history().size(), 3u);
  // Undo and redo back onto it: still a new node.
  ASSERT_TRUE(w.editor.undo());
  ASSERT_TRUE(w.editor.redo());
  EXPECT_EQ(w.editor.history().merging_into(), 0u);
  ASSERT_TRUE(w.editor.execute("curve.move_point", move_to(curve, 8), "drag"));
  EXPECT_EQ(w.editor.history().size(), 4u);
  // Checked out: likewise.
  ASSERT_TRUE(w.editor.checkout(w.editor.history().current()));
  ASSERT_TRUE(w.editor.execute("curve.move_point", move_to(curve, 9), "drag"));
  EXPECT_EQ(w.editor.history().size(), 5u);
  // Each step undoes on its own.
  ASSERT_TRUE(w.editor.undo());
  EXPECT_EQ((*w.doc.get(curve))["passage"][1][1], 8);
}

TEST(MergeKeys, ADifferentCommandWithTheSameKeyIsANewNode) {
  World w;
  auto c = w.editor.execute("curve.create", {{"points", three_points(0)}});
  ASSERT_TRUE(c);
  const ObjectId curve = c->created[0];
  ASSERT_TRUE(w.editor.execute("curve.move_point", move_to(curve, 6), "same"));
  ASSERT_TRUE(w.editor.execute("object.set_style", {{"objects", curve}, {"width_mm", 3.0}}, "same"));
  ASSERT_EQ(w.editor.history().size(), 3u);
  const HistoryNode& style = w.editor.history().node(3);
  EXPECT_EQ(style.command, "object.set_style");
  EXPECT_EQ(style.params.json()["width_mm"], 3.0);
  EXPECT_EQ(w.editor.history().node(2).command, "curve.move_point");
  EXPECT_EQ(w.editor.history().node(2).params.json()["position"][1], 6);
  ASSERT_TRUE(w.editor.undo());  // the style only
  EXPECT_EQ((*w.doc.get(curve))["passage"][1][1], 6);
}

// --- mirror twins kept by the command layer (editor.h) ------------------------

constexpr double kPlaneX = -30.0;  // kDefaultMirrorPlane: X = -30

json point_at(const json& obj, std::size_t k) { return obj["passage"][k]; }

TEST(MirrorTwins, ABareEditorKeepsTheTwinMirroredAndUndoesBothInOneStep) {
  World w;
  auto c = w.editor.execute("curve.create", {{"points", {{100, 0, 0}, {110, 50, 10}, {120, 100, 0}}}});
  ASSERT_TRUE(c);
  const ObjectId a = c->created[0];
  auto m = w.editor.execute("object.mirror", {{"object", a}, {"plane", kDefaultMirrorPlane}});
  ASSERT_TRUE(m);
  const ObjectId b = m->created[0];
  EXPECT_EQ((*w.doc.get(a))["mirror_twin"], b);
  EXPECT_FALSE(w.doc.get(a)->contains("mirror_plane"));  // the default plane is not written
  const std::size_t steps = w.editor.history().size();
  const std::uint64_t before = w.doc.hash();
  // A moved point: the twin's point follows, mirrored, in the same step.
  auto moved = w.editor.execute("curve.move_point", {{"curve", a}, {"index", 1}, {"position", {130, 40, 20}}});
  ASSERT_TRUE(moved) << moved.error().message;
  EXPECT_EQ(w.editor.history().size(), steps + 1);
  EXPECT_EQ(point_at(*w.doc.get(b), 1), json({2 * kPlaneX - 130, 40, 20}));
  EXPECT_NE(std::find(moved->changed.begin(), moved->changed.end(), b), moved->changed.end());
  // Transform and restyle the twin: the original follows.
  ASSERT_TRUE(w.editor.execute("object.move", {{"objects", b}, {"offset", {0, 0, 5}}}));
  EXPECT_EQ(point_at(*w.doc.get(a), 1), json({130, 40, 25}));
  ASSERT_TRUE(w.editor.execute("object.set_style", {{"objects", a}, {"colour", {1, 0, 0, 1}}}));
  EXPECT_EQ((*w.doc.get(b))["style"]["colour"], json({1.0, 0.0, 0.0, 1.0}));
  // One undo each, both objects at once.
  ASSERT_TRUE(w.editor.undo());
  ASSERT_TRUE(w.editor.undo());
  EXPECT_EQ(point_at(*w.doc.get(a), 1), json({130, 40, 20}));
  EXPECT_EQ(point_at(*w.doc.get(b), 1), json({2 * kPlaneX - 130, 40, 20}));
  ASSERT_TRUE(w.editor.undo());
  EXPECT_EQ(w.doc.hash(), before);
  // Unlinked, the twin no longer follows.
  ASSERT_TRUE(w.editor.execute("object.unlink_mirror", {{"objects", a}}));
  ASSERT_TRUE(w.editor.execute("curve.move_point", {{"curve", a}, {"index", 1}, {"position", {0, 0, 0}}}));
  EXPECT_EQ(point_at(*w.doc.get(b), 1), json({2 * kPlaneX - 110, 50, 10}));
}

TEST(MirrorTwins, ErasingOneErasesBothAndUndoBringsBothBack) {
  World w;
  auto c = w.editor.execute("curve.create", {{"points", three_points(0)}}, "", 0.0, json(kDefaultMirrorPlane));
  ASSERT_TRUE(c);
  ASSERT_EQ(c->created.size(), 2u);  // mirror drawing: the curve and its twin, one step
  EXPECT_EQ(w.editor.history().size(), 1u);
  EXPECT_EQ(w.editor.history().node(1).command, "curve.create");
  const ObjectId a = c->created[0], b = c->created[1];
  EXPECT_EQ((*w.doc.get(b))["mirror_twin"], a);
  ASSERT_TRUE(w.editor.execute("object.delete", {{"objects", b}}));
  EXPECT_FALSE(w.doc.contains(a));
  EXPECT_FALSE(w.doc.contains(b));
  ASSERT_TRUE(w.editor.undo());
  EXPECT_EQ((*w.doc.get(a))["mirror_twin"], b);
  EXPECT_EQ((*w.doc.get(b))["mirror_twin"], a);
}

TEST(MirrorTwins, ThePiecesOfARubbedOutLinkedStrokeAreLinkedTwins) {
  World w;
  json samples = json::array();
  for (int k = 0; k <= 40; ++k) samples.push_back({k / 120.0, 50.0, -100.0 + 5.0 * k, 0.0});
  auto s = w.editor.execute("stroke.draw", {{"samples", samples}}, "", 0.0, json(kDefaultMirrorPlane));
  ASSERT_TRUE(s);
  ASSERT_TRUE(w.editor.execute("stroke.erase_part", {{"stroke", s->created[0]}, {"from", 18}, {"to", 22}}));
  std::size_t strokes = 0, linked = 0;
  for (const ObjectId id : w.doc.ids()) {
    const json o = *w.doc.get(id);
    if (o["kind"] != "stroke") continue;
    ++strokes;
    if (o.contains("mirror_twin") && w.doc.contains(o["mirror_twin"].get<ObjectId>())) ++linked;
  }
  EXPECT_EQ(strokes, 4u);  // two pieces on each side
  EXPECT_EQ(linked, 4u);
  ASSERT_TRUE(w.editor.undo());
  EXPECT_EQ(w.doc.size(), 3u);  // the layer, the stroke and its twin
}

TEST(MirrorTwins, ALinkKeepsItsOwnPlaneAndOldLinksTheCentrePlane) {
  World w;
  auto c = w.editor.execute("curve.create", {{"points", three_points(0)}}, "", 0.0, json({0, 2, 0, 40}));  // Y = 20
  ASSERT_TRUE(c);
  const ObjectId a = c->created[0], b = c->created[1];
  EXPECT_EQ((*w.doc.get(a))["mirror_plane"], json({0.0, 1.0, 0.0, 20.0}));
  ASSERT_TRUE(w.editor.execute("curve.move_point", {{"curve", a}, {"index", 0}, {"position", {1, 2, 3}}}));
  EXPECT_EQ(point_at(*w.doc.get(b), 0), json({1, 38, 3}));
  // A link written before links kept their plane: the car's centre plane.
  json old_a = *w.doc.get(a), old_b = *w.doc.get(b);
  old_a.erase("mirror_plane"), old_b.erase("mirror_plane");
  ASSERT_TRUE(w.doc.put(old_a) && w.doc.put(old_b));
  ASSERT_TRUE(w.editor.execute("curve.move_point", {{"curve", a}, {"index", 0}, {"position", {4, 2, 3}}}));
  EXPECT_EQ(point_at(*w.doc.get(b), 0), json({2 * kPlaneX - 4, 2, 3}));
}

// --- compound edits and all-or-nothing undo ---------------------------------

TEST(Compound, SeveralCommandsAreOneUndoStepAllOrNothing) {
  World w;
  const json steps = {{{"command", "layer.create"}, {"params", {{"name", "package"}}}},
                      {{"command", "guide.create"}, {"params", {{"shape", "line"}, {"points", {{0, 0, 0}, {100, 0, 0}}}}}},
                      {{"command", "guide.create"}, {"params", {{"points", {{0, 0, 0}, {0, 100, 0}, {0, 100, 50}}}}}},
                      {{"command", "mirror.toggle"}, {"params", {{"on", true}}}}};
  auto done = w.editor.execute("compound", {{"name", "package guides"}, {"steps", steps}});
  ASSERT_TRUE(done) << done.error().message;
  EXPECT_EQ(done->created.size(), 3u) << "what every step made";
  EXPECT_EQ(w.doc.size(), 3u);
  EXPECT_TRUE(w.doc.settings().mirror);
  EXPECT_EQ(w.editor.history().size(), 1u) << "one undo step";
  EXPECT_EQ(w.editor.history().node(1).command, "compound");
  const std::uint64_t after = w.doc.hash();
  ASSERT_TRUE(w.editor.undo());
  EXPECT_EQ(w.doc.size(), 0u);
  EXPECT_FALSE(w.doc.settings().mirror);
  ASSERT_TRUE(w.editor.redo());
  EXPECT_EQ(w.doc.hash(), after);

  // A refused step refuses the whole compound, naming the step; nothing changes.
  json bad = steps;
  bad[2]["params"]["points"][1] = {0, std::numeric_limits<double>::infinity(), 0};
  auto refused = w.editor.execute("compound", {{"name", "broken"}, {"steps", bad}});
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("steps[2] (guide.create): points[1] must have finite coordinates"),
            std::string::npos)
      << refused.error().message;
  EXPECT_EQ(w.doc.hash(), after);
  EXPECT_EQ(w.editor.history().size(), 1u);
  for (const auto& [steps_json, expected] : std::vector<std::pair<json, std::string>>{
           {json::array(), "steps must be a non-empty list"},
           {json::array({{{"command", "no.such"}}}), "steps[0]: unknown command 'no.such'"},
           {json::array({{{"command", "mirror.toggle"}, {"parms", json::object()}}}), "steps[0] has 'parms'"},
           {json::array({{{"command", "layer.create"}, {"params", {{"nmae", "x"}}}}}),
            "steps[0] (layer.create): unknown parameter 'nmae'"}}) {
    auto r = w.editor.execute("compound", {{"name", "x"}, {"steps", steps_json}});
    ASSERT_FALSE(r) << steps_json.dump();
    EXPECT_NE(r.error().message.find(expected), std::string::npos) << r.error().message;
  }
  EXPECT_EQ(w.doc.hash(), after);
  // Compounds nest, to a limit.
  json nested = {{"name", "n0"}, {"steps", {{{"command", "mirror.toggle"}, {"params", {{"on", false}}}}}}};
  for (int k = 1; k <= 3; ++k) nested = {{"name", "n" + std::to_string(k)}, {"steps", {{{"command", "compound"}, {"params", nested}}}}};
  EXPECT_TRUE(w.editor.execute("compound", nested));
  EXPECT_FALSE(w.doc.settings().mirror);
  nested = {{"name", "n4"}, {"steps", {{{"command", "compound"}, {"params", nested}}}}};
  auto deep = w.editor.execute("compound", nested);
  ASSERT_FALSE(deep);
  EXPECT_NE(deep.error().message.find("nest at most 4 deep"), std::string::npos) << deep.error().message;
}

// Mirror drawing gives every object a compound makes a linked twin, in its one step.
TEST(Compound, MirrorTwinsOfWhatItMakesAreInTheSameStep) {
  World w;
  const json steps = {{{"command", "curve.create"}, {"params", {{"points", {{10, 0, 0}, {20, 5, 0}, {30, 0, 3}}}}}},
                      {{"command", "curve.create"}, {"params", {{"points", {{10, 0, 9}, {20, 5, 9}}}}}}};
  auto done = w.editor.execute("compound", {{"name", "two curves"}, {"steps", steps}}, {}, 0.0,
                               json::array({1.0, 0.0, 0.0, 0.0}));
  ASSERT_TRUE(done) << done.error().message;
  EXPECT_EQ(done->created.size(), 4u) << "two curves and their twins";
  EXPECT_EQ(w.editor.history().size(), 1u);
  ASSERT_TRUE(w.editor.undo());
  EXPECT_EQ(w.doc.size(), 0u);
}

// Undo, redo and checkout are all or nothing: a state that cannot be put
// (damaged in the file) leaves the document exactly where it was.
TEST(Compound, UndoRedoAndCheckoutCannotFailHalfway) {
  World w;
  auto a = w.editor.execute("curve.create", {{"points", {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}}}});
  auto b = w.editor.execute("curve.create", {{"points", {{0, 0, 9}, {10, 5, 9}, {20, 0, 9}}}});
  ASSERT_TRUE(a && b);
  auto both = w.editor.execute("object.move", {{"objects", {a->created[0], b->created[0]}}, {"offset", {0, 0, 5}}});
  ASSERT_TRUE(both);
  const std::uint64_t moved = w.doc.hash();
  // Damage the move's second before-state, as a hand-edited file might.
  History history = w.editor.history();
  std::vector<HistoryNode> nodes;
  for (NodeId n = 1; n <= history.size(); ++n) nodes.push_back(history.node(n));
  ASSERT_EQ(nodes[2].delta.objects.size(), 2u);
  json damaged = nodes[2].delta.objects[0].before.json();
  damaged["passage"] = "not points";
  nodes[2].delta.objects[0].before = ObjectState(damaged);
  auto broken = History::from_nodes(nodes, 3);
  ASSERT_TRUE(broken) << broken.error().message;
  History h = std::move(*broken);
  auto undo = h.undo(w.doc);
  ASSERT_FALSE(undo);
  EXPECT_NE(undo.error().message.find("nothing was changed"), std::string::npos) << undo.error().message;
  EXPECT_EQ(w.doc.hash(), moved) << "the object undone before the damaged one is put back";
  EXPECT_EQ(h.current(), 3u);
  auto checkout = h.checkout(w.doc, 1);
  ASSERT_FALSE(checkout);
  EXPECT_NE(checkout.error().message.find("back at step 3"), std::string::npos) << checkout.error().message;
  EXPECT_EQ(w.doc.hash(), moved);
  EXPECT_EQ(h.current(), 3u);
}

}  // namespace
}  // namespace spatial::document
