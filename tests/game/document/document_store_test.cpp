// The .ssk database (game/document/store): values stored exactly, every
// command durable as it returns, drags costing only their own rows, undo /
// redo / checkout / names kept, damaged and foreign files named.
#include "game/document/store/document_store.h"

#include <gtest/gtest.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include "game/document/document_file.h"
#include "game/document/document_open.h"
#include "game/document/store/value_codec.h"

namespace spatial::document::store {
namespace {

using nlohmann::json;

std::string temp(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()) + ".ssk");
  for (const char* suffix : {"", "-wal", "-shm", ".bak1", ".tmp"}) std::filesystem::remove(p.string() + suffix);
  return p.string();
}

json random_value(std::mt19937& rng, int depth) {
  std::uniform_int_distribution<int> kind(0, depth > 2 ? 4 : 8);
  std::uniform_real_distribution<double> real(-1e4, 1e4);
  switch (kind(rng)) {
    case 0: return real(rng);
    case 1: return static_cast<int>(rng() % 1000) - 500;
    case 2: return std::string(rng() % 5, 'a' + static_cast<char>(rng() % 26));
    case 3: return rng() % 2 == 0;
    case 4: return nullptr;
    case 5: {  // floats only: packed
      json a = json::array();
      for (int k = int(rng() % 6); k > 0; --k) a.push_back(real(rng));
      return a;
    }
    case 6: {  // rows of floats: packed when all the same length
      json a = json::array();
      const int cols = 1 + int(rng() % 8);
      for (int r = int(rng() % 5); r > 0; --r) {
        json row = json::array();
        for (int c = 0; c < cols - (rng() % 7 == 0 ? 1 : 0); ++c) row.push_back(real(rng));
        a.push_back(row);
      }
      return a;
    }
    case 7: {
      json a = json::array();
      for (int k = int(rng() % 4); k > 0; --k) a.push_back(random_value(rng, depth + 1));
      return a;
    }
    default: {
      json o = json::object();
      for (int k = int(rng() % 4); k > 0; --k) o["f" + std::to_string(rng() % 10)] = random_value(rng, depth + 1);
      return o;
    }
  }
}

TEST(ValueCodec, EveryValueComesBackExactlyAndDumpsTheSame) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 2000; ++trial) {
    const json v = random_value(rng, 0);
    const auto bytes = encode_value(v);
    auto back = decode_value(bytes, "value");
    ASSERT_TRUE(back) << back.error().message;
    EXPECT_EQ(*back, v);
    EXPECT_EQ(back->dump(), v.dump());
  }
  // Whole numbers stored as floats stay floats ("1.0"), integers stay integers ("1").
  const json mixed = {{"a", {1.0, 2.0}}, {"b", {1, 2}}, {"c", {1.0, 2}}, {"d", json::array({json::array({0.5})})}};
  EXPECT_EQ(decode_value(encode_value(mixed), "v")->dump(), mixed.dump());
}

TEST(ValueCodec, PenSamplesAreStoredAsDoubles) {
  json samples = json::array();
  for (int k = 0; k < 200; ++k)
    samples.push_back({k / 120.0, 0.1 * k + 0.01, std::sin(0.1 * k), 3.3, 0.9, 0.1, 0.3, std::cos(k * 1.0)});
  const auto bytes = encode_value(samples);
  EXPECT_LE(bytes.size(), 200u * 8u * 8u + 16u);  // 8 bytes a number, a few of header
  EXPECT_EQ(*decode_value(bytes, "samples"), samples);
}

TEST(ValueCodec, DamagedBytesAreAnErrorNeverACrash) {
  const auto good = encode_value(json{{"samples", {{0.5, 1.5, 2.5}, {3.5, 4.5, 5.5}}}, {"name", "x"}});
  std::mt19937 rng(3);
  for (int trial = 0; trial < 3000; ++trial) {
    auto bad = good;
    const int edits = 1 + int(rng() % 3);
    for (int e = 0; e < edits; ++e) bad[rng() % bad.size()] = static_cast<std::uint8_t>(rng());
    if (rng() % 4 == 0) bad.resize(rng() % bad.size());
    (void)decode_value(bad, "value");  // either result; no crash, no exception
  }
  EXPECT_FALSE(decode_value(std::vector<std::uint8_t>{0xff, 0x00}, "value 3"));
  auto e = decode_value(std::vector<std::uint8_t>{}, "value 3");
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("value 3"), std::string::npos);
}

