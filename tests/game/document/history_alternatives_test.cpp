// The undo tree's alternatives (game/document/history.h): their order, names,
// the position the designer is at, stepping between them, naming and finding
// steps; and that checkouts and names survive a crash through the journal.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "game/document/editor.h"
#include "game/document/journal.h"

namespace spatial::document {
namespace {

using nlohmann::json;

struct Tree {
  ecs::Registry registry;
  Document doc{registry};
  History history;
  NodeId add(const char* command) { return history.record(command, json::object(), Delta{}); }
  std::vector<NodeId> tips() {
    std::vector<NodeId> out;
    for (const Alternative& a : history.alternatives()) out.push_back(a.tip);
    return out;
  }
};

TEST(HistoryAlternatives, NumberedInTheOrderTheyWereStartedAndNeverRenumbered) {
  Tree t;
  EXPECT_TRUE(t.history.alternatives().empty());
  EXPECT_EQ(t.history.describe_alternative(), "");
  const NodeId base = t.add("layer.create");  // 1
  const NodeId a = t.add("curve.create");     // 2
  EXPECT_EQ(t.tips(), std::vector<NodeId>{a});
  EXPECT_EQ(t.history.describe_alternative(), "") << "one alternative: nothing to say";
  ASSERT_TRUE(t.history.undo(t.doc));
  const NodeId b = t.add("curve.create");  // 3: a second alternative, after the first
  EXPECT_EQ(t.tips(), (std::vector<NodeId>{a, b}));
  // Drawing on the first moves its tip but keeps its number (a tip's id would not).
  ASSERT_TRUE(t.history.checkout(t.doc, a));
  const NodeId a2 = t.add("curve.move_point");  // 4
  EXPECT_EQ(t.tips(), (std::vector<NodeId>{a2, b}));
  // A branch from the middle of the first is the newest: it comes last.
  ASSERT_TRUE(t.history.checkout(t.doc, a));
  const NodeId c = t.add("stroke.draw");  // 5
  EXPECT_EQ(t.tips(), (std::vector<NodeId>{a2, b, c}));
  EXPECT_EQ(t.history.alternatives()[0].start, base);
  EXPECT_EQ(t.history.alternatives()[1].start, b);
  EXPECT_EQ(t.history.alternatives()[2].start, c);
  EXPECT_EQ(t.history.describe_alternative(), "alternative 3 of 3");
}

TEST(HistoryAlternatives, ANameStaysWithItsAlternativeAsTheDesignerDrawsOn) {
  Tree t;
  t.add("layer.create");
  const NodeId a = t.add("curve.create");
  ASSERT_TRUE(t.history.name(a, "version A"));
  t.add("curve.move_point");  // drawing on after naming
  ASSERT_TRUE(t.history.checkout(t.doc, a));
  const NodeId c = t.add("stroke.draw");  // a branch from the named step
  ASSERT_TRUE(t.history.checkout(t.doc, 1));
  const NodeId b = t.add("curve.create");
  ASSERT_TRUE(t.history.name(b, "version B"));
  const auto all = t.history.alternatives();
  ASSERT_EQ(all.size(), 3u);
  EXPECT_EQ(History::display_name(all, 0), "version A") << "the line the name was given on";
  EXPECT_EQ(History::display_name(all, 1), "alternative 2") << "a branch from a named step is not that version";
  EXPECT_EQ(all[1].tip, c);
  EXPECT_EQ(History::display_name(all, 2), "version B");
  EXPECT_EQ(t.history.describe_alternative(), "alternative 3 of 3: version B");
  // Named twice on one line: the newest name is the alternative's.
  ASSERT_TRUE(t.history.checkout(t.doc, a + 1));
  ASSERT_TRUE(t.history.name(a + 1, "version A, lower roof"));
  EXPECT_EQ(History::display_name(t.history.alternatives(), 0), "version A, lower roof");
}

TEST(HistoryAlternatives, ThePositionIsWhereRedoLeadsAndSteppingWraps) {
  Tree t;
  t.add("layer.create");
  const NodeId a = t.add("curve.create");
  const NodeId a2 = t.add("curve.move_point");
  ASSERT_TRUE(t.history.checkout(t.doc, 1));
  const NodeId b = t.add("curve.create");
  ASSERT_TRUE(t.history.name(b, "version B"));
  // Undone back to the fork: redo leads to the newest branch, one step on.
  ASSERT_TRUE(t.history.undo(t.doc));
  AlternativePosition p = t.history.alternative_position();
  EXPECT_EQ(p.index, 1u);
  EXPECT_EQ(p.count, 2u);
  EXPECT_EQ(p.steps_back, 1u);
  EXPECT_EQ(t.history.describe_alternative(), "alternative 2 of 2: version B, 1 step back");
  // Two steps back on the first.
  ASSERT_TRUE(t.history.checkout(t.doc, a2));
  ASSERT_TRUE(t.history.undo(t.doc));
  ASSERT_TRUE(t.history.undo(t.doc));
  ASSERT_TRUE(t.history.redo(t.doc, a));  // redo along the first line, not the newest
  EXPECT_EQ(t.history.describe_alternative(), "alternative 1 of 2, 1 step back");
  // Stepping checks out the other alternative's tip, and wraps at both ends.
  ASSERT_TRUE(t.history.checkout(t.doc, a2));
  EXPECT_EQ(*t.history.alternative_step_target(1), b);
  EXPECT_EQ(*t.history.alternative_step_target(-1), b);
  ASSERT_TRUE(t.history.checkout(t.doc, b));
  EXPECT_EQ(*t.history.alternative_step_target(1), a2);
  EXPECT_EQ(*t.history.alternative_step_target(-1), a2);
  ASSERT_TRUE(t.history.checkout(t.doc, 1));
  const NodeId c = t.add("stroke.draw");
  EXPECT_EQ(*t.history.alternative_step_target(1), a2) << "from the last to the first";
  EXPECT_EQ(*t.history.alternative_step_target(-1), b);
  ASSERT_TRUE(t.history.checkout(t.doc, a2));
  EXPECT_EQ(*t.history.alternative_step_target(-1), c) << "from the first to the last";
}

TEST(HistoryAlternatives, SteppingWithOneAlternativeSaysHowToMakeAnother) {
  Tree t;
  auto none = t.history.alternative_step_target(1);
  ASSERT_FALSE(none);
  EXPECT_NE(none.error().message.find("no alternatives yet"), std::string::npos) << none.error().message;
  t.add("layer.create");
  auto one = t.history.alternative_step_target(-1);
  ASSERT_FALSE(one);
  EXPECT_NE(one.error().message.find("only one alternative"), std::string::npos) << one.error().message;
}

TEST(HistoryAlternatives, StepsAreFoundByNumberOrNameAndBadNamesAreRefused) {
  Tree t;
  t.add("layer.create");
  const NodeId a = t.add("curve.create");
  ASSERT_TRUE(t.history.name(a, "version A"));
  EXPECT_EQ(*t.history.resolve("2"), a);
  EXPECT_EQ(*t.history.resolve("0"), 0u);
  EXPECT_EQ(*t.history.resolve("version A"), a);
  auto expect_error = [](const Result<NodeId>& r, const std::string& says) {
    ASSERT_FALSE(r) << "expected: " << says;
    EXPECT_NE(r.error().message.find(says), std::string::npos) << r.error().message;
  };
  expect_error(t.history.resolve("3"), "there is no step 3 in the history (it has steps 0 to 2)");
  expect_error(t.history.resolve("99999999999999999999999"), "there is no step 99999999999999999999999");
  expect_error(t.history.resolve("version C"), "no step is named 'version C'");
  expect_error(t.history.resolve(""), "no step given");

  auto name_error = [&](NodeId node, const std::string& name, const std::string& says) {
    Status s = t.history.name(node, name);
    ASSERT_FALSE(s) << "'" << name << "' was accepted";
    EXPECT_NE(s.error().message.find(says), std::string::npos) << s.error().message;
  };
  name_error(1, "version A", "the name 'version A' is already used (by step 2)");
  name_error(1, "   ", "cannot be empty");
  name_error(1, "42", "only digits");
  name_error(1, "a\tb", "control characters");
  name_error(1, std::string(65, 'x'), "at most 64 characters");
  name_error(0, "start", "step 0 (the empty document) cannot be named");
  name_error(7, "later", "no history node 7");
  EXPECT_TRUE(t.history.name(a, "version A")) << "naming a step again with its own name is fine";
  EXPECT_TRUE(t.history.name(1, "base 2"));
  EXPECT_TRUE(t.history.name(a, "")) << "an empty name removes it";
  EXPECT_FALSE(t.history.find("version A"));
}

// --- the journal --------------------------------------------------------------

std::string temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / (name + "_" + std::to_string(::getpid()))).string();
}

