#include "game/app/hud.h"

#include <gtest/gtest.h>

namespace spatial::app {
namespace {

TEST(Hud, SaysColoursScalesAndLayerStateInWords) {
  EXPECT_EQ(colour_name({0.85f, 0.15f, 0.1f, 1.0f}), "RED");
  EXPECT_EQ(colour_name({0.1f, 0.1f, 0.1f, 1.0f}), "BLACK");
  EXPECT_EQ(colour_name({0.2f, 0.4f, 0.6f, 1.0f}), "#336699");
  EXPECT_EQ(scale_text(0.5), "1:2");
  EXPECT_EQ(scale_text(1.0), "1:1");
  EXPECT_EQ(scale_text(0.1), "1:10");
  EXPECT_EQ(scale_text(0.4), "1:2.5");
  EXPECT_EQ(scale_text(2.0), "2:1");

  workbench::Workbench bench;
  bench.colour = {0.1f, 0.35f, 0.85f, 1.0f};
  bench.width_mm = 2.5;
  workbench::LayerState layers;
  layers.layers = {{7, "Greenhouse", false, true}};
  layers.active = 7;
  workbench::Workspace ws;
  ws.scale = 0.5;
  HudInputs in{&bench, &layers, &ws, "loft", true, true, 150.0, 16.7};
  const std::vector<std::string> lines = hud_lines(in, {"SAVED A.SSK"});
  ASSERT_EQ(lines.size(), 4u);
  EXPECT_NE(lines[0].find("LOFT: PICK CURVES"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("LAYER GREENHOUSE (HIDDEN) (LOCKED)"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("COLOUR BLUE"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("WIDTH 2.5 MM"), std::string::npos) << lines[1];
  EXPECT_NE(lines[1].find("SCALE 1:2"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("PEN 150 MM OUT"), std::string::npos) << lines[2];
  EXPECT_EQ(lines[3], "SAVED A.SSK");
  layers.layers[0].name = "Layer 1";
  EXPECT_NE(hud_lines(in, {})[1].find("LAYER 1 (HIDDEN)"), std::string::npos);
  EXPECT_EQ(hud_lines(in, {})[1].find("LAYER LAYER"), std::string::npos);
  // At the wall the pen's depth is not a number the designer needs.
  in.desktop = false;
  EXPECT_EQ(hud_lines(in, {})[2].find("PEN"), std::string::npos);
}

TEST(Hud, MessagesShowForAFewSecondsNewestLast) {
  HudMessages m;
  m.post("refused: points 2 and 3 coincide", 10.0);
  m.post("saved a.ssk", 11.0);
  std::vector<std::string> shown = m.shown(11.5);
  ASSERT_EQ(shown.size(), 2u);
  EXPECT_EQ(shown[0], "REFUSED: POINTS 2 AND 3 COINCIDE");
  EXPECT_EQ(shown[1], "SAVED A.SSK");
  shown = m.shown(10.0 + HudMessages::kShowS + 0.5);
  ASSERT_EQ(shown.size(), 1u);
  EXPECT_EQ(shown[0], "SAVED A.SSK");
  EXPECT_TRUE(m.shown(30.0).empty());
  for (int i = 0; i < 10; ++i) m.post("m" + std::to_string(i), 40.0);
  EXPECT_EQ(m.shown(40.0).size(), HudMessages::kMaxShown);
  EXPECT_EQ(m.shown(40.0).back(), "M9");
}

}  // namespace
}  // namespace spatial::app
