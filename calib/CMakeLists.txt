# calib/: tracker and display registration (library + the spatial-calib CLI).
spatial_executable(spatial-calib
  SOURCES cli/main.cpp
  DEPS engine_cli)
