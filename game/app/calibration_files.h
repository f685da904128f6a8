#pragma once
// The calibration a subcommand loads: a folder (--calib DIR, as
// scripts/make_demo_recording.sh and a wall's set-up write it) and/or the
// single files (--calibration, --screen, --eyes, --depth), which override the
// folder's. Shared by `replay`, `run` and `track`.
//
//   DIR/tracker.json  the tracker correction A   (spatial-calib fit)
//   DIR/screen.json   the screen registration B  (spatial-calib screen)
//   DIR/eyes.json     the eye model              (spatial-calib eyes)
//   DIR/depth.json    the depth correction C     (spatial-calib depth)
//
// A part without a file stays identity (a tracker that reports screen-frame
// millimetres, e.g. the desktop fallback).
#include <CLI/CLI.hpp>
#include <filesystem>
#include <string>

#include "calib/registration.h"

namespace spatial::game {

struct CalibrationFiles {
  std::string folder, calibration, screen, eyes, depth;

  void add_options(CLI::App& app) {
    app.add_option("--calib", folder, "Calibration folder: tracker.json, screen.json, eyes.json, depth.json");
    app.add_option("--calibration", calibration, "Tracker correction (spatial-calib fit); overrides --calib's");
    app.add_option("--screen", screen, "Screen registration (spatial-calib screen); overrides --calib's");
    app.add_option("--eyes", eyes, "Eye model (spatial-calib eyes); overrides --calib's");
    app.add_option("--depth", depth, "Depth correction (spatial-calib depth); overrides --calib's");
  }

  Result<calib::Registration> load() const {
    std::string files[4] = {calibration, screen, eyes, depth};
    if (!folder.empty()) {
      std::error_code ec;
      if (!std::filesystem::is_directory(folder, ec))
        return make_error("--calib " + folder + ": no such folder");
      const char* names[4] = {"tracker.json", "screen.json", "eyes.json", "depth.json"};
      int found = 0;
      for (int k = 0; k < 4; ++k) {
        const std::string path = folder + "/" + names[k];
        if (!std::filesystem::exists(path, ec)) continue;
        ++found;
        if (files[k].empty()) files[k] = path;
      }
      if (found == 0)
        return make_error("--calib " + folder + ": none of tracker.json, screen.json, eyes.json, depth.json is there");
    }
    return calib::Registration::load(files[0], files[1], files[2], files[3]);
  }
};

}  // namespace spatial::game
