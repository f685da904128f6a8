spatial_tool(game_tool_command_switch
  SOURCES command_switch.cpp
  DEPS game_core game_workbench game_switching engine_input)
