# Google Benchmark programs: built with the project, never run by ctest.
# Run them with scripts/bench.sh (docs/PERFORMANCE.md has the figures).
find_package(benchmark REQUIRED)

function(spatial_benchmark name)
  cmake_parse_arguments(ARG "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_BINARY_DIR}/generated)
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} benchmark::benchmark benchmark::benchmark_main spatial::warnings)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bench)
endfunction()

spatial_benchmark(bench_ecs SOURCES ecs_bench.cpp DEPS engine_ecs)
spatial_benchmark(bench_frame_graph SOURCES frame_graph_bench.cpp DEPS engine_frame)

include(${PROJECT_SOURCE_DIR}/tests/reference/occt.cmake)
spatial_benchmark(bench_geom SOURCES geom_bench.cpp DEPS engine_geom spatial::reference_occt third_party::opensubdiv Eigen3::Eigen)
spatial_benchmark(bench_calib SOURCES calib_bench.cpp DEPS calib)
spatial_benchmark(bench_input SOURCES input_bench.cpp DEPS engine_input game_gesture)
spatial_benchmark(bench_document SOURCES document_bench.cpp day_document.cpp studio_document.cpp)
spatial_link_whole(bench_document game_document)
spatial_benchmark(bench_render SOURCES render_bench.cpp ${PROJECT_SOURCE_DIR}/tests/engine/render/test_scenes.cpp
                  DEPS engine_render)
# A frame while one stroke is held, at stroke lengths of 1k..20k samples (the tools with the workbench).
spatial_benchmark(bench_stroke SOURCES stroke_bench.cpp DEPS game_workbench game_core engine_render)
spatial_link_all_tools(bench_stroke)
