# The libFuzzer targets: a CMake project of its own, built with clang 14 by
# tests/CMakeLists.txt through ExternalProject (the rest of the project is
# built by g++, and libFuzzer needs clang). Every target is compiled with
# -fsanitize=fuzzer,address,undefined, so ctest's bounded runs of them are the
# suite's ASan/UBSan check of every loader.
#
# One folder per target: tests/fuzz/NAME/ holds NAME_fuzz.cpp, its seed corpus
# in corpus/ and a CMakeLists.txt with one line:
#   spatial_fuzzer(NAME SOURCES <project sources it needs> [LIBS fuzz_base ...])
# Source paths are relative to the project root. tests/CMakeLists.txt finds the
# folders and adds one ctest run per target; nothing else needs editing.
cmake_minimum_required(VERSION 3.24)
project(spatial_fuzz CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT SPATIAL_SOURCE_DIR OR NOT SPATIAL_GENERATED_DIR)
  message(FATAL_ERROR "tests/fuzz is built from the main project (SPATIAL_SOURCE_DIR and SPATIAL_GENERATED_DIR)")
endif()

find_package(nlohmann_json 3.11 CONFIG REQUIRED)
find_package(glm CONFIG REQUIRED)
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(SQLite3 REQUIRED)

add_compile_options(-O1 -g -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
add_compile_definitions(GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
include_directories(${SPATIAL_SOURCE_DIR} ${SPATIAL_GENERATED_DIR})
link_libraries(nlohmann_json::nlohmann_json glm::glm)

function(spatial_fuzz_library name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${SPATIAL_SOURCE_DIR}/)
  add_library(${name} STATIC ${ARG_SOURCES})
  target_link_libraries(${name} PUBLIC ${ARG_LIBS})
endfunction()

# The modules several targets share, compiled once.
spatial_fuzz_library(fuzz_base
  SOURCES engine/core/assert.cpp engine/core/atomic_file.cpp engine/core/json_text.cpp
          engine/ecs/registry.cpp engine/ecs/command_buffer.cpp)
spatial_fuzz_library(fuzz_geom
  SOURCES engine/geom/basis.cpp engine/geom/nurbs_curve.cpp engine/geom/nurbs_surface.cpp
          engine/geom/curve_edit.cpp engine/geom/curve_query.cpp engine/geom/fit.cpp
          engine/geom/surface_construct.cpp engine/geom/surface_grid.cpp engine/geom/tessellate.cpp
  LIBS fuzz_base Eigen3::Eigen)
spatial_fuzz_library(fuzz_document
  SOURCES game/document/document.cpp game/document/object_fields.cpp game/document/object_kind.cpp game/document/builtin_kinds.cpp game/document/history.cpp game/document/document_file.cpp
          game/document/journal.cpp game/document/edit_script.cpp game/document/editor.cpp game/document/builtin_commands.cpp
          game/document/ribbon_cage.cpp game/document/document_open.cpp game/document/store/value_codec.cpp
          game/document/store/document_store.cpp game/document/store/wal_syncer.cpp game/document/command_params.cpp
          game/document/compound_command.cpp
  LIBS fuzz_geom SQLite::SQLite3)

# spatial_fuzzer(NAME SOURCES ... [LIBS ...]): NAME_fuzz.cpp in this folder plus SOURCES.
function(spatial_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  list(TRANSFORM ARG_SOURCES PREPEND ${SPATIAL_SOURCE_DIR}/)
  add_executable(${name}_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/${name}_fuzz.cpp ${ARG_SOURCES})
  # Whole archives: the document's commands register themselves from static initialisers.
  list(TRANSFORM ARG_LIBS REPLACE "(.+)" "$<LINK_LIBRARY:WHOLE_ARCHIVE,\\1>")
  target_link_libraries(${name}_fuzz PRIVATE ${ARG_LIBS} fuzz_base)
  target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name}_fuzz PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endfunction()

file(GLOB fuzz_folders LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(folder IN LISTS fuzz_folders)
  if(IS_DIRECTORY ${folder} AND EXISTS ${folder}/CMakeLists.txt)
    add_subdirectory(${folder})
  endif()
endforeach()
