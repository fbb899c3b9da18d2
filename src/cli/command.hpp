#pragma once
// One `zumotwin` subcommand: each lives in its own <name>_command.cpp with an add<Name>Command()
// that declares its flags on the app and returns what to run once they are parsed. main.cpp lists
// the add functions and owns the exit codes (0 ok, 2 bad input, 1 internal error or failed run).
#include <CLI/CLI.hpp>
#include <functional>
#include <memory>
#include <vector>

namespace zt::cli {

struct Command {
  CLI::App* app = nullptr;   // the subcommand, to ask whether it was given
  std::function<int()> run;  // runs it; may throw zt::InputError (exit 2)
};

Command addRunCommand(CLI::App& app);
Command addListCommand(CLI::App& app);
Command addBenchCommand(CLI::App& app);
Command addRenderCommand(CLI::App& app);
Command addRenderBenchCommand(CLI::App& app);
Command addTeachCommand(CLI::App& app);
Command addFieldCommand(CLI::App& app);
Command addExperimentCommand(CLI::App& app);
Command addAggregateCommand(CLI::App& app);
Command addReportCommand(CLI::App& app);
Command addCameraCheckCommand(CLI::App& app);
Command addSkirtCommand(CLI::App& app);
Command addSkirtBenchCommand(CLI::App& app);
Command addKinematicCommand(CLI::App& app);
// The subcommands written in Python (python_tools.cpp), one per row of its table.
std::vector<Command> addPythonToolCommands(CLI::App& app);

}  // namespace zt::cli
