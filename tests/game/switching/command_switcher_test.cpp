#include "game/switching/command_switcher.h"

#include <gtest/gtest.h>

namespace spatial::game {
namespace {

// A designer 800 mm in front of the screen, eyes 63 mm apart, facing the screen (-X).
input::EyePoints eyes_at(const glm::dvec3& mid) {
  input::EyePoints e;
  e.left_mm = mid - glm::dvec3(0, 31.5, 0);
  e.right_mm = mid + glm::dvec3(0, 31.5, 0);
  e.tracked = true;
  return e;
}

const auto kNothing = [](const glm::dvec3&) { return false; };

TEST(CommandSwitcher, ClickNearTheDominantShoulderTogglesTheMode) {
  CommandSwitcher s;
  const auto eyes = eyes_at({800, 0, 150});
  const glm::dvec3 right_shoulder = s.shoulder(eyes, true);
  EXPECT_GT(right_shoulder.y, 100.0);  // right-handed: the right side
  EXPECT_LT(right_shoulder.z, 0.0);    // below the eyes
  EXPECT_EQ(s.pen_click(right_shoulder + glm::dvec3(-50, 20, 30), 0.0, eyes, kNothing), SwitchAction::ToggledMode);
  EXPECT_EQ(s.mode(), Mode::CleanUp);
  EXPECT_EQ(s.pen_click(right_shoulder, 1.0, eyes, kNothing), SwitchAction::ToggledMode);
  EXPECT_EQ(s.mode(), Mode::RoughSketch);
  // The other shoulder, drawing in front, or too far forward: no switch.
  EXPECT_EQ(s.pen_click(s.shoulder(eyes, false), 2.0, eyes, kNothing), SwitchAction::Draw);
  EXPECT_EQ(s.pen_click({400, 0, 100}, 3.0, eyes, kNothing), SwitchAction::Draw);
  EXPECT_EQ(s.pen_click(right_shoulder - glm::dvec3(200, 0, 0), 4.0, eyes, kNothing),
            SwitchAction::Draw);  // 14 cm ahead of the eyes
  EXPECT_EQ(s.mode(), Mode::RoughSketch);
}

TEST(CommandSwitcher, NonDominantHandTogglesSketchAndEraser) {
  CommandSwitcher s;
  const auto eyes = eyes_at({800, 100, 150});
  EXPECT_EQ(s.aux_click(s.shoulder(eyes, false), eyes), SwitchAction::ToggledTool);
  EXPECT_EQ(s.tool(), RoughTool::Eraser);
  EXPECT_EQ(s.aux_click(s.shoulder(eyes, true), eyes), SwitchAction::None);  // the wrong shoulder
  EXPECT_EQ(s.aux_click(s.shoulder(eyes, false), eyes), SwitchAction::ToggledTool);
  EXPECT_EQ(s.tool(), RoughTool::Sketch);
}

TEST(CommandSwitcher, LeftHandedMirrorsTheShoulders) {
  CommandSwitcher s({.handedness = Handedness::Left});
  const auto eyes = eyes_at({800, 0, 150});
  EXPECT_LT(s.shoulder(eyes, true).y, -100.0);
  EXPECT_EQ(s.pen_click(s.shoulder(eyes, true), 0.0, eyes, kNothing), SwitchAction::ToggledMode);
}

TEST(CommandSwitcher, CleanUpClicksMakeCurvesOrSelect) {
  CommandSwitcher s;
  const auto eyes = eyes_at({800, 0, 150});
  s.pen_click(s.shoulder(eyes, true), 0.0, eyes, kNothing);
  ASSERT_EQ(s.mode(), Mode::CleanUp);
  const auto on_object = [](const glm::dvec3& p) { return p.y > 200; };
  EXPECT_EQ(s.pen_click({300, 250, 0}, 1.0, eyes, on_object), SwitchAction::Selected);
  EXPECT_EQ(s.pen_click({300, 0, 0}, 2.0, eyes, on_object), SwitchAction::StartedCurve);
  EXPECT_EQ(s.pen_click({300, 50, 0}, 3.0, eyes, on_object), SwitchAction::AddedCurvePoint);
  EXPECT_EQ(s.pen_click({300, 100, 0}, 4.0, eyes, on_object), SwitchAction::AddedCurvePoint);
  EXPECT_EQ(s.pen_click({300, 102, 0}, 4.2, eyes, on_object), SwitchAction::FinishedCurve);  // double-click
  EXPECT_FALSE(s.drawing_curve());
  // Lost head tracking: no shoulder switching.
  input::EyePoints lost = eyes;
  lost.tracked = false;
  EXPECT_NE(s.pen_click(s.shoulder(eyes, true), 9.0, lost, kNothing), SwitchAction::ToggledMode);
}

}  // namespace
}  // namespace spatial::game