TEST(HistoryAlternatives, CheckoutsAndNamesAreRecoveredFromTheJournal) {
  const std::string path = temp("journal_alternatives");
  std::uint64_t expected_hash = 0;
  NodeId expected_current = 0, a = 0, b = 0;
  {
    ecs::Registry reg;
    Document doc(reg);
    Editor editor(doc);
    auto journal = Journal::start(path, doc, editor.history());
    ASSERT_TRUE(journal) << journal.error().message;
    editor.set_observer(&*journal);
    ASSERT_TRUE(editor.execute("layer.create", {{"name", "body"}}));
    auto ca = editor.execute("curve.create", {{"points", {{0, 0, 0}, {10, 0, 0}}}});
    ASSERT_TRUE(ca);
    a = ca->node;
    ASSERT_TRUE(editor.undo());
    auto cb = editor.execute("curve.create", {{"points", {{0, 0, 0}, {0, 10, 0}}}});
    ASSERT_TRUE(cb);
    b = cb->node;
    ASSERT_TRUE(editor.name(b, "version B"));
    EXPECT_TRUE(editor.modified());
    ASSERT_TRUE(editor.checkout(a));
    ASSERT_TRUE(editor.name(a, "version A"));
    EXPECT_FALSE(editor.name(b, "version A")) << "a refused name is not journaled";
    expected_hash = doc.hash();
    expected_current = editor.history().current();
    EXPECT_TRUE(journal->error().empty()) << journal->error();
    editor.set_observer(nullptr);
  }  // the "crash": nothing saved
  ecs::Registry reg;
  Document doc(reg);
  History history;
  auto r = recover_journal(path, doc, history);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->skipped, 0);
  EXPECT_EQ(r->steps, 7) << "3 commands, an undo, a checkout and 2 names";
  EXPECT_EQ(doc.hash(), expected_hash);
  EXPECT_EQ(history.current(), expected_current);
  EXPECT_EQ(history.find("version A"), a);
  EXPECT_EQ(history.find("version B"), b);
  EXPECT_EQ(history.describe_alternative(), "alternative 1 of 2: version A");
  std::filesystem::remove(path);
}

TEST(HistoryAlternatives, ANameRecordThatDoesNotFitStopsRecoveryWithItsLine) {
  const std::string path = temp("journal_bad_name");
  {
    ecs::Registry reg;
    Document doc(reg);
    Editor editor(doc);
    auto journal = Journal::start(path, doc, editor.history());
    ASSERT_TRUE(journal) << journal.error().message;
    editor.set_observer(&*journal);
    ASSERT_TRUE(editor.execute("layer.create", {{"name", "body"}}));
    journal->named(5, "version Z");  // a step the journal never made
    editor.set_observer(nullptr);
  }
  ecs::Registry reg;
  Document doc(reg);
  History history;
  auto r = recover_journal(path, doc, history);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("journal line 3"), std::string::npos) << r.error().message;
  EXPECT_NE(r.error().message.find("no history node 5"), std::string::npos) << r.error().message;
  std::filesystem::remove(path);
}

}  // namespace
}  // namespace spatial::document
