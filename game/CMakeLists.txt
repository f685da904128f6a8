# game/: the sketch application built on the engine.
spatial_module(game_core
  SOURCES core/tool_registry.cpp
  DEPS engine_frame)

# The registration phase: raw tracker readings to screen-frame state (calib/).
spatial_module(game_registration
  SOURCES registration/registration_system.cpp
  DEPS engine_frame engine_input calib)

# Clean Up drag gestures (move, copy, delete) and their data generator.
spatial_module(game_gesture
  SOURCES gesture/gesture_classifier.cpp gesture/gesture_generator.cpp gesture/drag_gesture_system.cpp
  DEPS engine_input engine_frame)
spatial_module(game_gesture_cli
  SOURCES gesture/gesture_commands.cpp
  DEPS game_gesture engine_cli
  PRIVATE_DEPS CLI11::CLI11)

# Mode and tool switching by where the designer clicks.
spatial_module(game_switching
  SOURCES switching/command_switcher.cpp
  DEPS engine_input)

# The design document: model, commands, history, files (docs/ARCHITECTURE.md).
# Its commands register themselves: link it with spatial_link_whole.
spatial_module(game_document
  SOURCES document/document.cpp document/object_fields.cpp document/object_kind.cpp document/builtin_kinds.cpp document/history.cpp document/editor.cpp document/builtin_commands.cpp document/ribbon_cage.cpp
          document/document_file.cpp document/journal.cpp document/edit_script.cpp document/iges_export.cpp document/obj_export.cpp
          document/gltf_export.cpp document/guide_import.cpp
          document/store/value_codec.cpp document/store/document_store.cpp document/store/wal_syncer.cpp document/document_open.cpp
          document/command_params.cpp document/compound_command.cpp
  DEPS engine_ecs engine_geom nlohmann_json::nlohmann_json
  PRIVATE_DEPS TinyGLTF::TinyGLTF SQLite::SQLite3)
spatial_module(game_document_cli
  SOURCES document/document_commands.cpp document/history_command.cpp document/commands_command.cpp
  DEPS engine_cli
  PRIVATE_DEPS CLI11::CLI11)
# Whole-archive, so the self-registering commands come along.
target_link_libraries(game_document_cli PUBLIC "$<LINK_LIBRARY:WHOLE_ARCHIVE,game_document>")

# How the document looks: drawables for its objects, and `spatial-sketch render`.
spatial_module(game_view
  SOURCES view/document_drawables.cpp view/builtin_drawables.cpp view/framing.cpp view/floor_grid.cpp
  DEPS engine_render)
target_link_libraries(game_view PUBLIC "$<LINK_LIBRARY:WHOLE_ARCHIVE,game_document>")
spatial_module(game_view_cli
  SOURCES view/render_command.cpp
  DEPS game_view engine_cli
  PRIVATE_DEPS CLI11::CLI11)

# What the tools share: the workbench (choices), the command queue, the session, previews.
spatial_module(game_workbench
  SOURCES workbench/workbench.cpp workbench/session.cpp workbench/pen_tools.cpp workbench/workbench_state.cpp workbench/picking.cpp workbench/menu.cpp
          workbench/guides.cpp
  DEPS game_view game_switching engine_frame engine_render)

# Every folder under tools/ with a CMakeLists.txt is a tool: adding one needs
# no edit here.
file(GLOB tool_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tools/*)
list(SORT tool_dirs)
foreach(dir ${tool_dirs})
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()

# Plugins: tools built outside the tree, loaded at start (plugins/plugin_loader.h).
# The fingerprint a plugin must match is made from the headers at build time.
file(GLOB_RECURSE spatial_api_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/engine/*.h ${PROJECT_SOURCE_DIR}/game/*.h)
string(REGEX MATCH "^[0-9]+" spatial_compiler_major "${CMAKE_CXX_COMPILER_VERSION}")
set(spatial_fingerprint_header ${PROJECT_BINARY_DIR}/generated/spatial/plugin_fingerprint.h)
add_custom_command(OUTPUT ${spatial_fingerprint_header}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${spatial_fingerprint_header}
          -DCOMPILER=${CMAKE_CXX_COMPILER_ID}-${spatial_compiler_major} -P ${CMAKE_CURRENT_SOURCE_DIR}/plugins/fingerprint.cmake
  DEPENDS ${spatial_api_headers} ${CMAKE_CURRENT_SOURCE_DIR}/plugins/fingerprint.cmake
  COMMENT "The plugin fingerprint of the engine and game headers")
spatial_module(game_plugins
  SOURCES plugins/plugin_loader.cpp ${spatial_fingerprint_header}
  DEPS game_workbench game_core
  PRIVATE_DEPS ${CMAKE_DL_LIBS})

spatial_module(game_app
  SOURCES app/scripted_pen.cpp app/smoke_command.cpp app/replay_command.cpp app/track_command.cpp
          app/run_command.cpp app/hud.cpp
  DEPS game_core engine_input engine_cli game_registration game_gesture game_workbench engine_render game_plugins
  PRIVATE_DEPS CLI11::CLI11 glfw)

spatial_executable(spatial-sketch
  SOURCES app/main.cpp
  DEPS engine_cli
  WHOLE game_app engine_geom_cli game_gesture_cli game_document_cli game_view_cli)
spatial_link_all_tools(spatial-sketch)
# Plugins resolve the engine's and the tools' symbols against the executable.
set_target_properties(spatial-sketch PROPERTIES ENABLE_EXPORTS ON)
