spatial_tool(game_tool_pen_cursor
  SOURCES pen_cursor.cpp
  DEPS game_core game_workbench engine_input)
