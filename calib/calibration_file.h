#pragma once
// The calibration file written by `spatial-calib fit` and read by `eval` and
// the application's registration system:
//   {"format":"spatial-sketch-calibration","version":1,
//    "correction":{"method":"paper"|"affine"|"poly"|"rbf", ...},
//    "fit":{"requested":"best","chosen":"rbf cubic lambda 0.001","candidates":[{"label":..,"cv_mean_mm":..}]}}
// Files are written atomically (core::write_file_atomically, with backups),
// so a crash never leaves half a calibration behind. Unknown fields are ignored.
//
// Reading checks every number (calib/calibration_limits.h) and builds the
// correction once, so a file that read_calibration accepts also loads in
// correction_from_json; errors name the file, the field and the value.
// Writing runs the same check first: a fit that came out non-finite or
// implausible is refused, never written.
#include <cstddef>
#include <functional>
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
// The checks of read_calibration on parsed JSON (errors without the path).
Result<CalibrationFile> calibration_from_json(const nlohmann::json& j);

// Calibration JSON is small (an RBF with 20,000 nodes is a few MB).
inline constexpr std::size_t kMaxCalibrationFileBytes = std::size_t{64} << 20;

// Any calibration JSON file, through core::parse_json_text (nesting limit,
// messages with line and column); errors name the path.
Result<nlohmann::json> read_json_file(const std::string& path);

// Writes `j` atomically after `check` (a loader's checks) accepted it; a
// refusal names the path and what the check said.
Status write_checked_json(const std::string& path, const nlohmann::json& j,
                          const std::function<Status(const nlohmann::json&)>& check);

}  // namespace spatial::calib
