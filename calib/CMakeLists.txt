# calib/: tracker and display registration (library + the spatial-calib CLI).
spatial_module(calib
  SOURCES csv.cpp point_set.cpp correction.cpp paper_correction.cpp polynomial_correction.cpp rbf_correction.cpp
          fit_correction.cpp tracker_simulator.cpp calibration_file.cpp screen_registration.cpp depth_correction.cpp
          eye_model.cpp simulated_datasets.cpp simulated_rig.cpp mixed_correction.cpp registration.cpp
          field_reader.cpp
  DEPS engine_core third_party::glm nlohmann_json::nlohmann_json
  PRIVATE_DEPS Eigen3::Eigen)

# The subcommands, linked whole into the program (they register themselves).
spatial_module(calib_cli
  SOURCES cli/correction_commands.cpp cli/registration_commands.cpp cli/simulation_commands.cpp
  DEPS calib engine_cli engine_input
  PRIVATE_DEPS CLI11::CLI11)

spatial_executable(spatial-calib
  SOURCES cli/main.cpp
  DEPS engine_cli
  WHOLE calib_cli)
