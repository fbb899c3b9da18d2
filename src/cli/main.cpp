// zumotwin: the command line. Exit codes: 0 success, 2 bad input (one line naming the file, the
// field and what was expected), 1 internal error or a failed trial. Each subcommand is its own
// <name>_command.cpp (command.hpp); this file only lists them.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <utility>
#include <vector>

#include "cli/command.hpp"
#include "cli/command_line_error.hpp"
#include "core/error.hpp"
#include "sensors_rendered/rendered_pixy.hpp"

int main(int argc, char** argv) {
  zt::sensors::installRenderedCamera();  // camera.mode rendered renders (sensors_rendered/)
  CLI::App app{"zumotwin: a 3-D rigid-body digital twin of a Zumo 32U4 swarm on a TV"};
  app.require_subcommand(1);
  std::vector<zt::cli::Command> commands{
      // clang-format off
      zt::cli::addRunCommand(app),
      zt::cli::addListCommand(app),
      zt::cli::addBenchCommand(app),
      zt::cli::addRenderCommand(app),
      zt::cli::addRenderBenchCommand(app),
      zt::cli::addTeachCommand(app),
      zt::cli::addFieldCommand(app),
      zt::cli::addExperimentCommand(app),
      zt::cli::addAggregateCommand(app),
      zt::cli::addReportCommand(app),
      zt::cli::addCameraCheckCommand(app),
      zt::cli::addSkirtCommand(app),
      zt::cli::addSkirtBenchCommand(app),
      zt::cli::addKinematicCommand(app),
      // clang-format on
  };
  for (zt::cli::Command& c : zt::cli::addPythonToolCommands(app)) commands.push_back(std::move(c));

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "%s\n", zt::cli::commandLineError(e).what());
    return 2;
  }

  try {
    for (const zt::cli::Command& c : commands)
      if (*c.app) return zt::cli::runCommand(c);
  } catch (const zt::InputError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "zumotwin: internal error: %s\n", e.what());
    return 1;
  }
  return 1;
}
