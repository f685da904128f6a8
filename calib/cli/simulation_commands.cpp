// spatial-calib simulate-session: a scripted design session (screen frame)
// as the raw readings of a simulated magnetic tracker at a stereo wall, plus
// the calibration measurements of that rig (calib/simulated_rig.h). The demo
// recording assets/sessions/demo_car.csv and assets/calib/ are made with it
// (scripts/make_demo_recording.sh).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "calib/simulated_rig.h"
#include "engine/cli/subcommand.h"
#include "engine/input/trace.h"

namespace spatial::calib {
namespace {

int fail(const std::string& message) {
  std::cerr << "spatial-calib simulate-session: error: " << message << "\n";
  return cli::kExitFailure;
}

class SimulateSessionCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("STORY", story_,
                   "Screen-frame trace of what the designer did (`# frame: screen`); its head rows give the "
                   "eyes' midpoint and the head's turn from facing the screen")
        ->required();
    app.add_option("--out", out_, "Raw trace to write (the tracker's magnetic frame)")->required();
    app.add_option("--measurements", measurements_,
                   "Folder for the rig's calibration measurements (eye.csv, pen.csv, grid.csv, left_marks.csv, "
                   "right_marks.csv, depth.csv, truth.json)")
        ->required();
    app.add_option("--seed", options_.seed, "Random seed (field shape, frames, noise)");
    app.add_option("--distortion", options_.distortion_at_500mm, "Field distortion at 500 mm from the source, mm")
        ->check(CLI::Range(0.0, 1000.0));
    app.add_option("--noise", options_.noise_at_500mm, "Noise (sigma) at 500 mm from the source, mm")
        ->check(CLI::Range(0.0, 100.0));
    app.add_option("--spikes", spikes_,
                   "Pen readings thrown 150 mm off, evenly spread (a magnetic tracker's glitches near metal)")
        ->check(CLI::Range(0, 1000));
  }

  int run() override {
    auto story = input::read_trace(story_);
    if (!story) return fail(story.error().message);
    if (!story->screen_frame) return fail(story_ + ": the story must be in the screen frame (`# frame: screen`)");
    std::error_code ec;
    std::filesystem::create_directories(measurements_, ec);
    if (ec) return fail("cannot create '" + measurements_ + "': " + ec.message());
    const SimulatedRig rig(options_);
    if (Status s = rig.write_calibration_measurements(measurements_); !s) return fail(s.error().message);
    std::ofstream out(out_);
    if (!out) return fail("cannot write '" + out_ + "'");
    out << "# Raw magnetic-tracker readings at 120 Hz of a simulated stereo-wall rig (spatial-calib\n"
           "# simulate-session, seed "
        << options_.seed << "): register them with the calibration made from its measurements.\n"
        << input::kTraceHeader << "\n";
    std::mt19937 rng(options_.seed * 2654435761u + 99u);
    std::size_t rows = 0, pen_rows = 0, spiked = 0;
    for (const input::TraceSample& s : story->samples) pen_rows += s.sensor == input::TraceSensor::Pen ? 1 : 0;
    const std::size_t spike_every = spikes_ > 0 ? pen_rows / (spikes_ + 1) : 0;
    std::size_t pen_index = 0;
    for (const input::TraceSample& s : story->samples) {
      Pose reading{s.position, s.orientation};
      if (s.sensor == input::TraceSensor::Head)
        reading = rig.raw_reading(rig.head_pose(s.position, s.orientation), rng);
      else if (s.sensor != input::TraceSensor::Nav)
        reading = rig.raw_reading({s.position, s.orientation}, rng);
      if (s.sensor == input::TraceSensor::Pen && spike_every > 0 && ++pen_index % spike_every == 0 &&
          spiked < spikes_) {
        reading.position += Vec3(0.0, 150.0, 40.0);  // one reading far off, the next ones fine again
        ++spiked;
      }
      char line[256];
      std::snprintf(line, sizeof line, "%.4f,%s,%.3f,%.3f,%.3f,%.6f,%.6f,%.6f,%.6f,%u\n", s.t,
                    std::string(input::sensor_name(s.sensor)).c_str(), reading.position.x, reading.position.y,
                    reading.position.z, reading.orientation.w, reading.orientation.x, reading.orientation.y,
                    reading.orientation.z, s.buttons);
      out << line;
      ++rows;
    }
    out.close();
    if (!out) return fail("writing '" + out_ + "' failed");
    std::printf("wrote %s (%zu readings, %zu thrown off, %.1f s) and the rig's measurements in %s\n", out_.c_str(),
                rows, spiked,
                story->samples.empty() ? 0.0 : story->samples.back().t - story->samples.front().t,
                measurements_.c_str());
    return cli::kExitOk;
  }

 private:
  std::string story_, out_, measurements_;
  RigOptions options_;
  std::size_t spikes_ = 0;
};

}  // namespace
}  // namespace spatial::calib

SPATIAL_REGISTER_SUBCOMMAND("spatial-calib", "simulate-session",
                            "A screen-frame design session as a simulated magnetic tracker's raw readings, with "
                            "the rig's calibration measurements",
                            spatial::calib::SimulateSessionCommand)
