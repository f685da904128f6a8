spatial_tool(game_tool_surface_build
  SOURCES surface_build.cpp
  DEPS game_core game_workbench)
