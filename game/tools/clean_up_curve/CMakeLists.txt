spatial_tool(game_tool_clean_up_curve
  SOURCES clean_up_curve.cpp
  DEPS game_core game_workbench)
