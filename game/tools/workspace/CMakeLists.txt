spatial_tool(game_tool_workspace
  SOURCES workspace.cpp
  DEPS game_core game_workbench engine_input)
