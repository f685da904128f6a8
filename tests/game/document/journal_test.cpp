#include "game/document/journal.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

namespace spatial::document {
namespace {

using nlohmann::json;

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))).string();
}

// A session: commands, a merged drag, undo and redo, with the journal on.
// Returns the document hash after every journal record.
std::vector<std::uint64_t> run_session(const std::string& journal_path) {
  ecs::Registry reg;
  Document doc(reg);
  Editor editor(doc);
  auto journal = Journal::start(journal_path, doc, editor.history());
  EXPECT_TRUE(journal) << journal.error().message;
  editor.set_observer(&*journal);
  std::vector<std::uint64_t> hashes{doc.hash()};
  auto step = [&](Status s) {
    EXPECT_TRUE(s) << (s ? "" : s.error().message);
    hashes.push_back(doc.hash());
  };
  auto exec = [&](const char* id, json p, std::string key = std::string()) {
    auto r = editor.execute(id, p, key);
    EXPECT_TRUE(r) << id;
    hashes.push_back(doc.hash());
    return r ? r->created : std::vector<ObjectId>{};
  };
  exec("layer.create", {{"name", "body"}});
  const auto c = exec("curve.create", {{"points", {{0, 0, 0}, {10, 5, 0}, {20, 0, 3}}}});
  for (int k = 1; k <= 3; ++k)
    exec("curve.move_point", {{"curve", c[0]}, {"index", 1}, {"position", {10, 5 + k, 0}}}, "drag");
  exec("curve.create", {{"points", {{0, 0, 10}, {5, 5, 10}}}});
  step(editor.undo());
  exec("mirror.toggle", json::object());
  step(editor.undo());
  step(editor.redo());
  exec("object.move", {{"objects", c[0]}, {"offset", {0, 0, 7}}});
  EXPECT_TRUE(journal->error().empty());
  return hashes;
}

TEST(Journal, RecoversEverythingUpToTheLastCommand) {
  const std::string path = temp("journal");
  const auto hashes = run_session(path);
  ASSERT_TRUE(journal_has_records(path));
  // "Crash": nothing was saved; recover onto the empty document it started from.
  ecs::Registry reg;
  Document doc(reg);
  History history;
  auto r = recover_journal(path, doc, history);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_FALSE(r->torn_tail);
  EXPECT_EQ(doc.hash(), hashes.back());
  // The history came back too: undo works after recovery.
  EXPECT_TRUE(history.undo(doc));
  std::filesystem::remove(path);
}

TEST(Journal, TruncatedAtEveryByteKeepsEveryCompleteCommand) {
  const std::string path = temp("journal_full");
  const auto hashes = run_session(path);
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), {});
  // Where each record ends (after its newline).
  std::vector<std::size_t> ends;
  for (std::size_t i = 0; i < bytes.size(); ++i)
    if (bytes[i] == '\n') ends.push_back(i + 1);
  ASSERT_EQ(ends.size(), hashes.size());  // the header plus one record per step
  const std::string cut = temp("journal_cut");
  for (std::size_t len = 0; len <= bytes.size(); ++len) {
    std::ofstream(cut, std::ios::binary | std::ios::trunc).write(bytes.data(), static_cast<std::streamsize>(len));
    ecs::Registry reg;
    Document doc(reg);
    History history;
    auto r = recover_journal(cut, doc, history);
    const std::size_t complete =
        static_cast<std::size_t>(std::upper_bound(ends.begin(), ends.end(), len) - ends.begin());
    if (complete == 0) {
      // Not even the header: nothing to recover, and no crash.
      EXPECT_TRUE(!r || r->commands == 0) << len;
      continue;
    }
    ASSERT_TRUE(r) << "length " << len << ": " << r.error().message;
    EXPECT_EQ(static_cast<std::size_t>(r->commands), complete - 1) << len;
    EXPECT_EQ(doc.hash(), hashes[complete - 1]) << "length " << len;
  }
  std::filesystem::remove(path);
  std::filesystem::remove(cut);
}

TEST(Journal, RefusesTheWrongBase) {
  const std::string path = temp("journal_base");
  run_session(path);
  ecs::Registry reg;
  Document doc(reg);
  History history;
  ASSERT_TRUE(doc.put({{"id", 1}, {"kind", "layer"}, {"name", "other"}, {"visible", true}, {"locked", false}}));
  auto r = recover_journal(path, doc, history);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("does not belong"), std::string::npos);
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace spatial::document
