spatial_tool(game_tool_section_cut
  SOURCES section_cut.cpp
  DEPS game_core game_workbench engine_input engine_render
  TESTS section_cut_test.cpp)
