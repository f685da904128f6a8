spatial_tool(game_tool_pen_trail
  SOURCES pen_trail.cpp
  DEPS game_core engine_input)
