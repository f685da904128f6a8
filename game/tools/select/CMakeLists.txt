spatial_tool(game_tool_select
  SOURCES select.cpp
  DEPS game_core game_workbench game_gesture engine_input)
