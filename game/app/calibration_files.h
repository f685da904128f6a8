#pragma once
// The calibration files a subcommand may load (--calibration, --screen,
// --eyes, --depth), shared by `replay` and `track`.
#include <CLI/CLI.hpp>
#include <string>

#include "calib/registration.h"

namespace spatial::game {

struct CalibrationFiles {
  std::string calibration, screen, eyes, depth;

  void add_options(CLI::App& app) {
    app.add_option("--calibration", calibration, "Tracker correction (spatial-calib fit)");
    app.add_option("--screen", screen, "Screen registration (spatial-calib screen)");
    app.add_option("--eyes", eyes, "Eye model (spatial-calib eyes)");
    app.add_option("--depth", depth, "Depth correction (spatial-calib depth)");
  }
  Result<calib::Registration> load() const { return calib::Registration::load(calibration, screen, eyes, depth); }
};

}  // namespace spatial::game