struct Session {
  ecs::Registry reg;
  Document doc{reg};
  Editor editor{doc};
  std::vector<ObjectId> exec(const char* id, json p, std::string key = {}, double time_s = 0.0) {
    auto r = editor.execute(id, p, key, time_s);
    EXPECT_TRUE(r) << id << ": " << (r ? "" : r.error().message);
    return r ? r->created : std::vector<ObjectId>{};
  }
};

json stroke_samples(int n, double z) {
  json s = json::array();
  for (int k = 0; k < n; ++k)
    s.push_back({k / 120.0, 3.0 * k, 40.0 * std::sin(0.05 * k), z, 1.0, 0.0, 0.0, 0.0});
  return s;
}

// A designer's short session: strokes, a curve and its drag, undo and a branch, names, mirror.
void work(Session& s) {
  s.exec("layer.create", {{"name", "body"}});
  s.exec("stroke.draw", {{"samples", stroke_samples(120, 0.0)}});
  s.exec("stroke.draw", {{"samples", stroke_samples(80, 30.0)}, {"colour", {0.8, 0.1, 0.1, 1.0}}});
  const auto c = s.exec("curve.create", {{"points", {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}, {30, 2, 1}}}});
  for (int k = 1; k <= 20; ++k)
    s.exec("curve.move_point", {{"curve", c[0]}, {"index", 1}, {"position", {10, 5 + 0.5 * k, 0}}}, "drag-1");
  s.exec("curve.create", {{"points", {{0, 0, 10}, {5, 5, 10}}}});
  ASSERT_TRUE(s.editor.undo());
  s.exec("mirror.toggle", json::object());  // a branch
  ASSERT_TRUE(s.editor.name(s.editor.history().current(), "version B"));
  ASSERT_TRUE(s.editor.undo());
  ASSERT_TRUE(s.editor.redo());
  s.exec("object.move", {{"objects", c[0]}, {"offset", {0, 0, 7}}});
}

void expect_same(const Session& a, const Document& doc, const History& history) {
  EXPECT_EQ(doc.hash(), a.doc.hash());
  EXPECT_EQ(doc.next_id(), a.doc.next_id());
  EXPECT_EQ(doc.header_json(), a.doc.header_json()) << "the ids' site and blocks, the settings";
  EXPECT_EQ(history.to_json(), a.editor.history().to_json());
}

TEST(DocumentStore, EveryCommandIsInTheFileWhenItReturns) {
  const std::string path = temp("store_live");
  Session s;
  auto store = DocumentStore::create(path, s.doc, s.editor.history());
  ASSERT_TRUE(store) << store.error().message;
  s.editor.set_observer(store->get());
  work(s);
  EXPECT_EQ((*store)->error(), "");
  // Another reader, while the first is still open (as after a kill -9: nothing was closed).
  ecs::Registry reg;
  Document doc(reg);
  History history;
  StoreLoad load;
  auto again = DocumentStore::open(path, doc, history, &load);
  ASSERT_TRUE(again) << again.error().message;
  EXPECT_TRUE(load.problems.empty()) << load.problems[0];
  expect_same(s, doc, history);
  // Undo works on what came back, and reaches the empty document.
  while (history.can_undo()) ASSERT_TRUE(history.undo(doc));
  EXPECT_EQ(doc.size(), 0u);
}

