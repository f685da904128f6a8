#pragma once
// Subcommands of the project's programs (spatial-sketch, spatial-calib),
// registered by the modules that own them, never listed in one central file.
//
//   class NurbsEvalCommand final : public cli::Subcommand {
//     void configure(CLI::App& app) override { app.add_option("FILE", file_)->required(); }
//     int run() override { ... return 0; }
//     std::string file_;
//   };
//   SPATIAL_REGISTER_SUBCOMMAND("spatial-sketch", "nurbs-eval", "Evaluate curves", NurbsEvalCommand);
//
// Exit codes, the same for every subcommand: 0 success, 1 the work failed
// (bad input file, no device: the message says what), 2 bad usage (unknown
// option, missing argument, invalid value). configure() uses CLI11, which is
// only included by the .cpp files that define subcommands.
#include <memory>
#include <string_view>

#include "engine/core/static_registry.h"

namespace CLI {
class App;
}

namespace spatial::cli {

inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitUsage = 2;

class Subcommand {
 public:
  virtual ~Subcommand() = default;
  // Declares options and positionals on the subcommand's CLI11 app.
  virtual void configure(CLI::App& app) = 0;
  // Runs after a successful parse; returns the exit code.
  virtual int run() = 0;
};

struct SubcommandInfo {
  std::string_view program;  // "spatial-sketch" or "spatial-calib"
  std::string_view name;
  std::string_view summary;
  std::unique_ptr<Subcommand> (*make)();
};

using SubcommandRegistry = core::StaticRegistry<SubcommandInfo>;

struct ProgramInfo {
  std::string_view name;
  std::string_view description;
};

// Parses argv, dispatches to the chosen subcommand and returns the exit code.
// --help and --version work on the program and on every subcommand.
int run_program(const ProgramInfo& program, int argc, char** argv);

}  // namespace spatial::cli

#define SPATIAL_CLI_CONCAT_INNER(a, b) a##b
#define SPATIAL_CLI_CONCAT(a, b) SPATIAL_CLI_CONCAT_INNER(a, b)
#define SPATIAL_REGISTER_SUBCOMMAND(program, name, summary, Class)                                   \
  namespace {                                                                                        \
  [[maybe_unused]] const bool SPATIAL_CLI_CONCAT(spatial_subcommand_registered_, __LINE__) =         \
      ::spatial::cli::SubcommandRegistry::add({program, name, summary,                               \
                                               []() -> std::unique_ptr<::spatial::cli::Subcommand> { \
                                                 return std::make_unique<Class>();                   \
                                               }});                                                  \
  }
