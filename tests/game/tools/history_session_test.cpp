// The undo tree's alternatives reached from the workbench: the Session's
// pseudo-commands "history.alternative", "history.checkout" and
// "history.name" (what the keys and the menu push), their notices and
// errors, the drawables after a switch, and recovery from the journal.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "game/document/journal.h"
#include "game/workbench/session.h"
#include "game/workbench/workbench.h"
#include "tests/game/tools/tool_world.h"

namespace spatial::tools {
namespace {

using nlohmann::json;

struct World : test::ToolWorld {
  // Queues one request and applies it (as after a frame); returns what it gave.
  workbench::Session::Applied push(const std::string& command, json params = json::object()) {
    resources.get<workbench::CommandQueue>().push(command, std::move(params));
    return session.apply(resources);
  }
  std::size_t curves_drawn() {
    std::size_t n = 0;
    registry.view<const document::Curve, const render::LineDrawable>().each(
        [&](const document::Curve&, const render::LineDrawable&) { ++n; });
    return n;
  }
};

std::string one_error(const workbench::Session::Applied& a) { return a.errors.size() == 1 ? a.errors[0] : "?"; }

TEST(HistorySession, StepsBetweenAlternativesNamesThemAndRecoversThemAfterACrash) {
  const std::string journal_path =
      (std::filesystem::temp_directory_path() / ("history_session_" + std::to_string(::getpid()))).string();
  World w;
  auto journal = document::Journal::start(journal_path, w.session.document(), w.session.editor().history());
  ASSERT_TRUE(journal) << journal.error().message;
  w.session.editor().set_observer(&*journal);

  // Two alternatives: a curve, undone, then a longer one in its place.
  ASSERT_TRUE(w.push("layer.create", {{"name", "body"}}).errors.empty());
  ASSERT_TRUE(w.push("curve.create", {{"points", {{0, 0, 0}, {100, 0, 0}}}}).errors.empty());
  const document::NodeId a = w.session.editor().history().current();
  ASSERT_TRUE(w.push("history.undo").errors.empty());
  ASSERT_TRUE(w.push("curve.create", {{"points", {{0, 0, 0}, {0, 200, 0}, {0, 300, 50}}}}).errors.empty());
  const document::NodeId b = w.session.editor().history().current();
  const std::uint64_t version_b = w.session.document().hash();
  EXPECT_EQ(w.curves_drawn(), 1u);

  // The previous alternative: its curve is back in the document and drawn.
  auto back = w.push("history.alternative", {{"step", -1}});
  ASSERT_TRUE(back.errors.empty()) << one_error(back);
  EXPECT_EQ(back.executed, 1u);
  EXPECT_EQ(back.notices, std::vector<std::string>{"alternative 1 of 2"});
  EXPECT_EQ(w.session.editor().history().current(), a);
  ASSERT_EQ(w.all<document::Curve>().size(), 1u);
  EXPECT_EQ(w.all<document::Curve>()[0]->passage.size(), 2u);
  EXPECT_EQ(w.curves_drawn(), 1u) << "the checked-out curve has its drawable";

  // Named (the current step when no node is given); the switch says the name.
  auto named = w.push("history.name", {{"name", "version A"}});
  ASSERT_TRUE(named.errors.empty()) << one_error(named);
  EXPECT_EQ(named.notices, std::vector<std::string>{"named step " + std::to_string(a) + ": version A"});
  ASSERT_TRUE(w.push("history.name", {{"node", b}, {"name", "version B"}}).errors.empty());
  auto on = w.push("history.alternative", {{"step", 1}});
  EXPECT_EQ(on.notices, std::vector<std::string>{"alternative 2 of 2: version B"});
  EXPECT_EQ(w.session.document().hash(), version_b);
  EXPECT_EQ(w.all<document::Curve>()[0]->passage.size(), 3u);
  EXPECT_EQ(w.curves_drawn(), 1u);
  // Stepping on from the last wraps to the first.
  EXPECT_EQ(w.push("history.alternative", {{"step", 1}}).notices,
            std::vector<std::string>{"alternative 1 of 2: version A"});
  // Any step, by name or number.
  EXPECT_EQ(w.push("history.checkout", {{"node", "version B"}}).notices,
            std::vector<std::string>{"alternative 2 of 2: version B"});
  EXPECT_EQ(w.push("history.checkout", {{"node", 1}}).notices,
            std::vector<std::string>{"alternative 2 of 2: version B, 1 step back"});
  EXPECT_EQ(w.curves_drawn(), 0u) << "the curve went with the step";
  ASSERT_TRUE(w.push("history.checkout", {{"node", a}}).errors.empty());
  const std::uint64_t at_a = w.session.document().hash();

  // Refusals: a clear message each, and nothing changes.
  auto refused = [&](const std::string& command, json params, const std::string& says) {
    auto r = w.push(command, std::move(params));
    ASSERT_EQ(r.errors.size(), 1u) << command << " was accepted";
    EXPECT_NE(r.errors[0].find(says), std::string::npos) << r.errors[0];
    EXPECT_EQ(r.executed, 0u);
    EXPECT_TRUE(r.notices.empty());
    EXPECT_EQ(w.session.document().hash(), at_a);
    EXPECT_EQ(w.session.editor().history().current(), a);
  };
  refused("history.alternative", {{"step", 2}}, "history.alternative: \"step\" must be 1");
  refused("history.alternative", json::object(), "got nothing");
  refused("history.checkout", {{"node", 99}}, "history.checkout: there is no step 99 in the history");
  refused("history.checkout", {{"node", "version C"}}, "no step is named 'version C'");
  refused("history.checkout", {{"node", true}}, "\"node\" must be a step number or a name");
  refused("history.checkout", json::object(), "needs a \"node\"");
  refused("history.name", {{"name", "version B"}}, "the name 'version B' is already used");
  refused("history.name", {{"name", ""}}, "a name cannot be empty");
  refused("history.name", {{"node", a}}, "needs a \"name\"");
  refused("history.name", {{"node", 0}, {"name", "nothing"}}, "step 0 (the empty document) cannot be named");
  refused("history.rewind", json::object(), "no such history command");

  // The "crash": nothing was saved. The journal brings back the step and the names.
  EXPECT_TRUE(journal->error().empty()) << journal->error();
  w.session.editor().set_observer(nullptr);
  ecs::Registry registry;
  document::Document doc(registry);
  document::History history;
  auto r = document::recover_journal(journal_path, doc, history);
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(doc.hash(), at_a);
  EXPECT_EQ(history.current(), a);
  EXPECT_EQ(history.find("version A"), a);
  EXPECT_EQ(history.find("version B"), b);
  std::filesystem::remove(journal_path);
}

TEST(HistorySession, WithOneAlternativeSteppingSaysHowToStartAnother) {
  World w;
  ASSERT_TRUE(w.push("layer.create", {{"name", "body"}}).errors.empty());
  auto r = w.push("history.alternative", {{"step", 1}});
  ASSERT_EQ(r.errors.size(), 1u);
  EXPECT_NE(r.errors[0].find("only one alternative (undo, then draw something else"), std::string::npos) << r.errors[0];
  EXPECT_TRUE(r.notices.empty());
}

}  // namespace
}  // namespace spatial::tools