TEST(DocumentStore, ADragIsOneNodeAndLeavesNoGarbage) {
  const std::string path = temp("store_drag");
  Session s;
  auto store = DocumentStore::create(path, s.doc, s.editor.history());
  ASSERT_TRUE(store);
  s.editor.set_observer(store->get());
  const auto c = s.exec("curve.create", {{"points", {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}}}});
  s.exec("curve.move_point", {{"curve", c[0]}, {"index", 1}, {"position", {10, 6, 0}}}, "drag", 1.0);
  const auto one = (*store)->stats();
  ASSERT_TRUE(one);
  // 50 frames at 60 Hz: written every kDragWriteIntervalS, each write dropping the one before.
  for (int k = 0; k < 50; ++k)
    s.exec("curve.move_point", {{"curve", c[0]}, {"index", 1}, {"position", {10, 6 + k, 0}}}, "drag", 1.0 + k / 60.0);
  (*store)->flush();
  const auto many = (*store)->stats();
  ASSERT_TRUE(many);
  EXPECT_EQ(many->nodes, 2);
  EXPECT_EQ(many->states, one->states);  // the frames in between were dropped
  EXPECT_EQ(many->values, one->values);
}

// Whether the file (read by another connection, as after a kill -9) holds the
// curve's passage point 1 at y.
bool file_has_point_at(const std::string& path, ObjectId curve, double y) {
  ecs::Registry reg;
  Document doc(reg);
  History history;
  auto r = DocumentStore::open(path, doc, history);
  EXPECT_TRUE(r) << r.error().message;
  return r && doc.contains(curve) && (*doc.get(curve))["passage"][1][1].get<double>() == y;
}

// A drag's frames after the first are written at most every
// kDragWriteIntervalS of the frames' time; the one waiting is written by the
// next write of any kind, or by tick() once the interval has passed.
TEST(DocumentStore, ADragsFramesAreWrittenAtMostEveryInterval) {
  const std::string path = temp("store_drag_interval");
  Session s;
  auto store = DocumentStore::create(path, s.doc, s.editor.history());
  ASSERT_TRUE(store);
  DocumentStore& st = **store;
  s.editor.set_observer(&st);
  const ObjectId c = s.exec("curve.create", {{"points", {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}}}})[0];
  auto frame = [&](int k) {  // 60 Hz from t = 10 s; the point at y = 100 + k
    s.exec("curve.move_point", {{"curve", c}, {"index", 1}, {"position", {10, 100.0 + k, 0}}}, "drag", 10.0 + k / 60.0);
  };
  frame(0);  // the first frame: a new node, written at once
  EXPECT_FALSE(st.pending());
  EXPECT_TRUE(file_has_point_at(path, c, 100.0));
  frame(1);  // 17 ms later: waits
  EXPECT_TRUE(st.pending());
  EXPECT_TRUE(file_has_point_at(path, c, 100.0));
  st.tick(10.0 + 5 / 60.0);  // 83 ms after the last write: still waits
  EXPECT_TRUE(st.pending());
  st.tick(10.001 + kDragWriteIntervalS);  // the pen has stopped: written
  EXPECT_FALSE(st.pending());
  EXPECT_TRUE(file_has_point_at(path, c, 101.0));
  int writes = 0;  // frames 2..60 (a second): one written every 12 frames (0.2 s at 60 Hz), the rest wait
  for (int k = 2; k <= 60; ++k) {
    frame(k);
    if (!st.pending()) ++writes;
  }
  EXPECT_GE(writes, 4);
  EXPECT_LE(writes, 6);
  // The next command writes the waiting frame first, then itself.
  s.exec("object.set_style", {{"objects", c}, {"colour", {0.2, 0.6, 0.2, 1.0}}});
  EXPECT_FALSE(st.pending());
  EXPECT_TRUE(file_has_point_at(path, c, 160.0));
  ecs::Registry reg;
  Document doc(reg);
  History history;
  ASSERT_TRUE(DocumentStore::open(path, doc, history));
  expect_same(s, doc, history);
  // So do undo and the store's end.
  frame(61);
  frame(62);  // (a new drag node, then one waiting frame)
  ASSERT_TRUE(st.pending());
  store->reset();
  EXPECT_TRUE(file_has_point_at(path, c, 162.0));
}

