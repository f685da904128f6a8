# Tests mirror the source tree: engine/ecs/registry.cpp -> tests/engine/ecs/registry_test.cpp.
# Labels: unit, gpu, golden, e2e. Every test has a timeout.
find_package(GTest REQUIRED)
include(GoogleTest)

# spatial_test(NAME SOURCES ... DEPS ... [LABELS ...] [WHOLE ...] [TIMEOUT s])
function(spatial_test name)
  cmake_parse_arguments(ARG "" "TIMEOUT;ENVIRONMENT" "SOURCES;DEPS;LABELS;WHOLE" ${ARGN})
  if(NOT ARG_LABELS)
    set(ARG_LABELS unit)
  endif()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 120)
  endif()
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} GTest::gtest GTest::gtest_main GTest::gmock
                                        spatial::warnings spatial::sanitizers)
  if(ARG_WHOLE)
    spatial_link_whole(${name} ${ARG_WHOLE})
  endif()
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(${name}
    DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT ${ARG_TIMEOUT} ENVIRONMENT "${ARG_ENVIRONMENT}")
endfunction()

spatial_test(engine_core_test
  SOURCES engine/core/result_test.cpp engine/core/type_name_test.cpp
  DEPS engine_core)

spatial_test(engine_ecs_test
  SOURCES engine/ecs/sparse_set_test.cpp engine/ecs/registry_test.cpp engine/ecs/view_test.cpp
          engine/ecs/command_buffer_test.cpp engine/ecs/observer_hazards_test.cpp
  DEPS engine_ecs engine_frame)

spatial_test(engine_frame_test
  SOURCES engine/frame/frame_graph_test.cpp engine/frame/worker_pool_test.cpp
  DEPS engine_frame nlohmann_json::nlohmann_json)

spatial_test(game_tools_pen_trail_test
  SOURCES game/tools/pen_trail/pen_trail_test.cpp
  DEPS game_core engine_input
  WHOLE game_tool_pen_trail)

# End-to-end checks of the command-line programs.
add_test(NAME e2e.cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/cli_test.sh
         $<TARGET_FILE:spatial-sketch> $<TARGET_FILE:spatial-calib> ${CMAKE_CURRENT_BINARY_DIR}/e2e_cli)
set_tests_properties(e2e.cli PROPERTIES LABELS e2e TIMEOUT 120)

