# An out-of-tree tool plugin: builds against an installed Spatial Sketch.
#
#   cmake --install build --prefix /opt/spatial-sketch          # the application and its tool API
#   cmake -S examples/circle_tool -B circle-build -DCMAKE_PREFIX_PATH=/opt/spatial-sketch
#   cmake --build circle-build
#   /opt/spatial-sketch/bin/spatial-sketch run --plugin circle-build/circle_tool.so
#   (or copy circle_tool.so into /opt/spatial-sketch/lib/spatial-sketch/plugins)
cmake_minimum_required(VERSION 3.25)
project(CircleTool LANGUAGES CXX)
find_package(SpatialSketch REQUIRED)
spatial_sketch_add_plugin(circle_tool SOURCES circle_tool.cpp)