// Commits do not wait for the disk: the store's syncer thread syncs the log
// after them (wait_durable() waits for it) and runs the checkpoints, so the
// log's pages reach the database file while the document is open.
TEST(DocumentStore, TheSyncerPutsEveryCommitOnTheDiskAndCheckpointsTheLog) {
  const std::string path = temp("store_syncer");
  Session s;
  auto store = DocumentStore::create(path, s.doc, s.editor.history());
  ASSERT_TRUE(store);
  DocumentStore& st = **store;
  s.editor.set_observer(&st);
  ASSERT_TRUE(st.wait_durable());
  const std::uintmax_t empty_size = std::filesystem::file_size(path);
  constexpr int kStrokes = 100;  // 1,000 samples each: over 1,000 pages of log
  for (int k = 0; k < kStrokes; ++k) s.exec("stroke.draw", {{"samples", stroke_samples(1000, 5.0 * k)}});
  ASSERT_TRUE(st.wait_durable()) << st.error();
  const WalSyncer::Stats d = st.durability();
  EXPECT_GE(d.commits, std::uint64_t{kStrokes});
  EXPECT_GE(d.syncs, std::uint64_t{1});
  EXPECT_LE(d.syncs, d.commits);
  EXPECT_GE(d.checkpoints, std::uint64_t{1});
  // Checkpointed into the database file itself, with the document still open.
  EXPECT_GT(std::filesystem::file_size(path), empty_size + 1'000'000u);
  EXPECT_TRUE(st.error().empty()) << st.error();
  // And what another reader sees is the document.
  ecs::Registry reg;
  Document doc(reg);
  History history;
  ASSERT_TRUE(DocumentStore::open(path, doc, history));
  expect_same(s, doc, history);
}

TEST(DocumentStore, EqualFieldsAreStoredOnce) {
  const std::string path = temp("store_shared");
  Session s;
  auto store = DocumentStore::create(path, s.doc, s.editor.history());
  ASSERT_TRUE(store);
  s.editor.set_observer(store->get());
  const auto id = s.exec("stroke.draw", {{"samples", stroke_samples(200, 0.0)}});
  const auto before = (*store)->stats();
  // A recolour changes one field: the samples and the curve are shared with the first state.
  s.exec("object.set_style", {{"objects", id}, {"colour", {0.2, 0.6, 0.2, 1.0}}});
  const auto after = (*store)->stats();
  ASSERT_TRUE(before) << before.error().message;
  ASSERT_TRUE(after) << after.error().message;
  EXPECT_EQ(after->states, before->states + 1);
  EXPECT_LT(after->value_bytes - before->value_bytes, 200) << "a recolour stored the samples again";
  EXPECT_GT(before->value_bytes, 200 * 8 * 8) << "the stroke's samples are stored";
  ecs::Registry reg;
  Document doc(reg);
  History history;
  ASSERT_TRUE(DocumentStore::open(path, doc, history));
  expect_same(s, doc, history);
}

TEST(DocumentStore, AJsonDocumentMigratesWithItsHistory) {
  const std::string json_path = temp("store_json_source");
  Session s;
  work(s);
  ASSERT_TRUE(save_document(json_path, s.doc, s.editor.history(), {}, {{"workbench", {{"tool", "line"}}}}));
  ecs::Registry reg;
  Document doc(reg);
  History history;
  auto report = load_document(json_path, doc, history);
  ASSERT_TRUE(report);
  const std::string path = temp("store_migrated");
  ASSERT_TRUE(DocumentStore::create(path, doc, history, report->unknown_fields));
  ecs::Registry reg2;
  Document doc2(reg2);
  History history2;
  StoreLoad load;
  ASSERT_TRUE(DocumentStore::open(path, doc2, history2, &load));
  EXPECT_EQ(doc.hash(), s.doc.hash()) << "the JSON round trip";
  expect_same(s, doc2, history2);
  EXPECT_EQ(load.unknown_fields["workbench"]["tool"], "line");
  std::filesystem::remove(json_path);
}

TEST(DocumentStore, ABackupIsACompleteDocument) {
  const std::string path = temp("store_backup");
  Session s;
  auto store = DocumentStore::create(path, s.doc, s.editor.history());
  ASSERT_TRUE(store);
  s.editor.set_observer(store->get());
  work(s);
  ASSERT_TRUE((*store)->backup(path + ".bak1"));
  ecs::Registry reg;
  Document doc(reg);
  History history;
  ASSERT_TRUE(DocumentStore::open(path + ".bak1", doc, history));
  expect_same(s, doc, history);
}

