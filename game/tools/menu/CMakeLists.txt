spatial_tool(game_tool_menu
  SOURCES menu.cpp menu_glyphs.cpp icon_drawables.cpp
  DEPS game_core game_workbench engine_input)
