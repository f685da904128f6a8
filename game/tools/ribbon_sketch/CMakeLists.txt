spatial_tool(game_tool_ribbon_sketch
  SOURCES ribbon_sketch.cpp
  DEPS game_core game_workbench engine_input engine_geom engine_render)
