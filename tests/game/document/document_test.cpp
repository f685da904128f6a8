#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <random>

#include "game/document/document_file.h"
#include "game/document/editor.h"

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

}  // namespace
}  // namespace spatial::document
