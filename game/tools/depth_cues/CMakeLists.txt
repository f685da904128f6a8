spatial_tool(game_tool_depth_cues
  SOURCES depth_cues.cpp
  DEPS game_core game_workbench engine_input)
