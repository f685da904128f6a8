spatial_tool(game_tool_line_sketch
  SOURCES line_sketch.cpp
  DEPS game_core game_workbench engine_input engine_geom)
