spatial_fuzzer(calibration
  SOURCES calib/field_reader.cpp calib/correction.cpp calib/paper_correction.cpp calib/polynomial_correction.cpp
          calib/rbf_correction.cpp calib/mixed_correction.cpp calib/calibration_file.cpp calib/point_set.cpp
          calib/csv.cpp calib/screen_registration.cpp calib/depth_correction.cpp calib/eye_model.cpp
          calib/registration.cpp)
target_link_libraries(calibration_fuzz PRIVATE Eigen3::Eigen)