TEST(DocumentStore, ItsSchemaIsReadable) {
  const std::string path = temp("store_schema");
  Session s;
  ASSERT_TRUE(DocumentStore::create(path, s.doc, s.editor.history()));
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  std::vector<std::string> tables;
  sqlite3_exec(
      db, "SELECT name FROM sqlite_master WHERE type = 'table' ORDER BY name",
      [](void* out, int, char** v, char**) {
        static_cast<std::vector<std::string>*>(out)->push_back(v[0]);
        return 0;
      },
      &tables, nullptr);
  sqlite3_close(db);
  EXPECT_EQ(tables, (std::vector<std::string>{"changes", "damaged", "meta", "node_params", "nodes", "objects",
                                              "state_fields", "states", "vals"}));
}

TEST(DocumentStore, ForeignNewerAndDamagedFilesAreNamed) {
  ecs::Registry reg;
  Document doc(reg);
  History history;
  const std::string text = temp("store_text");
  std::ofstream(text) << "{\"format\":\"spatial-sketch-document\"}";
  auto e = DocumentStore::open(text, doc, history);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("not a document database"), std::string::npos);

  const std::string other = temp("store_other");
  sqlite3* db = nullptr;
  sqlite3_open(other.c_str(), &db);
  sqlite3_exec(db, "CREATE TABLE t(x)", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  e = DocumentStore::open(other, doc, history);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("not a Spatial Sketch document"), std::string::npos) << e.error().message;

  const std::string newer = temp("store_newer");
  Session s;
  ASSERT_TRUE(DocumentStore::create(newer, s.doc, s.editor.history()));
  sqlite3_open(newer.c_str(), &db);
  sqlite3_exec(db, "PRAGMA user_version = 9", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  e = DocumentStore::open(newer, doc, history);
  ASSERT_FALSE(e);
  EXPECT_NE(e.error().message.find("newer"), std::string::npos) << e.error().message;
}

// Cut at many lengths and with bytes overwritten: a clear error (naming the
// backup), or a document with its problems listed; never a crash.
TEST(DocumentStore, TruncatedOrCorruptedFilesGiveAnErrorThatOffersTheBackup) {
  const std::string path = temp("store_whole");
  {
    Session s;
    auto store = DocumentStore::create(path, s.doc, s.editor.history());
    ASSERT_TRUE(store);
    s.editor.set_observer(store->get());
    work(s);
    ASSERT_TRUE((*store)->backup(path + ".bak1"));
  }  // closed: the log is checkpointed into the file
  ASSERT_FALSE(std::filesystem::exists(path + "-wal"));
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  const std::string bad = temp("store_bad");
  std::filesystem::copy_file(path + ".bak1", bad + ".bak1");
  std::mt19937 rng(11);
  int errors = 0, named_backup = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::string b = bytes;
    if (trial % 2 == 0) {
      b.resize(100 + rng() % (bytes.size() - 100));
    } else {
      for (int k = 0; k < 20; ++k) b[100 + rng() % (b.size() - 100)] = static_cast<char>(rng());
    }
    std::filesystem::remove(bad);
    std::filesystem::remove(bad + "-wal");
    std::filesystem::remove(bad + "-shm");
    std::ofstream(bad, std::ios::binary) << b;
    ecs::Registry reg;
    Document doc(reg);
    History history;
    auto r = DocumentStore::open(bad, doc, history);
    if (!r) {
      ++errors;
      if (r.error().message.find(bad + ".bak1") != std::string::npos) ++named_backup;
    }
  }
  EXPECT_GT(errors, 20);
  EXPECT_EQ(named_backup, errors) << "every damaged file is reported with the backup to open";
}

