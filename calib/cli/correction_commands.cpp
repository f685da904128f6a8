// spatial-calib fit / eval / table / simulate: the magnetic tracker's
// distortion correction (docs/CALIBRATION.md).
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <random>

#include "calib/calibration_file.h"
#include "calib/fit_correction.h"
#include "calib/paper_correction.h"
#include "calib/point_set.h"
#include "calib/simulated_datasets.h"
#include "engine/cli/subcommand.h"

namespace spatial::calib {
namespace {

int fail(const char* command, const std::string& message) {
  std::cerr << "spatial-calib " << command << ": error: " << message << "\n";
  return cli::kExitFailure;
}

class FitCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("--eye", eye_, "Eye-region points CSV (mx,my,mz,ox,oy,oz)")->required();
    app.add_option("--pen", pen_, "Pen-region points CSV (mx,my,mz,ox,oy,oz)")->required();
    app.add_option("--method", method_, "paper, poly, rbf or best (cross-validated)")
        ->check(CLI::IsMember({"paper", "poly", "rbf", "best"}));
    app.add_option("--s", options_.s, "Paper method: effective radius of A1, mm")->check(CLI::Range(0.0, 1e5));
    app.add_option("--t", options_.t, "Paper method: width of the blend, mm")->check(CLI::Range(1e-3, 1e5));
    app.add_option("--folds", options_.folds, "Cross-validation folds")->check(CLI::Range(2, 1000));
    app.add_option("--out", out_, "Calibration JSON to write")->required();
  }
  int run() override {
    auto eye = read_point_pairs(eye_);
    if (!eye) return fail("fit", eye.error().message);
    auto pen = read_point_pairs(pen_);
    if (!pen) return fail("fit", pen.error().message);
    auto fit = fit_correction(*eye, *pen, *parse_method(method_), options_);
    if (!fit) return fail("fit", fit.error().message);
    CalibrationFile file;
    file.correction = fit->correction->to_json();
    file.fit_report = fit_report_json(*fit, method_);
    if (Status s = write_calibration(out_, file); !s) return fail("fit", s.error().message);
    std::printf("fitted %s (%s) from %zu eye and %zu pen points\n", method_.c_str(), fit->chosen.c_str(), eye->size(),
                pen->size());
    std::printf("  cross-validated mean error, mm:   eye      pen    score  candidate\n");
    for (const CandidateScore& c : fit->candidates)
      std::printf("                                %8.3f %8.3f %8.3f  %s\n", c.cv_eye, c.cv_pen, c.cv_mean,
                  c.label.c_str());
    std::printf("wrote %s\n", out_.c_str());
    return cli::kExitOk;
  }

 private:
  std::string eye_, pen_, method_ = "best", out_;
  FitOptions options_;
};

// Key order as documented: {"n", "mean", "rms", "max"}; regions eye, pen, all.
nlohmann::ordered_json stats_json(const ErrorStats& s) {
  return {{"n", s.n}, {"mean", s.mean}, {"rms", s.rms}, {"max", s.max}};
}

class EvalCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("CALIB", calib_, "Calibration JSON (from spatial-calib fit)")->required();
    app.add_option("TEST", test_, "Test points CSV (region,mx,my,mz,ox,oy,oz; region eye or pen)")->required();
    app.add_flag("--json", json_, "Print {\"eye\":{...},\"pen\":{...},\"all\":{...}} only");
  }
  int run() override {
    auto file = read_calibration(calib_);
    if (!file) return fail("eval", file.error().message);
    auto correction = correction_from_json(file->correction);
    if (!correction) return fail("eval", calib_ + ": " + correction.error().message);
    auto test = read_labeled_pairs(test_);
    if (!test) return fail("eval", test.error().message);
    std::vector<PointPair> eye, pen, all;
    for (const LabeledPair& p : *test) {
      (p.region == Region::Eye ? eye : pen).push_back(p.pair);
      all.push_back(p.pair);
    }
    const ErrorStats se = error_stats(**correction, eye), sp = error_stats(**correction, pen),
                     sa = error_stats(**correction, all);
    if (json_) {
      std::cout
          << nlohmann::ordered_json{{"eye", stats_json(se)}, {"pen", stats_json(sp)}, {"all", stats_json(sa)}}.dump()
          << "\n";
      return cli::kExitOk;
    }
    std::printf("%s on %s (errors in mm)\n", (*correction)->method().c_str(), test_.c_str());
    std::printf("%-6s %6s %9s %9s %9s\n", "region", "n", "mean", "rms", "max");
    for (auto [name, s] : {std::pair{"eye", se}, std::pair{"pen", sp}, std::pair{"all", sa}})
      std::printf("%-6s %6zu %9.3f %9.3f %9.3f\n", name, s.n, s.mean, s.rms, s.max);
    return cli::kExitOk;
  }

 private:
  std::string calib_, test_;
  bool json_ = false;
};

class TableCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("--eye", eye_, "Eye-region points CSV")->required();
    app.add_option("--pen", pen_, "Pen-region points CSV")->required();
    app.add_option("TEST", test_, "Held-out test points CSV (region,mx,my,mz,ox,oy,oz)")->required();
    app.add_option("--s", options_.s, "Paper method: effective radius of A1, mm")->check(CLI::Range(0.0, 1e5));
    app.add_option("--t", options_.t, "Paper method: width of the blend, mm")->check(CLI::Range(1e-3, 1e5));
    app.add_option("--folds", options_.folds, "Cross-validation folds")->check(CLI::Range(2, 1000));
    app.add_flag("--json", json_, "Print the table as JSON");
  }
  int run() override {
    auto eye = read_point_pairs(eye_);
    if (!eye) return fail("table", eye.error().message);
    auto pen = read_point_pairs(pen_);
    if (!pen) return fail("table", pen.error().message);
    auto test = read_labeled_pairs(test_);
    if (!test) return fail("table", test.error().message);
    auto table = error_table(*eye, *pen, *test, options_);
    if (!table) return fail("table", table.error().message);
    if (json_) {
      nlohmann::json rows = nlohmann::json::array();
      for (const TableRow& r : *table)
        rows.push_back({{"method", r.label}, {"near_eye", r.eye}, {"near_pen", r.pen}, {"all", r.all}});
      std::cout << rows.dump(2) << "\n";
      return cli::kExitOk;
    }
    std::printf("The average of errors (mm), held-out points of %s\n", test_.c_str());
    std::printf("%-40s %9s %9s %9s\n", "", "near eye", "near pen", "all");
    for (const TableRow& r : *table) std::printf("%-40s %9.3f %9.3f %9.3f\n", r.label.c_str(), r.eye, r.pen, r.all);
    return cli::kExitOk;
  }

 private:
  std::string eye_, pen_, test_;
  FitOptions options_;
  bool json_ = false;
};

class SimulateCommand final : public cli::Subcommand {
 public:
  void configure(CLI::App& app) override {
    app.add_option("--out", out_, "Folder for eye.csv, pen.csv, test.csv, grid.csv, depth.csv, truth.json")->required();
    app.add_option("--seed", options_.tracker.seed, "Random seed (field shape, frames, noise)");
    app.add_option("--distortion", options_.tracker.distortion_at_500mm, "Distortion at 500 mm from the source, mm")
        ->check(CLI::Range(0.0, 1000.0));
    app.add_option("--noise", options_.tracker.noise_at_500mm, "Noise (sigma) added at 500 mm, mm")
        ->check(CLI::Range(0.0, 100.0));
    app.add_flag("--metal", options_.tracker.metal, "Add a metal object near the pen's working space");
    app.add_option("--test-points", options_.test_points_per_region, "Held-out test points per region")
        ->check(CLI::Range(1, 100000));
  }
  int run() override {
    std::error_code ec;
    std::filesystem::create_directories(out_, ec);
    if (ec) return fail("simulate", "cannot create '" + out_ + "': " + ec.message());
    const Status written = write_simulated_datasets(out_, options_);
    if (!written) return fail("simulate", written.error().message);
    std::printf("wrote eye.csv, pen.csv, test.csv, grid.csv, depth.csv and truth.json to %s (seed %u)\n", out_.c_str(),
                options_.tracker.seed);
    return cli::kExitOk;
  }

 private:
  std::string out_;
  DatasetOptions options_;
};

}  // namespace
}  // namespace spatial::calib

SPATIAL_REGISTER_SUBCOMMAND("spatial-calib", "fit", "Fit the tracker correction (paper, poly, rbf or best)",
                            spatial::calib::FitCommand)
SPATIAL_REGISTER_SUBCOMMAND("spatial-calib", "eval", "Errors of a calibration on test points (mean, rms, max)",
                            spatial::calib::EvalCommand)
SPATIAL_REGISTER_SUBCOMMAND("spatial-calib", "table", "The paper's Table 1 layout for every method",
                            spatial::calib::TableCommand)
SPATIAL_REGISTER_SUBCOMMAND("spatial-calib", "simulate", "Write the simulator's data sets (reproducible tables)",
                            spatial::calib::SimulateCommand)
