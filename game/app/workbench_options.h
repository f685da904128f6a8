#pragma once
// The designer's settings a session starts with, shared by `run` and `replay`
// (a replay must start as the recorded session did to give the same result):
//   --left-handed            the pen in the left hand (the shoulders swap)
//   --ribbon-width MIN,GAIN,MAX  Surface Sketch: width = MIN + speed x GAIN
//                            (mm, s), at most MAX mm (Workbench's defaults 6,0.08,80)
//   --guide FILE.obj ...     known structures to show (guide.import_obj, once
//                            per document: a file already imported is skipped)
//   --guide-scale S, --guide-at X,Y,Z   how they are placed (document mm)
#include <CLI/CLI.hpp>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

#include "engine/core/result.h"
#include "game/document/document.h"
#include "game/workbench/workbench.h"

namespace spatial::game {

struct WorkbenchOptions {
  bool left_handed = false;
  std::string ribbon_width;
  std::vector<std::string> guides;
  double guide_scale = 1.0;
  std::string guide_at = "0,0,0";

  void add_options(CLI::App& app) {
    app.add_flag("--left-handed", left_handed, "The pen is in the left hand (the shoulders for switching swap)");
    app.add_option("--ribbon-width", ribbon_width, "Surface Sketch width MIN,GAIN,MAX: MIN + speed x GAIN, at most MAX");
    app.add_option("--guide", guides, "A known structure to show (OBJ; repeat for more)");
    app.add_option("--guide-scale", guide_scale, "Scale of the --guide structures (e.g. 0.2 for a 1:5 model)")
        ->check(CLI::Range(1e-6, 1e6));
    app.add_option("--guide-at", guide_at, "Where the --guide structures' origin goes, X,Y,Z in document mm");
  }

  // Numbers separated by commas, exactly `n` of them.
  static Result<std::vector<double>> numbers(const std::string& text, std::size_t n, const std::string& option) {
    std::vector<double> out;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
      try {
        std::size_t used = 0;
        out.push_back(std::stod(item, &used));
        if (used != item.size()) throw std::invalid_argument(item);
      } catch (const std::exception&) {
        return make_error(option + " '" + text + "': '" + item + "' is not a number");
      }
    }
    if (out.size() != n) return make_error(option + " '" + text + "' needs " + std::to_string(n) + " numbers");
    return out;
  }

  // The values, checked; errors name the option.
  Status check() const {
    if (!ribbon_width.empty()) {
      auto v = numbers(ribbon_width, 3, "--ribbon-width");
      if (!v) return v.error();
      if (!((*v)[0] > 0.0) || !((*v)[1] >= 0.0) || !((*v)[2] >= (*v)[0]))
        return make_error("--ribbon-width '" + ribbon_width + "': needs MIN > 0, GAIN >= 0 and MAX >= MIN");
    }
    for (const std::string& g : guides) {
      std::error_code ec;
      if (!std::filesystem::is_regular_file(g, ec)) return make_error("--guide " + g + ": no such file");
    }
    if (auto at = numbers(guide_at, 3, "--guide-at"); !at) return at.error();
    return {};
  }

  // Sets the workbench (after check()).
  void apply(workbench::Workbench& bench) const {
    bench.left_handed = left_handed;
    if (ribbon_width.empty()) return;
    const std::vector<double> v = numbers(ribbon_width, 3, "--ribbon-width").value();
    bench.ribbon_min_width_mm = v[0];
    bench.ribbon_width_per_speed_s = v[1];
    bench.ribbon_max_width_mm = v[2];
  }

  // Queues the --guide imports the document does not have yet (by file name; after check()).
  void queue_guides(workbench::CommandOutbox& queue, const document::Document& doc) const {
    const std::vector<double> at = numbers(guide_at, 3, "--guide-at").value();
    for (const std::string& g : guides) {
      const std::string name = std::filesystem::path(g).stem().string();
      bool present = false;
      for (const document::ObjectId id : doc.ids())
        if (const auto* o = doc.registry().try_get<document::Guide>(doc.entity(id)); o && o->name == name)
          present = true;
      if (present) continue;
      queue.push("guide.import_obj", {{"file", g}, {"name", name}, {"scale", guide_scale}, {"offset", at}}, "guides");
    }
  }
};

}  // namespace spatial::game
