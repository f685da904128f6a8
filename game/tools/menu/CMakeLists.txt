spatial_tool(game_tool_menu
  SOURCES menu.cpp
  DEPS game_core game_workbench engine_input)