if(SPATIAL_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

# The typed frame::Context refuses undeclared access at compile time: each case
# compiles a small file and expects the static_assert's message; CHECK_OK makes
# sure the file itself is fine.
set(compile_check_src ${CMAKE_CURRENT_SOURCE_DIR}/engine/frame/compile_checks/undeclared_access.cpp)
set(compile_check_flags -std=c++20 -fsyntax-only -I${PROJECT_SOURCE_DIR} -I${PROJECT_BINARY_DIR}/generated)
add_test(NAME engine.frame.compile_check.ok
         COMMAND ${CMAKE_CXX_COMPILER} ${compile_check_flags} -DCHECK_OK ${compile_check_src})
foreach(case_and_message
    "WRITE_OF_READ_ONLY|write access to a type the system does not list in Writes"
    "UNDECLARED_READ|read access to a type the system lists in neither Reads nor Writes"
    "UNDECLARED_EMPLACE|emplace<T>: the system must list T in Writes")
  string(REPLACE "|" ";" parts "${case_and_message}")
  list(GET parts 0 check_case)
  list(GET parts 1 check_message)
  string(TOLOWER ${check_case} check_name)
  add_test(NAME engine.frame.compile_check.${check_name}
           COMMAND ${CMAKE_CXX_COMPILER} ${compile_check_flags} -DCHECK_${check_case} ${compile_check_src})
  set_tests_properties(engine.frame.compile_check.${check_name} PROPERTIES PASS_REGULAR_EXPRESSION "${check_message}")
endforeach()
set_tests_properties(engine.frame.compile_check.ok engine.frame.compile_check.write_of_read_only
  engine.frame.compile_check.undeclared_read engine.frame.compile_check.undeclared_emplace
  PROPERTIES LABELS unit TIMEOUT 120)

spatial_test(engine_geom_test
  SOURCES engine/geom/basis_test.cpp engine/geom/nurbs_curve_test.cpp engine/geom/nurbs_surface_test.cpp
          engine/geom/fit_test.cpp engine/geom/surface_construct_test.cpp engine/geom/surface_orientation_test.cpp
          engine/geom/tessellate_test.cpp engine/geom/subdivision_surface_test.cpp
  DEPS engine_geom)

add_test(NAME e2e.nurbs_eval COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/nurbs_eval_test.sh
         $<TARGET_FILE:spatial-sketch> ${CMAKE_CURRENT_SOURCE_DIR}/e2e/nurbs_eval ${CMAKE_CURRENT_BINARY_DIR}/e2e_nurbs_eval)
set_tests_properties(e2e.nurbs_eval PROPERTIES LABELS e2e TIMEOUT 120)

# Cross-checks against OpenCASCADE (a test-only reference; scripts/common.sh installs it).
include(${CMAKE_CURRENT_SOURCE_DIR}/reference/occt.cmake)
if(TARGET spatial::reference_occt)
  spatial_test(engine_geom_occt_reference_test
    SOURCES engine/geom/occt_reference_test.cpp
    DEPS engine_geom spatial::reference_occt)
else()
  message(FATAL_ERROR "OpenCASCADE (libocct-modeling-data-dev) is missing: it is the kernel's test reference; run scripts/test.sh to install it")
endif()

spatial_test(calib_test
  SOURCES calib/correction_test.cpp calib/simulator_test.cpp calib/registration_test.cpp
          calib/calibration_file_test.cpp
  DEPS calib
  TIMEOUT 300)

add_test(NAME e2e.calib_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/calib_cli_test.sh
         $<TARGET_FILE:spatial-calib> ${CMAKE_CURRENT_BINARY_DIR}/e2e_calib_cli)
set_tests_properties(e2e.calib_cli PROPERTIES LABELS e2e TIMEOUT 300)

spatial_test(game_registration_test
  SOURCES game/registration/registration_system_test.cpp
  DEPS game_registration)

spatial_test(engine_input_test
  SOURCES engine/input/trace_test.cpp engine/input/sample_guard_test.cpp engine/input/dtrack_test.cpp
          engine/input/nav_device_test.cpp engine/input/trace_replay_test.cpp engine/input/tracker_source_test.cpp
  DEPS engine_input)

spatial_test(game_gesture_test
  SOURCES game/gesture/gesture_classifier_test.cpp
  DEPS game_gesture)

add_test(NAME e2e.gesture_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/gesture_cli_test.sh
         $<TARGET_FILE:spatial-sketch> ${CMAKE_CURRENT_BINARY_DIR}/e2e_gesture_cli)
set_tests_properties(e2e.gesture_cli PROPERTIES LABELS e2e TIMEOUT 120)

spatial_test(game_switching_test
  SOURCES game/switching/command_switcher_test.cpp
  DEPS game_switching)

spatial_test(game_input_chain_test
  SOURCES game/input/input_chain_test.cpp
  DEPS game_registration game_gesture game_core
  WHOLE game_tool_pen_trail)

spatial_test(game_document_test
  SOURCES game/document/document_test.cpp game/document/journal_test.cpp game/document/gltf_export_test.cpp
          game/document/hostile_document_test.cpp
          game/document/builtin_commands_bounds_test.cpp game/document/export_budget_test.cpp
          game/document/history_alternatives_test.cpp game/document/document_store_test.cpp
          game/document/history_compact_test.cpp game/document/command_params_test.cpp
  DEPS TinyGLTF::TinyGLTF SQLite::SQLite3
  WHOLE game_document
  TIMEOUT 300)
target_compile_definitions(game_document_test PRIVATE SPATIAL_DOCUMENT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/game/document/data")

spatial_test(game_document_guide_import_test
  SOURCES game/document/guide_import_test.cpp
  WHOLE game_document)

spatial_test(game_document_iges_test
  SOURCES game/document/iges_export_test.cpp
  DEPS spatial::reference_occt_iges
  WHOLE game_document
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan_occt.supp")

add_test(NAME e2e.document_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/document_cli_test.sh
         $<TARGET_FILE:spatial-sketch> ${CMAKE_CURRENT_SOURCE_DIR}/e2e/document ${CMAKE_CURRENT_BINARY_DIR}/e2e_document_cli)
set_tests_properties(e2e.document_cli PROPERTIES LABELS e2e TIMEOUT 120)
add_test(NAME e2e.history_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/history_cli_test.sh
         $<TARGET_FILE:spatial-sketch> ${CMAKE_CURRENT_BINARY_DIR}/e2e_history_cli)
set_tests_properties(e2e.history_cli PROPERTIES LABELS e2e TIMEOUT 120)

# The libFuzzer targets (tests/fuzz/NAME/): a project of their own built with
# clang 14 and ASan/UBSan through ExternalProject, so they have real header
# dependencies and share their compiled modules. Each runs under ctest from
# its seed corpus for a fixed number of inputs (seed 1, so a run is
# reproducible; fuzz longer by hand with -max_total_time, see docs/ARCHITECTURE.md, Errors).
# scripts/common.sh installs clang-14 and libfuzzer-14-dev; without them the
# configure step stops here.
find_program(SPATIAL_CLANGXX NAMES clang++-14 REQUIRED)
include(ExternalProject)
set(SPATIAL_FUZZ_BUILD ${CMAKE_BINARY_DIR}/fuzz)
ExternalProject_Add(fuzzers
  SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR}/fuzz
  BINARY_DIR ${SPATIAL_FUZZ_BUILD}
  CMAKE_GENERATOR Ninja
  CMAKE_ARGS -DCMAKE_CXX_COMPILER=${SPATIAL_CLANGXX} -DCMAKE_BUILD_TYPE=RelWithDebInfo
             -DSPATIAL_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DSPATIAL_GENERATED_DIR=${PROJECT_BINARY_DIR}/generated
  INSTALL_COMMAND ""
  BUILD_ALWAYS ON)
file(GLOB fuzz_folders LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/*)
foreach(folder IN LISTS fuzz_folders)
  if(NOT EXISTS ${folder}/CMakeLists.txt)
    continue()
  endif()
  get_filename_component(fuzz_name ${folder} NAME)
  set(fuzz_runs 20000)
  if(EXISTS ${folder}/runs.txt)
    file(STRINGS ${folder}/runs.txt fuzz_runs LIMIT_COUNT 1)
  endif()
  # libFuzzer writes new inputs into its first corpus folder: a fresh one in the
  # build tree each run; the seeds in the source tree are only read.
  add_test(NAME fuzz.${fuzz_name}
           COMMAND bash -c "rm -rf \"$1\" && mkdir -p \"$1\" && cd \"$1\" && ASAN_OPTIONS=detect_leaks=0 \"$2\" -seed=1 -runs=$4 -timeout=30 -rss_limit_mb=2048 \"$1\" \"$3\""
                   fuzz ${SPATIAL_FUZZ_BUILD}/corpus_run/${fuzz_name} ${SPATIAL_FUZZ_BUILD}/bin/${fuzz_name}_fuzz
                   ${folder}/corpus ${fuzz_runs})
  set_tests_properties(fuzz.${fuzz_name} PROPERTIES LABELS "unit;fuzz" TIMEOUT 180)
endforeach()

# Under the sanitizers, LeakSanitizer reports allocations of the Vulkan driver
# and layers (Mesa's llvmpipe, LLVM's JIT, the validation layer), which are
# unloaded at vkDestroyInstance so their frames read "<unknown module>" and
# cannot be suppressed by name; our own code shows no leaks (checked with the
# CPU-only tests). Tests that drive a Vulkan device run without leak detection
# there; every other sanitizer check stays on.
set(SPATIAL_GPU_TEST_ENV "")
if(SPATIAL_SANITIZE)
  set(SPATIAL_GPU_TEST_ENV "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
endif()

# engine/gpu and engine/render: bookkeeping and projection without a device ("unit"),
# rendering on a Vulkan device (lavapipe in CI) under validation ("golden").
spatial_test(engine_gpu_test
  SOURCES engine/gpu/gpu_bookkeeping_test.cpp
  DEPS engine_gpu)
spatial_test(engine_render_test
  SOURCES engine/render/stereo_projection_test.cpp engine/render/render_graph_test.cpp
          engine/render/geometry_store_test.cpp
  DEPS engine_render)
spatial_test(engine_render_golden_test
  SOURCES engine/render/golden_test.cpp engine/render/test_scenes.cpp
  DEPS engine_render
  LABELS golden gpu
  TIMEOUT 300
  ENVIRONMENT "${SPATIAL_GPU_TEST_ENV}")
# Where the goldens are and where actual/diff images go (the environment variables
# SPATIAL_GOLDEN_DIR / SPATIAL_GOLDEN_OUT override them).
target_compile_definitions(engine_render_golden_test PRIVATE
  SPATIAL_GOLDEN_DIR_DEFAULT="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SPATIAL_GOLDEN_OUT_DEFAULT="${CMAKE_CURRENT_BINARY_DIR}/golden_actual")

# Window mode: run under its own Xvfb display (xvfb-run -a picks a free one, 24-bit).
add_executable(engine_render_window_test engine/render/window_test.cpp engine/render/test_scenes.cpp)
target_include_directories(engine_render_window_test PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
target_link_libraries(engine_render_window_test PRIVATE engine_render glfw GTest::gtest GTest::gtest_main
                      spatial::warnings spatial::sanitizers)
target_compile_definitions(engine_render_window_test PRIVATE SPATIAL_WINDOW_OUT="${CMAKE_CURRENT_BINARY_DIR}")
set_target_properties(engine_render_window_test PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME engine.render.window
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1024x768x24" $<TARGET_FILE:engine_render_window_test>)
set_tests_properties(engine.render.window PROPERTIES LABELS "golden;gpu;window" TIMEOUT 300 ENVIRONMENT "${SPATIAL_GPU_TEST_ENV}")

add_test(NAME e2e.render_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/render_cli_test.sh
         $<TARGET_FILE:spatial-sketch> ${CMAKE_CURRENT_SOURCE_DIR}/e2e/document ${CMAKE_CURRENT_BINARY_DIR}/e2e_render_cli)
set_tests_properties(e2e.render_cli PROPERTIES LABELS "e2e;gpu" TIMEOUT 300 ENVIRONMENT "${SPATIAL_GPU_TEST_ENV}")

# The plugin loader's checks on foreign files and other builds' records (nothing loaded).
spatial_test(game_plugins_test
  SOURCES game/plugins/plugin_loader_test.cpp
  DEPS game_plugins)

# Tools include only the tool API (engine, game/workbench without the Session, ...), never the application.
add_test(NAME tools.boundary COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/tool_boundary_test.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(tools.boundary PROPERTIES LABELS unit TIMEOUT 60)

# ThreadSanitizer over the ECS and the frame graph, in a build tree of its own
# (tests/sanitizers/tsan_test.sh; `cmake --preset tsan` for the rest).
if(NOT SPATIAL_SANITIZE AND NOT SPATIAL_SANITIZE_THREAD)
  add_test(NAME tsan.frame_graph COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/tsan_test.sh
           ${PROJECT_SOURCE_DIR} ${CMAKE_BINARY_DIR}/tsan)
  set_tests_properties(tsan.frame_graph PROPERTIES LABELS "tsan" TIMEOUT 1500)
endif()

# The Rough Sketch tools, driven through the workbench (and once through a replayed trace).
spatial_test(game_tools_sketch_test
  SOURCES game/tools/sketch/sketch_tools_test.cpp
  DEPS game_workbench game_core game_registration engine_input game_gesture)
spatial_link_all_tools(game_tools_sketch_test)

# The floating menu: glyphs, labels, the view icons, highlights, the palette and the custom colour;
# picking along the view ray at the desktop (plain functions and the tools' world).
spatial_test(game_tools_menu_test
  SOURCES game/tools/menu/menu_test.cpp game/tools/menu/view_ray_picking_test.cpp
  DEPS game_workbench game_core game_registration engine_input)
spatial_link_all_tools(game_tools_menu_test)

# The designer's choices saved with the document (plain functions).
spatial_test(game_workbench_state_test
  SOURCES game/workbench/workbench_state_test.cpp
  DEPS game_workbench)
spatial_link_all_tools(game_workbench_state_test)  # the pen tools a saved "tool" may name

# The application's HUD (plain functions).
spatial_test(game_app_hud_test
  SOURCES game/app/hud_test.cpp
  DEPS game_app)

# The depth cues and the picture framing (plain functions).
spatial_test(game_view_framing_test
  SOURCES game/view/framing_test.cpp
  DEPS game_view)

# The document's drawables within the tessellation budget (the commands linked whole).
spatial_test(game_view_document_drawables_test
  SOURCES game/view/document_drawables_test.cpp
  DEPS game_view
  WHOLE game_document)

# A new object kind from one file: stored, moved, exported, drawn (object_kind.h, object_drawables.h).
spatial_test(game_object_kind_test
  SOURCES game/view/object_kind_test.cpp
  DEPS game_view SQLite::SQLite3
  WHOLE game_document)

# The Clean Up tools: command switching, curves by clicks, select and drag gestures.
spatial_test(game_tools_clean_up_test
  SOURCES game/tools/clean_up/clean_up_tools_test.cpp game/tools/history_session_test.cpp
  DEPS game_workbench game_core game_gesture game_registration engine_input)
spatial_link_all_tools(game_tools_clean_up_test)
target_compile_definitions(game_tools_clean_up_test PRIVATE SPATIAL_ASSETS_DIR="${PROJECT_SOURCE_DIR}/assets")

# Each tool's own tests (spatial_tool(... TESTS ...) in game/tools/<tool>/), through the tools' world.
get_property(tool_tests GLOBAL PROPERTY SPATIAL_TOOL_TESTS)
foreach(tool ${tool_tests})
  get_property(sources GLOBAL PROPERTY SPATIAL_TOOL_TESTS_${tool})
  spatial_test(${tool}_test
    SOURCES ${sources}
    DEPS game_workbench game_core game_registration engine_input)
  spatial_link_all_tools(${tool}_test)
endforeach()

# The tools' golden image (the renderer's fixture, every tool linked).
spatial_test(game_tools_golden_test
  SOURCES game/tools/tools_golden_test.cpp engine/render/test_scenes.cpp
  DEPS game_workbench game_core game_registration engine_render
  LABELS golden gpu
  TIMEOUT 300
  ENVIRONMENT "${SPATIAL_GPU_TEST_ENV}")
spatial_link_all_tools(game_tools_golden_test)
target_compile_definitions(game_tools_golden_test PRIVATE
  SPATIAL_GOLDEN_DIR_DEFAULT="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SPATIAL_GOLDEN_OUT_DEFAULT="${CMAKE_CURRENT_BINARY_DIR}/golden_actual")

add_test(NAME e2e.replay_session COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/replay_session_test.sh
         $<TARGET_FILE:spatial-sketch> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/e2e_replay_session)
set_tests_properties(e2e.replay_session PROPERTIES LABELS "e2e;gpu" TIMEOUT 300 ENVIRONMENT "${SPATIAL_GPU_TEST_ENV}")

# A tool plugin built out of the tree against the installed package (examples/circle_tool), loaded with
# --plugin and from the plugins folder and used through the menu; mismatched and foreign libraries refused.
add_test(NAME e2e.plugin COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/plugin_test.sh
         $<TARGET_FILE:spatial-sketch> ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/e2e_plugin)
set_tests_properties(e2e.plugin PROPERTIES LABELS "e2e;gpu" TIMEOUT 300 ENVIRONMENT "${SPATIAL_GPU_TEST_ENV}")

# OBJ guides through `replay --guide`: refused files fail the replay naming the line; faces of 50k-200k vertices import.
add_test(NAME e2e.guide_import COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/guide_import_test.sh
         $<TARGET_FILE:spatial-sketch> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/e2e_guide_import)
set_tests_properties(e2e.guide_import PROPERTIES LABELS "e2e;gpu" TIMEOUT 300 ENVIRONMENT "${SPATIAL_GPU_TEST_ENV}")

# The demo recording replayed as scripts/demo.sh does, its IGES read back by OpenCASCADE.
spatial_executable(iges-summary SOURCES reference/iges_summary.cpp DEPS spatial::reference_occt_iges)
add_test(NAME e2e.demo_replay COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/demo_replay_test.sh
         $<TARGET_FILE:spatial-sketch> $<TARGET_FILE:iges-summary> ${PROJECT_SOURCE_DIR}
         ${CMAKE_CURRENT_BINARY_DIR}/e2e_demo_replay)
set_tests_properties(e2e.demo_replay PROPERTIES LABELS "e2e;gpu" TIMEOUT 300 ENVIRONMENT
                     "${SPATIAL_GPU_TEST_ENV};LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizers/lsan_occt.supp")

# The tools the demo does not use, from a replayed trace.
add_test(NAME e2e.tools_tour COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/tools_tour_test.sh
         $<TARGET_FILE:spatial-sketch> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/e2e_tools_tour)
set_tests_properties(e2e.tools_tour PROPERTIES LABELS "e2e;gpu" TIMEOUT 300 ENVIRONMENT "${SPATIAL_GPU_TEST_ENV}")

# The desktop fallback driven by X input (xdotool) under Xvfb.
add_test(NAME e2e.desktop COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" bash
         ${CMAKE_CURRENT_SOURCE_DIR}/e2e/desktop_test.sh $<TARGET_FILE:spatial-sketch>
         ${CMAKE_CURRENT_BINARY_DIR}/e2e_desktop)
set_tests_properties(e2e.desktop PROPERTIES LABELS "e2e;gpu;window" TIMEOUT 300 ENVIRONMENT "${SPATIAL_GPU_TEST_ENV}")
# What a designer trips over at the desktop (issue 15): alternatives, clicks inside one frame,
# Esc cancelling, frame all and reset view, Ctrl+Q.
add_test(NAME e2e.desktop_interaction COMMAND xvfb-run -a -s "-screen 0 1280x1024x24" bash
         ${CMAKE_CURRENT_SOURCE_DIR}/e2e/desktop_interaction_test.sh $<TARGET_FILE:spatial-sketch>
         ${CMAKE_CURRENT_BINARY_DIR}/e2e_desktop_interaction)
set_tests_properties(e2e.desktop_interaction PROPERTIES LABELS "e2e;gpu;window" TIMEOUT 300
                     ENVIRONMENT "${SPATIAL_GPU_TEST_ENV}")

add_test(NAME e2e.run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/e2e/run_test.sh
         $<TARGET_FILE:spatial-sketch> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/e2e_run)
set_tests_properties(e2e.run PROPERTIES LABELS "e2e;gpu;window" TIMEOUT 600 ENVIRONMENT "${SPATIAL_GPU_TEST_ENV}")
