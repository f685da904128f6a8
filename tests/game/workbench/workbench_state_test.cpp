// The designer's choices saved with the document (game/workbench/workbench_state.h).
#include "game/workbench/workbench_state.h"

#include <gtest/gtest.h>

#include "game/workbench/session.h"
#include "game/workbench/workbench.h"

namespace spatial::workbench {
namespace {

TEST(WorkbenchState, RoundTripsTheToolColourWidthModeAndViewCues) {
  Workbench chosen;
  chosen.tool = "select";
  chosen.mode = Mode::CleanUp;
  chosen.colour = {0.8f, 0.1f, 0.1f, 1.0f};
  chosen.width_mm = 4.0;
  chosen.snapping = true;
  chosen.view.floor_grid = false;
  chosen.view.zebra = true;
  chosen.view.zebra_stripes = 24.0;
  // Through text, as the file holds it.
  const nlohmann::json state = nlohmann::json::parse(workbench_state_json(chosen).dump());
  Workbench reopened;
  EXPECT_TRUE(restore_workbench_state(state, reopened).empty());
  EXPECT_EQ(reopened.tool, "select");
  EXPECT_EQ(reopened.mode, Mode::CleanUp);
  EXPECT_EQ(reopened.colour, chosen.colour);
  EXPECT_DOUBLE_EQ(reopened.width_mm, 4.0);
  EXPECT_TRUE(reopened.snapping);
  EXPECT_EQ(reopened.view, chosen.view);
}

TEST(WorkbenchState, MalformedFieldsAreNamedAndTheRestIsRestored) {
  Workbench bench;
  const auto problems = restore_workbench_state({{"tool", "brush"},
                                                 {"colour", {2, 0, 0, 1}},
                                                 {"width_mm", -1},
                                                 {"view", {{"grid", "yes"}}},
                                                 {"mode", "clean_up"},
                                                 {"snapping", true}},
                                                bench);
  ASSERT_EQ(problems.size(), 4u);
  EXPECT_NE(problems[0].find("workbench.tool \"brush\""), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("workbench.colour"), std::string::npos) << problems[1];
  EXPECT_NE(problems[2].find("workbench.width_mm -1"), std::string::npos) << problems[2];
  EXPECT_NE(problems[3].find("workbench.view.grid"), std::string::npos) << problems[3];
  EXPECT_EQ(bench.tool, "line");         // the default kept
  EXPECT_EQ(bench.mode, Mode::RoughSketch);  // the mode follows the tool
  EXPECT_DOUBLE_EQ(bench.width_mm, Workbench{}.width_mm);
  EXPECT_TRUE(bench.snapping);
  EXPECT_EQ(restore_workbench_state(nlohmann::json::array(), bench).size(), 1u);
}

// Mirror twins are the editor's (game/document/editor.h); the Session only
// asks for twins of what a `mirror` request creates.
TEST(SessionMirror, TheDocumentsDefaultPlaneIsTheCarPackagesCentrePlane) {
  const glm::dvec4 p = CarPackage{}.centre_plane();
  EXPECT_EQ(document::kDefaultMirrorPlane, (std::array<double, 4>{p.x, p.y, p.z, p.w}));
}

TEST(SessionMirror, AMirroredRequestIsOneStepOfItsOwnCommandAndTwinsFollowWithoutTheSession) {
  ecs::Registry registry;
  Session session(registry);
  CommandOutbox box;
  const nlohmann::json points = {{100, 0, 0}, {110, 50, 10}, {120, 100, 0}};
  box.push("curve.create", {{"points", points}}, "", 0.0, /*mirror=*/true);
  const Session::Applied made = session.apply(box);
  ASSERT_TRUE(made.errors.empty()) << made.errors[0];
  ASSERT_EQ(made.created.size(), 2u);
  const document::History& history = session.editor().history();
  ASSERT_EQ(history.size(), 1u);
  EXPECT_EQ(history.node(1).command, "curve.create");
  EXPECT_EQ(history.node(1).params.json()["points"], points);  // its own parameters, not object.mirror's
  // A drag through the Session and one straight through the editor: the twin follows both.
  const document::ObjectId a = made.created[0], b = made.created[1];
  for (int k = 1; k <= 3; ++k)
    box.push("curve.move_point", {{"curve", a}, {"index", 1}, {"position", {110, 50, 10 + k}}}, "drag-1");
  ASSERT_TRUE(session.apply(box).errors.empty());
  EXPECT_EQ(history.size(), 2u);
  EXPECT_EQ((*session.document().get(b))["passage"][1], nlohmann::json({-170, 50, 13}));
  ASSERT_TRUE(session.editor().execute("object.move", {{"objects", a}, {"offset", {0, 0, 1}}}));
  EXPECT_EQ((*session.document().get(b))["passage"][1], nlohmann::json({-170, 50, 14}));
}

}  // namespace
}  // namespace spatial::workbench