// One step of a scripted session (the same for the same k on a document
// seeded alike): strokes, curves, a drag of several merged frames, undo,
// redo, restyles. Returns false when the step was refused (it is then no step).
bool scripted_step(Session& s, int k) {
  const auto& doc = s.doc;
  auto last_curve = [&] {
    ObjectId c = 0;
    for (ObjectId id : doc.ids())
      if (doc.get(id)->value("kind", "") == "curve") c = id;
    return c;
  };
  switch (k % 9) {
    case 0: return bool(s.editor.execute("stroke.draw", {{"samples", stroke_samples(40 + k % 7, double(k))}}));
    case 1:
      return bool(s.editor.execute("curve.create", {{"points", {{0, 0, double(k)}, {10, 5, 0}, {20, 0, 3}}}}));
    case 2:
    case 3:
    case 4: {  // a drag: frames with one merge key
      const ObjectId c = last_curve();
      return c != 0 && bool(s.editor.execute("curve.move_point",
                                             {{"curve", c}, {"index", 1}, {"position", {10, 5 + k, 0}}},
                                             "drag-" + std::to_string(k / 9)));
    }
    case 5: return bool(s.editor.undo());
    case 6: return bool(s.editor.redo());
    case 7: {
      const ObjectId c = last_curve();
      return c != 0 && bool(s.editor.execute("object.set_style", {{"objects", c}, {"colour", {0.1 * (k % 10), 0.5, 0.2, 1.0}}}));
    }
    default: return bool(s.editor.undo());  // and the next stroke starts a branch
  }
}

// kill -9 at 100 moments of a scripted session: the reopened file is always
// the document as it was after the last step that had returned, or after the
// one it was in (committed, not yet reported), or, in a drag, after an
// earlier frame of that drag (document_store.h), never anything else; undo
// all reaches the empty document.
TEST(DocumentStore, AKilledSessionKeepsEveryCommittedCommand) {
  constexpr int kSteps = 120;
  constexpr std::uint64_t kSeed = 4242;
  // The hashes after each step, computed in this process.
  std::vector<std::uint64_t> hashes;
  {
    Session s;
    s.doc.seed_ids(kSeed);
    hashes.push_back(s.doc.hash());
    for (int k = 0; k < kSteps; ++k) {
      scripted_step(s, k);
      hashes.push_back(s.doc.hash());
    }
  }
  std::mt19937 rng(99);
  for (int trial = 0; trial < 100; ++trial) {
    const std::string path = temp("store_kill");
    int pipefd[2];
    ASSERT_EQ(::pipe(pipefd), 0);
    const pid_t child = ::fork();
    if (child == 0) {
      ::close(pipefd[0]);
      Session s;
      s.doc.seed_ids(kSeed);
      auto store = DocumentStore::create(path, s.doc, s.editor.history());
      if (!store) ::_exit(3);
      s.editor.set_observer(store->get());
      for (std::int32_t k = 0; k < kSteps; ++k) {
        scripted_step(s, k);
        if (::write(pipefd[1], &k, sizeof k) != sizeof k) ::_exit(4);
      }
      ::pause();
    }
    ::close(pipefd[1]);
    // Kill it after a random number of steps, at a random moment inside the next one.
    const int wait_for = 1 + int(rng() % (kSteps - 2));
    std::int32_t got = -1;
    for (int k = 0; k < wait_for && ::read(pipefd[0], &got, sizeof got) == sizeof got; ++k) {
    }
    ::usleep(rng() % 1500);
    ::kill(child, SIGKILL);
    ::waitpid(child, nullptr, 0);
    std::int32_t more = 0;  // reports written before it died
    while (::read(pipefd[0], &more, sizeof more) == sizeof more) got = more;
    ::close(pipefd[0]);
    ecs::Registry reg;
    Document doc(reg);
    History history;
    auto r = DocumentStore::open(path, doc, history);
    ASSERT_TRUE(r) << "trial " << trial << ": " << r.error().message;
    const std::size_t done = static_cast<std::size_t>(got + 1);  // steps that had returned
    // A drag's later frames (steps 3 and 4 of 9) are written when the next step
    // comes (the scripted frames have no time between them): after one, the
    // file may still show the drag's first frame.
    std::size_t first = done;
    while (first > 0 && ((first - 1) % 9 == 3 || (first - 1) % 9 == 4)) --first;
    const std::uint64_t h = doc.hash();
    bool prefix = false;
    for (std::size_t m = first; m <= std::min(done + 1, hashes.size() - 1); ++m) prefix = prefix || h == hashes[m];
    EXPECT_TRUE(prefix) << "trial " << trial << ": the file is not the document after step " << done << " or "
                        << done + 1 << " (or an earlier frame of the drag it was in)";
    while (history.can_undo()) ASSERT_TRUE(history.undo(doc));
    EXPECT_EQ(doc.size(), 0u);
  }
}

