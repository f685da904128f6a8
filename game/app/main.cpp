// spatial-sketch: the designer's application. Subcommands are registered by
// the modules that own them (engine/cli/subcommand.h).
#include "engine/cli/subcommand.h"

int main(int argc, char** argv) {
  return spatial::cli::run_program(
      {"spatial-sketch",
       "Spatial Sketch: draw 3D lines and surfaces in space at a stereo wall, refine them into NURBS"},
      argc, argv);
}
