// The designer's choices saved with the document (game/workbench/workbench_state.h).
#include "game/workbench/workbench_state.h"

#include <gtest/gtest.h>

namespace spatial::workbench {
namespace {

TEST(WorkbenchState, RoundTripsTheToolColourWidthModeAndViewCues) {
  Workbench chosen;
  chosen.tool = Tool::Select;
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
  EXPECT_EQ(reopened.tool, Tool::Select);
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
  EXPECT_EQ(bench.tool, Tool::Line);         // the default kept
  EXPECT_EQ(bench.mode, Mode::RoughSketch);  // the mode follows the tool
  EXPECT_DOUBLE_EQ(bench.width_mm, Workbench{}.width_mm);
  EXPECT_TRUE(bench.snapping);
  EXPECT_EQ(restore_workbench_state(nlohmann::json::array(), bench).size(), 1u);
}

}  // namespace
}  // namespace spatial::workbench