// Documents of version 1 written by earlier versions (tests/game/document/data/v1:
// a session with its history and two alternatives, a small one, one from a
// "newer" version with fields this one does not know): each opens to edit as a
// database, the original kept byte for byte, with the same document, history
// and other fields.
TEST(DocumentStore, VersionOneDocumentsMigrateAndKeepTheOriginal) {
  for (const char* name : {"session", "small", "newer"}) {
    SCOPED_TRACE(name);
    const std::string source = std::string(SPATIAL_DOCUMENT_TEST_DATA) + "/v1/" + name + ".ssk";
    const std::string path = temp(std::string("store_v1_") + name);
    for (const char* suffix : {".v1.json", ".tmp"}) std::filesystem::remove(path + suffix);
    std::filesystem::copy_file(source, path);
    ecs::Registry reg;
    Document doc(reg);
    History history;
    auto report = load_document(path, doc, history);
    ASSERT_TRUE(report) << report.error().message;
    EXPECT_FALSE(report->database);
    const std::uint64_t hash = doc.hash();
    const json history_before = history.to_json();
    auto migrated = migrate_to_database(path, doc, history, report->unknown_fields);
    ASSERT_TRUE(migrated) << migrated.error().message;
    EXPECT_EQ(migrated->original_kept, path + ".v1.json");
    std::ifstream a(source, std::ios::binary), b(path + ".v1.json", std::ios::binary);
    EXPECT_EQ(std::string(std::istreambuf_iterator<char>(a), {}), std::string(std::istreambuf_iterator<char>(b), {}));
    EXPECT_TRUE(is_store_file(path));
    migrated->store.reset();
    ecs::Registry reg2;
    Document doc2(reg2);
    History history2;
    auto again = load_document(path, doc2, history2);
    ASSERT_TRUE(again) << again.error().message;
    EXPECT_TRUE(again->database);
    EXPECT_EQ(doc2.hash(), hash);
    EXPECT_EQ(history2.to_json(), history_before);
    EXPECT_EQ(again->unknown_fields, report->unknown_fields);
    std::filesystem::remove(path + ".v1.json");
  }
}

// A full disk: the commands go on in memory, the error is there to show, the
// file stays at its last commit; when there is room again the next command
// writes everything, and reopening gives the whole session.
TEST(DocumentStore, ADiskFullIsAnErrorThatLosesNothing) {
  const std::string path = temp("store_full");
  Session s;
  auto store = DocumentStore::create(path, s.doc, s.editor.history());
  ASSERT_TRUE(store);
  s.editor.set_observer(store->get());
  s.exec("layer.create", {{"name", "body"}});
  s.exec("stroke.draw", {{"samples", stroke_samples(50, 1.0)}});
  (*store)->limit_pages_for_tests(0);  // no room for anything more
  for (int k = 0; k < 4; ++k) s.exec("stroke.draw", {{"samples", stroke_samples(400, 2.0 + k)}});
  ASSERT_FALSE((*store)->error().empty()) << "the writes should have failed";
  EXPECT_NE((*store)->error().find("full"), std::string::npos) << (*store)->error();
  {  // meanwhile the file holds what was committed before
    ecs::Registry reg;
    Document doc(reg);
    History history;
    ASSERT_TRUE(DocumentStore::open(path, doc, history));
    EXPECT_EQ(history.size(), 2u);
  }
  (*store)->limit_pages_for_tests(1 << 20);  // room again
  s.exec("curve.create", {{"points", {{0, 0, 0}, {10, 5, 0}}}});
  EXPECT_EQ((*store)->error(), "");
  ecs::Registry reg;
  Document doc(reg);
  History history;
  ASSERT_TRUE(DocumentStore::open(path, doc, history));
  expect_same(s, doc, history);
}

}  // namespace
}  // namespace spatial::document::store
