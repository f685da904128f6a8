spatial_tool(game_tool_eraser
  SOURCES eraser.cpp
  DEPS game_core game_workbench engine_input)
