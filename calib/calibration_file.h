#pragma once
// The calibration file written by `spatial-calib fit` and read by `eval` and
// the application's registration system:
//   {"format":"spatial-sketch-calibration","version":1,
//    "correction":{"method":"paper"|"affine"|"poly"|"rbf", ...},
//    "fit":{"requested":"best","chosen":"rbf cubic lambda 0.001","candidates":[{"label":..,"cv_mean_mm":..}]}}
// Files are written atomically (core::write_file_atomically, with backups),
// so a crash never leaves half a calibration behind. Unknown fields are ignored.
#include <nlohmann/json.hpp>
#include <string>

#include "calib/fit_correction.h"
#include "engine/core/result.h"

namespace spatial::calib {

struct CalibrationFile {
  nlohmann::json correction;
  nlohmann::json fit_report;  // optional
};

nlohmann::json fit_report_json(const FitReport& report, const std::string& requested);
Status write_calibration(const std::string& path, const CalibrationFile& file);
Result<CalibrationFile> read_calibration(const std::string& path);

Result<nlohmann::json> read_json_file(const std::string& path);

}  // namespace spatial::calib
