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

TEST(Hud, SaysWhichAlternativeTheDesignIsAtWhenTheHistoryHasBranches) {
  workbench::Workbench bench;
  ecs::Registry registry;
  document::Document doc(registry);
  document::History history;
  HudInputs in;
  in.bench = &bench;
  in.history = &history;
  EXPECT_EQ(hud_lines(in, {}).size(), 3u) << "an empty history: no line";
  history.record("layer.create", nlohmann::json::object(), {});
  const document::NodeId a = history.record("curve.create", nlohmann::json::object(), {});
  EXPECT_EQ(hud_lines(in, {"SAVED"}).size(), 4u) << "one alternative: no line";
  ASSERT_TRUE(history.undo(doc));
  const document::NodeId b = history.record("curve.create", nlohmann::json::object(), {});
  ASSERT_TRUE(history.name(b, "version b"));
  std::vector<std::string> lines = hud_lines(in, {"SAVED"});
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[3], "ALTERNATIVE 2 OF 2: VERSION B");
  EXPECT_EQ(lines[4], "SAVED") << "messages stay last";
  ASSERT_TRUE(history.checkout(doc, a));
  EXPECT_EQ(hud_lines(in, {})[3], "ALTERNATIVE 1 OF 2");
  // The switch's own notice says what the line says: shown once.
  lines = hud_lines(in, {"ALTERNATIVE 1 OF 2", "SAVED"});
  ASSERT_EQ(lines.size(), 5u);
  EXPECT_EQ(lines[4], "SAVED");
  // At the empty document redo leads along the newest branch: version B, two steps on.
  ASSERT_TRUE(history.checkout(doc, 0));
  EXPECT_EQ(hud_lines(in, {})[3], "ALTERNATIVE 2 OF 2: VERSION B, 2 STEPS BACK");
  in.history = nullptr;
  EXPECT_EQ(hud_lines(in, {}).size(), 3u);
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
