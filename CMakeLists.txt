cmake_minimum_required(VERSION 3.25)
project(SpatialSketch VERSION 0.1.0 DESCRIPTION "3D sketching for car styling at a stereo wall" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(SPATIAL_BUILD_TESTS "Build the test suite" ON)
option(SPATIAL_BUILD_BENCHMARKS "Build the benchmarks in tests/bench" ON)
option(SPATIAL_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SPATIAL_SANITIZE_THREAD "Build with ThreadSanitizer (not with SPATIAL_SANITIZE)" OFF)
if(SPATIAL_SANITIZE AND SPATIAL_SANITIZE_THREAD)
  message(FATAL_ERROR "SPATIAL_SANITIZE and SPATIAL_SANITIZE_THREAD cannot be combined: choose one")
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

# Warnings and sanitizers are INTERFACE targets linked by our own targets only;
# system headers come in as SYSTEM includes through imported targets.
add_library(spatial_warnings INTERFACE)
target_compile_options(spatial_warnings INTERFACE -Wall -Wextra -Wpedantic -Werror)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  # GCC 12 reports -Wrestrict inside libstdc++'s std::string operator+ at -O2/-O3,
  # a known false positive (GCC bug 105329); it is fixed in GCC 13.
  target_compile_options(spatial_warnings INTERFACE -Wno-restrict)
endif()
add_library(spatial::warnings ALIAS spatial_warnings)

add_library(spatial_sanitizers INTERFACE)
if(SPATIAL_SANITIZE)
  target_compile_options(spatial_sanitizers INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  target_link_options(spatial_sanitizers INTERFACE -fsanitize=address,undefined)
endif()
if(SPATIAL_SANITIZE_THREAD)
  target_compile_options(spatial_sanitizers INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(spatial_sanitizers INTERFACE -fsanitize=thread)
endif()
add_library(spatial::sanitizers ALIAS spatial_sanitizers)

include(third_party/packages.cmake)
include(third_party/spatial_targets.cmake)

configure_file(engine/core/version.h.in ${CMAKE_BINARY_DIR}/generated/spatial/version.h @ONLY)

add_subdirectory(shaders)
add_subdirectory(engine)
add_subdirectory(calib)
add_subdirectory(game)
include(third_party/install.cmake)

if(SPATIAL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
