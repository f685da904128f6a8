// spatial-calib: tracker and display registration (docs/CALIBRATION.md).
// Subcommands are registered by calib/ modules (engine/cli/subcommand.h).
#include "engine/cli/subcommand.h"

int main(int argc, char** argv) {
  return spatial::cli::run_program(
      {"spatial-calib",
       "Spatial Sketch calibration: magnetic tracker correction, screen registration, eye points, "
       "perceptual depth correction"},
      argc, argv);
}
