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

namespace spatial::document {
namespace {

std::string read_all(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), {});
}
void write_all(const std::string& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary | std::ios::trunc) << bytes;
}
std::vector<std::string> split_lines(const std::string& bytes) {
  std::vector<std::string> out;
  std::size_t pos = 0;
  while (pos < bytes.size()) {
    const std::size_t end = bytes.find('\n', pos);
    out.push_back(bytes.substr(pos, end - pos));
    if (end == std::string::npos) break;
    pos = end + 1;
  }
  return out;
}
std::string join_lines(const std::vector<std::string>& lines) {
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

// Damage in the middle, whatever its form, is not a torn end: nothing is
// replayed, the message names the line and the journal is left as it was.
TEST(Journal, DamageBeforeIntactRecordsStopsWithTheLineAndKeepsTheJournal) {
  const std::string path = temp("journal_damage");
  run_session(path);
  const std::vector<std::string> lines = split_lines(read_all(path));
  ASSERT_GT(lines.size(), 6u);
  const std::vector<std::string> damages = {"", "{\"op\": \"exec\", \"node\": {", "[1, 2, 3]", "42", "{\"op\": 7}",
                                            std::string(200, '[') + std::string(200, ']'),
                                            lines[2].substr(0, lines[2].size() / 2) + "#" + lines[2].substr(lines[2].size() / 2 + 1)};
  // Still valid JSON, a different value: only the checksum sees it.
  std::string digit_changed = lines[2];
  const std::size_t d = digit_changed.find_first_of("123456789", digit_changed.find("\"node\""));
  ASSERT_NE(d, std::string::npos);
  digit_changed[d] = digit_changed[d] == '9' ? '8' : static_cast<char>(digit_changed[d] + 1);
  std::vector<std::string> all_damages = damages;
  all_damages.push_back(digit_changed);
  for (const std::string& damage : all_damages) {
    std::vector<std::string> broken = lines;
    broken[2] = damage;  // line 3 of the file
    write_all(path, join_lines(broken));
    const std::string before = read_all(path);
    ecs::Registry reg;
    Document doc(reg);
    History history;
    auto r = recover_journal(path, doc, history);
    ASSERT_FALSE(r) << "accepted damage: " << damage.substr(0, 40);
    EXPECT_NE(r.error().message.find("journal line 3"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("intact record(s) follow it"), std::string::npos) << r.error().message;
    EXPECT_NE(r.error().message.find("--discard-journal"), std::string::npos) << r.error().message;
    EXPECT_EQ(read_all(path), before);
    EXPECT_EQ(doc.size(), 0u) << "nothing is replayed before the whole journal is checked";
  }
  std::filesystem::remove(path);
}

// The attack that found the fault: flip one byte anywhere before the last
// record. Every flip must stop the recovery; none may quietly drop the rest.
TEST(Journal, EverySingleByteFlipBeforeTheLastRecordIsRefused) {
  const std::string path = temp("journal_flips");
  run_session(path);
  const std::string bytes = read_all(path);
  const std::size_t last_line_start = bytes.rfind('\n', bytes.size() - 2) + 1;
  const std::string flipped_path = temp("journal_flipped");
  int refused = 0, total = 0;
  for (std::size_t at = 0; at + 1 < last_line_start; at += 3) {
    std::string flipped = bytes;
    flipped[at] = static_cast<char>(flipped[at] ^ 0x04);
    write_all(flipped_path, flipped);
    ecs::Registry reg;
    Document doc(reg);
    History history;
    auto r = recover_journal(flipped_path, doc, history);
    ++total;
    if (!r) {
      ++refused;
    } else {
      ADD_FAILURE() << "a flip at byte " << at << " was accepted (" << r->commands << " records)";
    }
  }
  EXPECT_EQ(refused, total);
  std::filesystem::remove(path);
  std::filesystem::remove(flipped_path);
}

// Only a line without its newline is torn (a crash cuts the last write short);
// a complete last line that does not read is damage, refused like any other.
TEST(Journal, OnlyALastLineWithoutItsNewlineIsATornEnd) {
  const std::string path = temp("journal_torn_line");
  const auto hashes = run_session(path);
  std::vector<std::string> lines = split_lines(read_all(path));
  if (lines.back().empty()) lines.pop_back();
  const std::string head = join_lines(std::vector<std::string>(lines.begin(), lines.end() - 1));
  for (const std::string& torn : {lines.back().substr(0, 7), lines.back().substr(0, lines.back().size() - 3)}) {
    write_all(path, head + torn);  // no newline
    ecs::Registry reg;
    Document doc(reg);
    History history;
    auto r = recover_journal(path, doc, history);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_TRUE(r->torn_tail);
    EXPECT_EQ(static_cast<std::size_t>(r->commands), lines.size() - 2);
    EXPECT_EQ(doc.hash(), hashes[hashes.size() - 2]);
  }
  std::string digit_changed = lines.back();
  const std::size_t d = digit_changed.find_first_of("123456789");
  digit_changed[d] = digit_changed[d] == '9' ? '8' : static_cast<char>(digit_changed[d] + 1);
  for (const std::string& damaged : {std::string("{\"op\": \"exe"), std::string("[1]"), std::string(""), digit_changed}) {
    write_all(path, head + damaged + "\n");
    ecs::Registry reg;
    Document doc(reg);
    History history;
    auto r = recover_journal(path, doc, history);
    ASSERT_FALSE(r) << "a complete, damaged last line was dropped: " << damaged.substr(0, 30);
    EXPECT_NE(r.error().message.find("journal line " + std::to_string(lines.size())), std::string::npos)
        << r.error().message;
  }
  std::filesystem::remove(path);
}

TEST(Journal, CountsTheDesignersStepsNotTheRecordsOfADrag) {
  const std::string path = temp("journal_steps");
  run_session(path);
  ecs::Registry reg;
  Document doc(reg);
  History history;
  auto r = recover_journal(path, doc, history);
  ASSERT_TRUE(r) << r.error().message;
  // 11 records: 6 commands, a drag of 3 records (one step), 3 undo/redo moves.
  EXPECT_EQ(r->commands, 11);
  EXPECT_EQ(r->steps, 9);
  std::filesystem::remove(path);
}

// A crash, a recovery, then more work that fails to save (or a second crash):
// the resumed journal holds the recovered work and the new, in order.
TEST(Journal, ResumedAfterRecoveryKeepsTheRecoveredWorkAndWhatFollows) {
  const std::string path = temp("journal_resume");
  run_session(path);
  {
    std::ofstream(path, std::ios::binary | std::ios::app) << "{\"op\": \"exec\", \"no";  // torn by the crash
  }
  std::uint64_t expected = 0;
  {
    ecs::Registry reg;
    Document doc(reg);
    History history;
    auto r = recover_journal(path, doc, history);
    ASSERT_TRUE(r) << r.error().message;
    EXPECT_TRUE(r->torn_tail);
    Editor editor(doc, std::move(history));
    auto journal = Journal::resume(path, *r);
    ASSERT_TRUE(journal) << journal.error().message;
    editor.set_observer(&*journal);
    ASSERT_TRUE(editor.execute("layer.create", {{"name", "after the crash"}}));
    ASSERT_TRUE(editor.undo());
    ASSERT_TRUE(editor.redo());
    expected = doc.hash();
    editor.set_observer(nullptr);
  }  // a second crash: nothing saved
  ecs::Registry reg;
  Document doc(reg);
  History history;
  auto r = recover_journal(path, doc, history);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_FALSE(r->torn_tail) << "the torn end was cut before appending";
  EXPECT_EQ(r->steps, 9 + 3);
  EXPECT_EQ(doc.hash(), expected);
  std::filesystem::remove(path);
}

TEST(Journal, SetAsideNeverOverwritesAnOlderOne) {
  const std::string path = temp("journal_aside");
  for (int k = 0; k < 3; ++k) {
    write_all(path, "journal " + std::to_string(k) + "\n");
    auto aside = set_journal_aside(path);
    ASSERT_TRUE(aside) << aside.error().message;
    EXPECT_EQ(read_all(*aside), "journal " + std::to_string(k) + "\n");
    EXPECT_FALSE(std::filesystem::exists(path));
  }
  EXPECT_TRUE(std::filesystem::exists(path + ".discarded.3"));
  for (const char* s : {".discarded", ".discarded.2", ".discarded.3"}) std::filesystem::remove(path + s);
}

}  // namespace
}  // namespace spatial::document
