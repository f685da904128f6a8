// spatial-sketch gesture / gesture-eval / gesture-generate (docs/GESTURES.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numeric>

#include "engine/cli/subcommand.h"
#include "engine/input/sample_guard.h"
#include "engine/input/trace.h"
#include "game/gesture/gesture_generator.h"

namespace spatial::game {
namespace {

// Classifies the first pen drag of a trace: from the first pen sample with
// bit 0 set to the first one without it (or the end of the file). Samples the
// guard rejects (NaN, jumps) are skipped.
Result<Gesture> classify_first_drag(const input::Trace& trace) {
  GestureClassifier classifier;
  input::SampleGuard guard;
  bool pressed = false, any = false;
  for (const input::TraceSample& s : trace.samples) {
    if (s.sensor != input::TraceSensor::Pen) continue;
    const bool down = (s.buttons & 1u) != 0;
    if (!pressed && !down) continue;
    if (pressed && !down) return classifier.finish();
    pressed = true;
    const input::SampleVerdict v = guard.check(s.t, s.position, s.orientation);
    if (v != input::SampleVerdict::Accepted && v != input::SampleVerdict::Reacquired) continue;
    any = true;
    classifier.add(s.t, s.position);
  }
  if (!pressed) return make_error("no pen drag (the pen's primary button is never pressed)");
  if (!any) return make_error("the drag has no valid pen samples");
  return classifier.finish();  // pressed until the end of the trace
}

class GestureCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("FILE", files_, "Trace files (CSV, see docs/GESTURES.md)")->required();
  }
  int run() override {
    bool failed = false;
    for (const std::string& f : files_) {
      auto trace = input::read_trace(f);
      Result<Gesture> g = trace ? classify_first_drag(*trace) : Result<Gesture>(trace.error());
      if (g) {
        std::printf("%s\t%s\n", f.c_str(), gesture_name(*g));
      } else {
        std::string reason = g.error().message;
        // The file name is already the first column.
        if (reason.rfind(f + ":", 0) == 0) reason = "line " + reason.substr(f.size() + 1);
        std::printf("%s\terror: %s\n", f.c_str(), reason.c_str());
        failed = true;
      }
    }
    std::fflush(stdout);
    return failed ? cli::kExitFailure : cli::kExitOk;
  }

 private:
  std::vector<std::string> files_;
};

// --generator and --split, shared by gesture-eval and gesture-generate.
struct DataOptions {
  std::string generator = "wide", split = "held-out";
  std::uint32_t seed = 1;
  int users = 100, per_family = 3;
  void add(CLI::App& app) {
    app.add_option("--generator", generator, "classic, wide or independent (docs/GESTURES.md)")
        ->check(CLI::IsMember({"classic", "wide", "independent"}));
    app.add_option("--split", split,
                   "held-out (users 1000000 and up) or tuning (users 1 to 999999, the only ones the thresholds "
                   "were tuned on)")
        ->check(CLI::IsMember({"held-out", "tuning"}));
    app.add_option("--seed", seed, "With --generator classic only: the classic data set's seed (overrides --split)");
    app.add_option("--users", users, "Simulated users")->check(CLI::Range(1, 100000));
    app.add_option("--per-family,--per-class", per_family, "Drags of each family per user")
        ->check(CLI::Range(1, 10000));
  }
  std::vector<LabelledDrag> generate(const CLI::App& app) const {
    const DragSet set = *parse_drag_set(generator);
    if (set == DragSet::Classic && app.count("--seed") > 0) return generate_dataset(seed, users, per_family);
    return generate_users(set, *parse_user_split(split), users, per_family);
  }
  std::string describe(const CLI::App& app) const {
    char text[160];
    if (*parse_drag_set(generator) == DragSet::Classic && app.count("--seed") > 0)
      std::snprintf(text, sizeof text, "classic generator, seed %u", seed);
    else
      std::snprintf(text, sizeof text, "%s generator, %s users", generator.c_str(), split.c_str());
    return text;
  }
};

int index_of(Gesture g) { return g == Gesture::Move ? 0 : g == Gesture::Copy ? 1 : 2; }

class GestureEvalCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app_ = &app;
    data_.add(app);
  }
  int run() override {
    const auto data = data_.generate(*app_);
    const ConfusionMatrix m = evaluate(data);
    const char* names[] = {"move", "copy", "delete"};
    std::printf("%s: %d users x %d drags per family: %d drags\n\n", data_.describe(*app_).c_str(), data_.users,
                data_.per_family, m.total());
    std::printf(
        "| true \\ decided | move | copy | delete | moves with a note | decided after (mean / max, s) |\n"
        "|---|---|---|---|---|---|\n");
    for (int i = 0; i < 3; ++i) {
      const auto& times = m.decision_times[i];
      const double mean =
          times.empty() ? 0.0 : std::accumulate(times.begin(), times.end(), 0.0) / static_cast<double>(times.size());
      const double max = times.empty() ? 0.0 : *std::max_element(times.begin(), times.end());
      std::printf("| %s | %d | %d | %d | %d | %.3f / %.3f |\n", names[i], m.counts[i][0], m.counts[i][1],
                  m.counts[i][2], m.notes[i], mean, max);
    }
    std::printf(
        "\n| family | true | drags | right | move | copy | delete | moves with a note |\n"
        "|---|---|---|---|---|---|---|---|\n");
    for (const ConfusionMatrix::Family& f : m.families) {
      const int n = f.counts[0] + f.counts[1] + f.counts[2];
      std::printf("| %s | %s | %d | %.2f%% | %d | %d | %d | %d |\n", f.name.c_str(), gesture_name(f.label), n,
                  n ? 100.0 * f.counts[index_of(f.label)] / n : 0.0, f.counts[0], f.counts[1], f.counts[2], f.notes);
    }
    std::printf("\naccuracy %.2f%%, plain drags taken for a delete %.2f%%\n", 100.0 * m.accuracy(),
                100.0 * m.moves_taken_for_delete());
    return cli::kExitOk;
  }

 private:
  CLI::App* app_ = nullptr;
  DataOptions data_;
};

class GestureGenerateCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app_ = &app;
    app.add_option("--out", out_, "Folder for <label>_<user>_<n>.csv trace files")->required();
    data_.users = 5;
    data_.per_family = 1;
    data_.add(app);
  }
  int run() override {
    std::error_code ec;
    std::filesystem::create_directories(out_, ec);
    if (ec) {
      std::cerr << "spatial-sketch gesture-generate: error: cannot create '" << out_ << "': " << ec.message() << "\n";
      return cli::kExitFailure;
    }
    const auto data = data_.generate(*app_);
    const std::size_t per_user = data.size() / static_cast<std::size_t>(data_.users);
    std::size_t k = 0;
    for (const LabelledDrag& d : data) {
      char name[96];
      std::snprintf(name, sizeof name, "%s_%04zu_%03zu.csv", gesture_name(d.label), k / per_user, k % per_user);
      ++k;
      std::ofstream out(out_ + "/" + name);
      input::TraceWriter writer(out, true);
      for (const input::TraceSample& s : drag_trace(d).samples) writer.write(s);
      writer.flush();
      if (!out) {
        std::cerr << "spatial-sketch gesture-generate: error: cannot write '" << out_ << "/" << name << "'\n";
        return cli::kExitFailure;
      }
    }
    std::printf("wrote %zu trace files to %s (%s)\n", data.size(), out_.c_str(), data_.describe(*app_).c_str());
    return cli::kExitOk;
  }

 private:
  CLI::App* app_ = nullptr;
  std::string out_;
  DataOptions data_;
};

}  // namespace
}  // namespace spatial::game

SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "gesture",
                            "Classify the first pen drag of each trace file: move, copy or delete",
                            spatial::game::GestureCommand)
SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "gesture-eval",
                            "Measure the gesture classifier on generated labelled drags",
                            spatial::game::GestureEvalCommand)
SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "gesture-generate", "Write generated labelled drags as trace files",
                            spatial::game::GestureGenerateCommand)
