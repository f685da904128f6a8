// The floating menu: every default icon has a glyph inside its square and a
// label that fits it; everything is drawn in the Overlay layer; the view icons
// toggle the workbench's view cues (no document command) and the zebra
// density cycles; every toggle and current setting is highlighted the same
// way (a lit background and the frame), in plain functions and in the world
// the tools run in.
#include "game/tools/menu/menu.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "game/tools/menu/icon_drawables.h"
#include "game/tools/menu/menu_glyphs.h"
#include "game/workbench/click.h"
#include "game/workbench/menu.h"
#include "game/workbench/workbench.h"
#include "tests/game/tools/tool_world.h"

namespace spatial::tools::menu {
namespace {

using workbench::MenuIcon;

// The default icons as the menu places them (MenuLayout's defaults).
std::vector<MenuIcon> placed_icons(double icon_mm = MenuLayout{}.icon_mm) {
  const MenuLayout layout;
  std::vector<MenuIcon> out;
  const auto rows = default_icons();
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t c = 0; c < rows[r].size(); ++c) {
      MenuIcon icon = rows[r][c];
      icon.size_mm = icon_mm;
      icon.centre_mm =
          layout.anchor_mm + glm::dvec3(0.0, double(c) * layout.spacing_mm, -double(r) * layout.spacing_mm);
      out.push_back(icon);
    }
  return out;
}

MenuIcon make_icon(std::string action, nlohmann::json value = nullptr) {
  MenuIcon icon;
  icon.action = std::move(action);
  icon.value = std::move(value);
  return icon;
}

TEST(MenuIcons, TheRowsTracesClickKeepTheirPlacesAndNewIconsComeAtTheEnds) {
  const auto rows = default_icons();
  ASSERT_EQ(rows.size(), 10u);
  // scripts/story.py's icon(row, column), as the traces and e2e tests click them:
  // the first seven rows' first icons as they were, new ones after them and in new rows.
  const std::vector<std::vector<std::string>> expected = {
      {"LINE", "RIBBON", "ERASE", "CLEAN", "TAPE", "SECTION"},  // the built-in tools, then the others (menu_order)
      {"BLACK", "RED", "BLUE", "GREEN", "GREY", "WHITE"},
      {"1 MM", "2 MM", "4 MM", "8 MM"},
      {"LAYER+", "LAYER>", "HIDE", "LOCK", "TO LAYER"},
      {"MIRROR", "UNLINK", "SNAP", "GUIDES", "1:2", "1:1"},
      {"RULED", "T-TYPE", "SWEEP", "LOFT", "COONS"},
      {"GRID", "SHADOW", "PLANE", "ZEBRA", "STRIPES"},
      {"FRAME", "RESET", "< ALT", "ALT >"},
      {"ORANGE", "YELLOW", "PURPLE", "CYAN", "BROWN", "PINK"},
      {"DK GREY", "SILVER", "HUE", "LIGHT", "SAT"},
  };
  for (std::size_t r = 0; r < rows.size(); ++r) {
    ASSERT_EQ(rows[r].size(), expected[r].size()) << "row " << r;
    EXPECT_LE(rows[r].size(), std::size_t(kMenuColumns)) << "row " << r;  // the desktop places the menu by it
    for (std::size_t c = 0; c < rows[r].size(); ++c) EXPECT_EQ(rows[r][c].label, expected[r][c]);
  }
  const std::vector<std::string> view_actions = {"view.grid", "view.shadow", "view.mirror_plane", "view.zebra",
                                                 "view.zebra_density"};
  for (std::size_t c = 0; c < view_actions.size(); ++c) EXPECT_EQ(rows[6][c].action, view_actions[c]);
  const std::vector<std::string> row7 = {"view.frame_all", "view.reset", "history.previous", "history.next"};
  for (std::size_t c = 0; c < row7.size(); ++c) EXPECT_EQ(rows[7][c].action, row7[c]);
  const std::vector<std::string> custom = {"colour.hue", "colour.lightness", "colour.saturation"};
  for (std::size_t c = 0; c < custom.size(); ++c) EXPECT_EQ(rows[9][c + 2].action, custom[c]);
}

TEST(MenuPalette, AtLeastTwelveDistinctColoursBlackGreysAndWhiteAmongThem) {
  std::vector<glm::vec3> colours;
  std::vector<std::string> names;
  for (const auto& row : default_icons())
    for (const MenuIcon& icon : row) {
      if (icon.action != "colour") continue;
      ASSERT_TRUE(icon.value.is_array() && icon.value.size() == 4) << icon.label;
      colours.emplace_back(icon.value[0].get<float>(), icon.value[1].get<float>(), icon.value[2].get<float>());
      names.push_back(icon.label);
    }
  EXPECT_GE(colours.size(), 12u);
  for (std::size_t i = 0; i < colours.size(); ++i)
    for (std::size_t j = i + 1; j < colours.size(); ++j)  // apart enough to tell (and for the HUD to name)
      EXPECT_GT(glm::distance(colours[i], colours[j]), 0.1f) << names[i] << " " << names[j];
  std::size_t greys = 0;
  for (const glm::vec3& c : colours) greys += std::abs(c.r - c.g) < 1e-6f && std::abs(c.g - c.b) < 1e-6f;
  EXPECT_GE(greys, 5u);  // black, dark grey, grey, silver, white
}

TEST(MenuCustomColour, TheStripsReadTheClickAcrossTheirMiddle) {
  EXPECT_DOUBLE_EQ(workbench::strip_value(0.0), 0.5);
  EXPECT_DOUBLE_EQ(workbench::strip_value(-workbench::kStripSpan), 0.0);
  EXPECT_DOUBLE_EQ(workbench::strip_value(workbench::kStripSpan), 1.0);
  EXPECT_DOUBLE_EQ(workbench::strip_value(-1.0), 0.0);  // past the strip's end: its end
  EXPECT_DOUBLE_EQ(workbench::strip_value(1.0), 1.0);
  EXPECT_NEAR(workbench::strip_value(0.4), 0.75, 1e-12);
}

TEST(MenuCustomColour, HslRoundTrips) {
  for (const glm::vec3 rgb : {glm::vec3(0.85f, 0.15f, 0.1f), glm::vec3(0.1f, 0.35f, 0.85f), glm::vec3(0.2f, 0.6f, 0.3f),
                              glm::vec3(0.5f), glm::vec3(0.95f, 0.85f, 0.15f)}) {
    const glm::vec3 back = workbench::hsl_to_rgb(workbench::rgb_to_hsl(rgb));
    EXPECT_NEAR(glm::distance(back, rgb), 0.0f, 1e-5f);
  }
  const glm::vec3 red = workbench::hsl_to_rgb({0.0f, 1.0f, 0.5f}),
                  green = workbench::hsl_to_rgb({1.0f / 3.0f, 1.0f, 0.5f});
  EXPECT_NEAR(glm::distance(red, glm::vec3(1, 0, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::distance(green, glm::vec3(0, 1, 0)), 0.0f, 1e-6f);
}

TEST(MenuCustomColour, HueLightnessAndSaturationClicksSetThatPartOfThePencilColour) {
  workbench::Workbench bench;  // black
  workbench::CommandOutbox outbox;
  const MenuIcon hue = make_icon("colour.hue"), light = make_icon("colour.lightness"),
                 sat = make_icon("colour.saturation");
  auto at = [](double value) { return glm::dvec2((2.0 * value - 1.0) * workbench::kStripSpan, 0.3); };
  // A hue on black comes vivid at middle lightness: a third of the way along, green.
  ASSERT_TRUE(workbench::apply_menu_action(hue, bench, outbox, {}, {}, at(1.0 / 3.0)));
  glm::vec3 hsl = workbench::rgb_to_hsl(glm::vec3(bench.colour));
  EXPECT_NEAR(hsl.x, 1.0f / 3.0f, 1e-4f);
  EXPECT_NEAR(hsl.y, 0.8f, 1e-4f);
  EXPECT_NEAR(hsl.z, 0.5f, 1e-4f);
  EXPECT_GT(bench.colour.g, bench.colour.r + 0.5f);
  // Darker: the hue and saturation stay.
  ASSERT_TRUE(workbench::apply_menu_action(light, bench, outbox, {}, {}, at(0.25)));
  hsl = workbench::rgb_to_hsl(glm::vec3(bench.colour));
  EXPECT_NEAR(hsl.x, 1.0f / 3.0f, 1e-4f);
  EXPECT_NEAR(hsl.y, 0.8f, 1e-4f);
  EXPECT_NEAR(hsl.z, 0.25f, 1e-4f);
  // Muted: the hue and lightness stay.
  ASSERT_TRUE(workbench::apply_menu_action(sat, bench, outbox, {}, {}, at(0.3)));
  hsl = workbench::rgb_to_hsl(glm::vec3(bench.colour));
  EXPECT_NEAR(hsl.x, 1.0f / 3.0f, 1e-3f);
  EXPECT_NEAR(hsl.y, 0.3f, 1e-4f);
  EXPECT_NEAR(hsl.z, 0.25f, 1e-4f);
  // A new hue keeps that lightness and saturation (the colour shows a hue).
  ASSERT_TRUE(workbench::apply_menu_action(hue, bench, outbox, {}, {}, at(0.6)));
  hsl = workbench::rgb_to_hsl(glm::vec3(bench.colour));
  EXPECT_NEAR(hsl.x, 0.6f, 1e-4f);
  EXPECT_NEAR(hsl.y, 0.3f, 1e-4f);
  EXPECT_NEAR(hsl.z, 0.25f, 1e-4f);
  // Lightness on a grey gives greys.
  bench.colour = {0.5f, 0.5f, 0.5f, 1.0f};
  ASSERT_TRUE(workbench::apply_menu_action(light, bench, outbox, {}, {}, at(0.8)));
  EXPECT_NEAR(bench.colour.r, 0.8f, 1e-4f);
  EXPECT_NEAR(bench.colour.g, 0.8f, 1e-4f);
  EXPECT_NEAR(bench.colour.b, 0.8f, 1e-4f);
  EXPECT_FLOAT_EQ(bench.colour.a, 1.0f);
  EXPECT_TRUE(outbox.requests.empty());  // the pencil colour: nothing for the document
  EXPECT_FALSE(workbench::icon_is_current(hue, bench));
}

TEST(MenuViewAndHistoryIcons, FrameAllAndResetAskTheApplicationAndAlternativesAreQueued) {
  workbench::Workbench bench;
  workbench::CommandOutbox outbox;
  ASSERT_TRUE(workbench::apply_menu_action(make_icon("view.frame_all"), bench, outbox));
  EXPECT_EQ(bench.view_request, workbench::Workbench::ViewRequest::FrameAll);
  ASSERT_TRUE(workbench::apply_menu_action(make_icon("view.reset"), bench, outbox));
  EXPECT_EQ(bench.view_request, workbench::Workbench::ViewRequest::ResetView);
  EXPECT_TRUE(outbox.requests.empty());
  ASSERT_TRUE(workbench::apply_menu_action(make_icon("history.previous"), bench, outbox));
  ASSERT_TRUE(workbench::apply_menu_action(make_icon("history.next"), bench, outbox));
  ASSERT_EQ(outbox.requests.size(), 2u);
  EXPECT_EQ(outbox.requests[0].command, "history.alternative");
  EXPECT_EQ(outbox.requests[0].params, (nlohmann::json{{"step", -1}}));
  EXPECT_EQ(outbox.requests[1].command, "history.alternative");
  EXPECT_EQ(outbox.requests[1].params, (nlohmann::json{{"step", 1}}));
  for (const char* a : {"view.frame_all", "view.reset", "history.previous", "history.next"})
    EXPECT_FALSE(workbench::icon_is_current(make_icon(a), bench)) << a;
}

TEST(MenuGlyphs, TheStripsShowTheirColoursAcrossTheRangeTheClickReads) {
  MenuIcon icon = make_icon("colour.hue");
  icon.size_mm = 30.0;
  const Glyph g = icon_glyph(icon, glyph_box(icon));
  ASSERT_EQ(g.dots.size(), 16u);  // one hue a set
  const float half = 0.5f * static_cast<float>(icon.size_mm);
  for (const render::PointsDrawable& d : g.dots) {
    const float across = (d.points_mm[0].y - static_cast<float>(icon.centre_mm.y)) / half;
    const glm::vec3 hsl = workbench::rgb_to_hsl(glm::vec3(d.color));
    // The hue drawn there is the hue a click there picks.
    EXPECT_NEAR(hsl.x, workbench::strip_value(across), 1e-3) << across;
  }
}

TEST(MenuGlyphs, EveryDefaultIconHasAGlyphInsideItsSquareAboveItsLabel) {
  for (const double size : {30.0, 19.64}) {  // the wall's icons and the desktop's (1280x720)
    for (const MenuIcon& icon : placed_icons(size)) {
      SCOPED_TRACE(icon.label + " at " + std::to_string(size) + " mm");
      ASSERT_NE(glyph_function(icon), nullptr);
      const Glyph g = icon_glyph(icon, glyph_box(icon));
      EXPECT_FALSE(g.empty());
      EXPECT_TRUE(g.stroke.flat);
      EXPECT_EQ(g.stroke.layer, render::DrawLayer::Overlay);
      const glm::vec3 c(icon.centre_mm);
      const float half = 0.5f * static_cast<float>(size), label_top = label_top_mm(icon);
      auto inside = [&](const glm::vec3& p, float radius) {
        EXPECT_FLOAT_EQ(p.x, c.x);  // in the icon's plane
        EXPECT_LE(std::abs(p.y - c.y) + radius, half);
        EXPECT_LE(p.z + radius, c.z + half);
        EXPECT_GE(p.z - radius, label_top);
      };
      for (const glm::vec3& p : g.stroke.points_mm) inside(p, 0.5f * g.stroke.width_mm);
      for (const render::PointsDrawable& d : g.dots) {
        EXPECT_EQ(d.layer, render::DrawLayer::Overlay);
        EXPECT_FALSE(d.points_mm.empty());
        for (const glm::vec3& p : d.points_mm) inside(p, 0.5f * d.diameter_mm);
      }
    }
  }
}

TEST(MenuGlyphs, WidthIconsDrawTheirWidthsVisiblyApart) {
  std::vector<float> drawn;
  for (const double mm : {1.0, 2.0, 4.0, 8.0}) {
    MenuIcon icon = make_icon("width", mm);
    icon.size_mm = 30.0;
    drawn.push_back(icon_glyph(icon, glyph_box(icon)).stroke.width_mm);
  }
  for (std::size_t i = 1; i < drawn.size(); ++i)
    EXPECT_GT(drawn[i], drawn[i - 1] + 1.0f) << i;  // > 1 mm apart at 30 mm
}

TEST(MenuGlyphs, AColourIconShowsItsColour) {
  MenuIcon icon = make_icon("colour", {0.85, 0.15, 0.1, 1.0});
  const Glyph g = icon_glyph(icon, glyph_box(icon));
  EXPECT_NEAR(g.stroke.color.r, 0.85f, 1e-6f);
  EXPECT_NEAR(g.stroke.color.g, 0.15f, 1e-6f);
  EXPECT_EQ(g.stroke.points_mm.size(), 1u);  // a disc
}

TEST(MenuGlyphs, UnknownActionsHaveNone) {
  EXPECT_EQ(glyph_function(make_icon("no.such.action")), nullptr);
  EXPECT_TRUE(icon_glyph(make_icon("surface", "extrude"), GlyphBox{}).empty());
}

TEST(MenuLabels, EveryDefaultLabelFitsItsIconWithAMargin) {
  for (const double size : {30.0, 19.64}) {
    for (const MenuIcon& icon : placed_icons(size)) {
      SCOPED_TRACE(icon.label);
      const float s = static_cast<float>(size);
      const float height = label_height_mm(icon.label, s);
      EXPECT_LE(render::label_width_mm(icon.label, height), s * (1.0f - 2.0f * kIconMargin));
      EXPECT_LE(height, kLabelMaxHeight * s + 1e-5f);
      EXPECT_GE(height, 0.2f * s);  // shrunk a little at most: every default label is short
      const render::LabelDrawable label = icon_label(icon);
      EXPECT_EQ(label.layer, render::DrawLayer::Overlay);
      EXPECT_FLOAT_EQ(label.height_mm, height);
      const glm::vec3 c(icon.centre_mm);
      EXPECT_GE(label.origin_mm.y, c.y - 0.5f * s + kIconMargin * s - 1e-3f);  // the left margin
      EXPECT_LE(label.origin_mm.z, c.z - 0.1f * s);                            // in the lower part, below the glyph
      EXPECT_GE(label.origin_mm.z - height * 7.0f / 12.0f, c.z - 0.5f * s);    // the letters above the bottom edge
    }
  }
}

TEST(MenuLabels, ALongLabelShrinksUntilItFits) {
  const float s = 30.0f;
  const float height = label_height_mm("A MUCH LONGER LABEL", s);
  EXPECT_LT(height, kLabelMaxHeight * s);
  EXPECT_GT(height, 0.0f);
  EXPECT_LE(render::label_width_mm("A MUCH LONGER LABEL", height), s * (1.0f - 2.0f * kIconMargin));
  EXPECT_FLOAT_EQ(label_height_mm("", s), kLabelMaxHeight * s);
}

TEST(MenuIconDrawables, BackgroundLitAndFrameShownOnlyWhenCurrent) {
  MenuIcon icon = make_icon("snap");
  icon.colour = kPalette.panel;
  EXPECT_EQ(icon_background(icon).color, kPalette.panel);
  EXPECT_FALSE(icon_frame(icon).visible);
  icon.highlighted = true;
  EXPECT_EQ(icon_background(icon).color, kPalette.panel_lit);
  EXPECT_TRUE(icon_frame(icon).visible);
  for (const render::MeshDrawable& m : {icon_background(icon), icon_frame(icon)}) {
    EXPECT_EQ(m.layer, render::DrawLayer::Overlay);
    EXPECT_EQ(m.material, render::Material::Unlit);
  }
  // The frame lies outside the square, so the two never overlap (their draw order does not matter).
  const float half = 0.5f * static_cast<float>(icon.size_mm);
  for (const glm::vec3& p : icon_frame(icon).positions_mm)
    EXPECT_GE(std::max(std::abs(p.y - float(icon.centre_mm.y)), std::abs(p.z - float(icon.centre_mm.z))), half - 1e-4f);
}

TEST(MenuViewIcons, TogglesSwitchTheViewCuesWithoutADocumentCommand) {
  struct Case {
    const char* action;
    bool workbench::Workbench::ViewCues::*cue;
  };
  for (const Case& k : {Case{"view.grid", &workbench::Workbench::ViewCues::floor_grid},
                        Case{"view.shadow", &workbench::Workbench::ViewCues::pen_shadow},
                        Case{"view.mirror_plane", &workbench::Workbench::ViewCues::mirror_plane},
                        Case{"view.zebra", &workbench::Workbench::ViewCues::zebra}}) {
    SCOPED_TRACE(k.action);
    workbench::Workbench bench;
    workbench::CommandOutbox outbox;
    const MenuIcon icon = make_icon(k.action);
    const bool before = bench.view.*k.cue;
    EXPECT_EQ(workbench::icon_is_current(icon, bench), before);
    ASSERT_TRUE(workbench::apply_menu_action(icon, bench, outbox));
    EXPECT_EQ(bench.view.*k.cue, !before);
    EXPECT_EQ(workbench::icon_is_current(icon, bench), !before);
    ASSERT_TRUE(workbench::apply_menu_action(icon, bench, outbox));
    EXPECT_EQ(bench.view.*k.cue, before);
    EXPECT_EQ(workbench::icon_is_current(icon, bench), before);
    EXPECT_TRUE(outbox.requests.empty());
    // Only its own cue changed.
    workbench::Workbench other;
    other.view.*k.cue = bench.view.*k.cue;
    EXPECT_TRUE(other.view == bench.view);
  }
}

TEST(MenuViewIcons, ZebraDensityCyclesThroughItsSteps) {
  workbench::Workbench bench;
  workbench::CommandOutbox outbox;
  const MenuIcon icon = make_icon("view.zebra_density");
  ASSERT_DOUBLE_EQ(bench.view.zebra_stripes, 14.0);
  std::vector<double> seen;
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(workbench::apply_menu_action(icon, bench, outbox));
    seen.push_back(bench.view.zebra_stripes);
  }
  EXPECT_EQ(seen, (std::vector<double>{24.0, 8.0, 14.0, 24.0}));
  EXPECT_TRUE(outbox.requests.empty());
  EXPECT_FALSE(workbench::icon_is_current(icon, bench));        // a cycle, not a toggle
  EXPECT_DOUBLE_EQ(workbench::next_zebra_stripes(10.0), 14.0);  // between steps: the next one up
  EXPECT_DOUBLE_EQ(workbench::next_zebra_stripes(40.0), 8.0);
  EXPECT_DOUBLE_EQ(workbench::next_zebra_stripes(0.0), 8.0);
}

TEST(MenuHighlight, EveryToggleAndCurrentSettingIsCurrentAndCommandsNever) {
  workbench::Workbench bench;
  workbench::LayerState layers;
  layers.layers = {{7, "Layer 1", true, false}};
  layers.active = 7;
  const workbench::Workspace workspace;
  workbench::ArmedSurfaceFunction armed;
  auto current = [&](const MenuIcon& icon) {
    return workbench::icon_is_current(icon, bench, layers, workspace, armed);
  };

  EXPECT_FALSE(current(make_icon("mirror")));
  bench.mirror = true;
  EXPECT_TRUE(current(make_icon("mirror")));
  EXPECT_FALSE(current(make_icon("snap")));
  bench.snapping = true;
  EXPECT_TRUE(current(make_icon("snap")));
  EXPECT_FALSE(current(make_icon("layer.hide")));
  EXPECT_FALSE(current(make_icon("layer.lock")));
  layers.layers[0].visible = false;
  layers.layers[0].locked = true;
  EXPECT_TRUE(current(make_icon("layer.hide")));
  EXPECT_TRUE(current(make_icon("layer.lock")));
  layers.active = 0;  // no active layer
  EXPECT_FALSE(current(make_icon("layer.hide")));
  EXPECT_FALSE(current(make_icon("surface", "ruled")));
  armed.function = "ruled";
  EXPECT_TRUE(current(make_icon("surface", "ruled")));
  EXPECT_FALSE(current(make_icon("surface", "coons")));
  EXPECT_TRUE(current(make_icon("tool", "line")));
  EXPECT_TRUE(current(make_icon("width", 2.0)));
  EXPECT_TRUE(current(make_icon("colour", {0.1, 0.1, 0.1, 1.0})));
  EXPECT_TRUE(current(make_icon("workspace.scale", 1.0)));
  EXPECT_FALSE(current(make_icon("workspace.scale", 0.5)));
  for (const char* command : {"layer.new", "layer.next", "mirror.unlink", "object.to_layer", "guides.car",
                              "view.frame_all", "view.reset", "history.previous", "history.next", "colour.hue"})
    EXPECT_FALSE(current(make_icon(command))) << command;
}

// --- in the world the tools run in -----------------------------------------------

struct World : test::ToolWorld {
  void click(glm::dvec3 p) {
    pen(p, true);
    pen(p, false);
    for (int i = 0; i < 3; ++i) pen(p, false);
  }
  ecs::Entity icon_entity(const std::string& label) {
    ecs::Entity found;
    registry.view<const MenuIcon>().each([&](ecs::Entity e, const MenuIcon& i) {
      if (i.label == label) found = e;
    });
    SPATIAL_ASSERT(!found.is_null(), "no menu icon " + label);
    return found;
  }
  const MenuIcon& icon(const std::string& label) { return *registry.try_get<MenuIcon>(icon_entity(label)); }
  // The icon's highlight frame (its part 0).
  const render::MeshDrawable* frame_of(const std::string& label) {
    const ecs::Entity icon = icon_entity(label);
    const render::MeshDrawable* frame = nullptr;
    registry.view<const MenuIconPart, const render::MeshDrawable>().each(
        [&](const MenuIconPart& part, const render::MeshDrawable& m) {
          if (part.icon == icon && part.index == 0) frame = &m;
        });
    return frame;
  }
};

TEST(MenuInTheWorld, EveryIconHasItsDrawablesInTheOverlayLayer) {
  World w;
  for (int i = 0; i < 3; ++i) w.pen({0, 0, 0}, false);
  std::size_t icons = 0, dot_sets = 0;
  w.registry.view<const MenuIcon>().each([&](ecs::Entity e, const MenuIcon& icon) {
    SCOPED_TRACE(icon.label);
    ++icons;
    const auto* mesh = w.registry.try_get<render::MeshDrawable>(e);
    const auto* label = w.registry.try_get<render::LabelDrawable>(e);
    const auto* line = w.registry.try_get<render::LineDrawable>(e);
    ASSERT_TRUE(mesh && label && line);
    EXPECT_EQ(mesh->layer, render::DrawLayer::Overlay);
    EXPECT_EQ(label->layer, render::DrawLayer::Overlay);
    EXPECT_EQ(line->layer, render::DrawLayer::Overlay);
    EXPECT_FALSE(line->points_mm.empty());
    dot_sets += icon_glyph(icon, glyph_box(icon)).dots.size();
  });
  std::size_t parts = 0, shown_dots = 0;
  w.registry.view<const MenuIconPart>().each([&](ecs::Entity e, const MenuIconPart& part) {
    ++parts;
    if (part.index == 0) {
      const auto* frame = w.registry.try_get<render::MeshDrawable>(e);
      ASSERT_NE(frame, nullptr);
      EXPECT_EQ(frame->layer, render::DrawLayer::Overlay);
    } else {
      const auto* dots = w.registry.try_get<render::PointsDrawable>(e);
      ASSERT_NE(dots, nullptr);
      EXPECT_EQ(dots->layer, render::DrawLayer::Overlay);
      ++shown_dots;
    }
    EXPECT_EQ(w.registry.try_get<render::LineDrawable>(e), nullptr);  // lines stay on the icons' entities
  });
  std::size_t listed = 0;
  for (const auto& row : default_icons()) listed += row.size();
  EXPECT_EQ(icons, listed);  // 50 of the menu's own, and one per pen tool past the built-in four
  EXPECT_EQ(icons, 46u + workbench::pen_tools().size());
  EXPECT_EQ(parts, icons + dot_sets);
  EXPECT_EQ(shown_dots, dot_sets);
}

TEST(MenuInTheWorld, ClickingAViewIconTogglesItsCueAndItsHighlight) {
  World w;
  for (int i = 0; i < 3; ++i) w.pen({0, 0, 0}, false);
  ASSERT_TRUE(w.bench().view.floor_grid);
  EXPECT_TRUE(w.icon("GRID").highlighted);
  ASSERT_NE(w.frame_of("GRID"), nullptr);
  EXPECT_TRUE(w.frame_of("GRID")->visible);
  const std::size_t steps = w.session.editor().history().size();
  w.click(w.icon("GRID").centre_mm);
  EXPECT_FALSE(w.bench().view.floor_grid);
  EXPECT_FALSE(w.icon("GRID").highlighted);
  EXPECT_FALSE(w.frame_of("GRID")->visible);
  EXPECT_EQ(w.registry.try_get<render::MeshDrawable>(w.icon_entity("GRID"))->color, kPalette.panel);
  w.click(w.icon("ZEBRA").centre_mm);
  EXPECT_TRUE(w.bench().view.zebra);
  EXPECT_TRUE(w.icon("ZEBRA").highlighted);
  EXPECT_EQ(w.registry.try_get<render::MeshDrawable>(w.icon_entity("ZEBRA"))->color, kPalette.panel_lit);
  w.click(w.icon("STRIPES").centre_mm);
  EXPECT_DOUBLE_EQ(w.bench().view.zebra_stripes, 24.0);
  EXPECT_EQ(w.session.editor().history().size(), steps);  // view settings are not document commands
  EXPECT_TRUE(w.errors.empty());
}

TEST(MenuInTheWorld, TheArmedSurfaceFunctionIsHighlighted) {
  World w;
  for (int i = 0; i < 3; ++i) w.pen({0, 0, 0}, false);
  EXPECT_FALSE(w.icon("RULED").highlighted);
  w.click(w.icon("RULED").centre_mm);
  EXPECT_TRUE(w.icon("RULED").highlighted);
  EXPECT_TRUE(w.frame_of("RULED")->visible);
  EXPECT_FALSE(w.icon("COONS").highlighted);
  w.click(w.icon("COONS").centre_mm);
  EXPECT_TRUE(w.icon("COONS").highlighted);
  EXPECT_FALSE(w.icon("RULED").highlighted);
}

TEST(MenuInTheWorld, IdleFramesChangeNoMenuDrawable) {
  World w;
  for (int i = 0; i < 4; ++i) w.pen({0, 0, 0}, false);
  auto revisions = [&] {  // of every menu drawable: the icons' and their parts'
    std::uint64_t sum = 0;
    auto add = [&](ecs::Entity e) {
      if (const auto* m = w.registry.try_get<render::MeshDrawable>(e)) sum += m->revision;
      if (const auto* d = w.registry.try_get<render::PointsDrawable>(e)) sum += d->revision;
      if (const auto* l = w.registry.try_get<render::LineDrawable>(e)) sum += l->revision;
      if (const auto* l = w.registry.try_get<render::LabelDrawable>(e)) sum += l->revision;
    };
    w.registry.view<const MenuIcon>().each([&](ecs::Entity e, const MenuIcon&) { add(e); });
    w.registry.view<const MenuIconPart>().each([&](ecs::Entity e, const MenuIconPart&) { add(e); });
    return sum;
  };
  const std::uint64_t before = revisions();
  for (int i = 0; i < 5; ++i) w.pen({0, 0, 0}, false);
  EXPECT_EQ(revisions(), before);
}

}  // namespace
}  // namespace spatial::tools::menu
