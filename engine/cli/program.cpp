#include <CLI/CLI.hpp>
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "engine/cli/subcommand.h"
#include "spatial/version.h"

namespace spatial::cli {

int run_program(const ProgramInfo& program, int argc, char** argv) {
  const std::string name(program.name);
  CLI::App app(std::string(program.description), name);
  app.set_version_flag("--version", name + " " + kVersion);
  app.require_subcommand(0, 1);
  app.fallthrough(false);

  // Subcommands for this program, sorted by name for a stable --help.
  std::vector<const SubcommandInfo*> infos;
  for (const SubcommandInfo& info : SubcommandRegistry::entries())
    if (info.program == program.name) infos.push_back(&info);
  std::sort(infos.begin(), infos.end(), [](auto* a, auto* b) { return a->name < b->name; });

  std::vector<std::pair<CLI::App*, std::unique_ptr<Subcommand>>> commands;
  for (const SubcommandInfo* info : infos) {
    CLI::App* sub = app.add_subcommand(std::string(info->name), std::string(info->summary));
    auto command = info->make();
    command->configure(*sub);
    commands.emplace_back(sub, std::move(command));
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << name << ": error: " << e.what() << "\n";
    std::string scope = name;
    for (const CLI::App* sub : app.get_subcommands()) scope += " " + sub->get_name();
    std::cerr << "Run '" << scope << " --help' for usage.\n";
    return kExitUsage;
  }

  for (auto& [sub, command] : commands) {
    if (!sub->parsed()) continue;
    try {
      return command->run();
    } catch (const std::exception& e) {
      std::cerr << name << " " << sub->get_name() << ": error: " << e.what() << "\n";
      return kExitFailure;
    }
  }
  std::cerr << app.help() << "\n" << name << ": error: no command given\n";
  return kExitUsage;
}

}  // namespace spatial::cli
