#include "calib/calibration_file.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "engine/core/atomic_file.h"

namespace spatial::calib {

nlohmann::json fit_report_json(const FitReport& report, const std::string& requested) {
  nlohmann::json cands = nlohmann::json::array();
  for (const CandidateScore& c : report.candidates)
    cands.push_back({{"label", c.label}, {"cv_mean_mm", c.cv_mean}, {"cv_eye_mm", c.cv_eye}, {"cv_pen_mm", c.cv_pen}});
  return {{"requested", requested}, {"chosen", report.chosen}, {"candidates", cands}};
}

Result<nlohmann::json> read_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return make_error("cannot open '" + path + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  try {
    return nlohmann::json::parse(buffer.str());
  } catch (const nlohmann::json::exception& e) {
    return make_error("'" + path + "' is not valid JSON: " + e.what());
  }
}

Status write_calibration(const std::string& path, const CalibrationFile& file) {
  nlohmann::json j = {{"format", "spatial-sketch-calibration"}, {"version", 1}, {"correction", file.correction}};
  if (!file.fit_report.is_null()) j["fit"] = file.fit_report;
  return core::write_file_atomically(path, j.dump(2) + "\n");
}

Result<CalibrationFile> read_calibration(const std::string& path) {
  auto j = read_json_file(path);
  if (!j) return j.error();
  if (!j->is_object() || j->value("format", "") != "spatial-sketch-calibration")
    return make_error("'" + path + "' is not a calibration file (no \"format\": \"spatial-sketch-calibration\")");
  if (!j->contains("correction")) return make_error("'" + path + "' has no \"correction\"");
  CalibrationFile file;
  file.correction = (*j)["correction"];
  if (j->contains("fit")) file.fit_report = (*j)["fit"];
  return file;
}

}  // namespace spatial::calib
