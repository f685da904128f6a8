#include "calib/calibration_file.h"

#include "calib/field_reader.h"
#include "engine/core/atomic_file.h"
#include "engine/core/json_text.h"

namespace spatial::calib {

nlohmann::json fit_report_json(const FitReport& report, const std::string& requested) {
  nlohmann::json cands = nlohmann::json::array();
  for (const CandidateScore& c : report.candidates)
    cands.push_back({{"label", c.label}, {"cv_mean_mm", c.cv_mean}, {"cv_eye_mm", c.cv_eye}, {"cv_pen_mm", c.cv_pen}});
  return {{"requested", requested}, {"chosen", report.chosen}, {"candidates", cands}};
}

Result<nlohmann::json> read_json_file(const std::string& path) {
  auto text = core::read_text_file(path, kMaxCalibrationFileBytes);
  if (!text) return text.error();
  return core::parse_json_text(*text, "'" + path + "'");
}

namespace {

// The fit report is informational, but its numbers are checked like the rest.
void check_fit_report(const nlohmann::json& fit) {
  const FieldReader f(fit, "fit");
  if (!f.has("candidates")) return;
  const nlohmann::json& cands = f.get("candidates");
  if (!cands.is_array()) f.fail("candidates", "is " + describe_value(cands) + "; expected an array");
  for (std::size_t i = 0; i < cands.size(); ++i) {
    const FieldReader c(cands[i], f.field("candidates") + "[" + std::to_string(i) + "]");
    for (const char* key : {"cv_mean_mm", "cv_eye_mm", "cv_pen_mm"})
      if (c.has(key)) (void)c.number(key, limits::kCvErrorMm, "mm");
  }
}

nlohmann::json calibration_json(const CalibrationFile& file) {
  nlohmann::json j = {{"format", "spatial-sketch-calibration"}, {"version", 1}, {"correction", file.correction}};
  if (!file.fit_report.is_null()) j["fit"] = file.fit_report;
  return j;
}

}  // namespace

Result<CalibrationFile> calibration_from_json(const nlohmann::json& j) {
  try {
    const FieldReader f(j, "");
    if (!f.has("format") || !f.get("format").is_string() || f.string("format") != "spatial-sketch-calibration")
      return make_error("not a calibration file (no \"format\": \"spatial-sketch-calibration\")");
    if (f.has("version")) (void)f.integer("version", {1.0, 1.0});
    CalibrationFile file;
    file.correction = f.get("correction");
    if (f.has("fit")) {
      check_fit_report(f.get("fit"));
      file.fit_report = f.get("fit");
    }
    // The correction itself: every field checked, the object built and probed.
    if (auto c = correction_from_json(file.correction, "correction"); !c) return c.error();
    return file;
  } catch (const FieldError& e) {
    return make_error(e.what());
  }
}

Status write_checked_json(const std::string& path, const nlohmann::json& j,
                          const std::function<Status(const nlohmann::json&)>& check) {
  if (Status s = check(j); !s) return make_error("refusing to write '" + path + "': " + s.error().message);
  return core::write_file_atomically(path, j.dump(2) + "\n");
}

Status write_calibration(const std::string& path, const CalibrationFile& file) {
  return write_checked_json(path, calibration_json(file), [](const nlohmann::json& j) -> Status {
    if (auto f = calibration_from_json(j); !f) return f.error();
    return {};
  });
}

Result<CalibrationFile> read_calibration(const std::string& path) {
  auto j = read_json_file(path);
  if (!j) return j.error();
  auto file = calibration_from_json(*j);
  if (!file) return make_error("'" + path + "': " + file.error().message);
  return file;
}

}  // namespace spatial::calib
