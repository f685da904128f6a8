spatial_tool(game_tool_tape_line
  SOURCES tape_line.cpp
  DEPS game_core game_workbench engine_input engine_geom
  TESTS tape_line_test.cpp)
