// The subcommands written in Python (studies of experiments: statistics with Debian's scipy and
// optuna). Each is `python3 -m zumotwin.<module>` from the source tree's python/ folder, given
// every argument after its name and the path of this binary, so the Python side runs trials through
// the same `zumotwin` and reports bad input the same way (one line, exit 2).
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "core/paths.hpp"

namespace zt::cli {
namespace {

struct PythonTool {
  const char* name;         // the subcommand
  const char* module;       // python/zumotwin/<module>.py
  const char* description;  // one line for --help
};

// One row per Python subcommand.
const std::vector<PythonTool>& pythonTools() {
  static const std::vector<PythonTool> tools{
      // clang-format off
      {"calibrate", "calibrate", "Fit the register's unknowns to the hardware's Table I (optuna)"},
      {"equivalence", "equivalence", "Two physics fidelities on the same conditions and seeds: "
                                     "TOST, KS and health per condition"},
      {"sensitivity", "sensitivity", "Morris elementary effects of the register's unknowns on Table I (CAL.yaml --out DIR [-j N])"},
      {"validate", "validate", "Hardware trial records against the twin's ensemble from the same start (docs/validation-records.md)"},
      {"pseudo-records", "pseudo_records", "Hardware trial records made by the twin itself, to test validate"},
      {"photo-to-arena", "photo", "Puck pixels of an overhead photo in arena metres, from the four screen corners"},
      // clang-format on
  };
  return tools;
}

// Debian's interpreter, not whichever python3 is first on PATH: the tools need Debian's
// python3-scipy / python3-optuna, which a virtualenv or pyenv interpreter does not see.
constexpr const char* kPython = "/usr/bin/python3";

std::string selfPath() {
  std::error_code ec;
  const std::filesystem::path p = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("zumotwin") : p.string();
}

int runPython(const char* module, const std::vector<std::string>& args) {
  const std::string pythonPath = (sourceRoot() / "python").string();
  std::vector<std::string> argv{kPython, "-m", std::string("zumotwin.") + module};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> cargv;
  for (std::string& a : argv) cargv.push_back(a.data());
  cargv.push_back(nullptr);

  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    const char* old = std::getenv("PYTHONPATH");
    const std::string path = old && *old ? pythonPath + ":" + old : pythonPath;
    setenv("PYTHONPATH", path.c_str(), 1);
    setenv("ZUMOTWIN_BIN", selfPath().c_str(), 1);
    execv(kPython, cargv.data());
    std::fprintf(stderr, "zumotwin: %s: cannot start: %s\n", kPython, std::strerror(errno));
    _exit(1);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) throw std::runtime_error(std::string("waitpid: ") + std::strerror(errno));
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + WTERMSIG(status);
}

}  // namespace

std::vector<Command> addPythonToolCommands(CLI::App& app) {
  std::vector<Command> commands;
  for (const PythonTool& t : pythonTools()) {
    CLI::App* cmd = app.add_subcommand(t.name, t.description);
    cmd->allow_extras();
    cmd->prefix_command();  // every argument, flags included, goes to the Python side
    cmd->set_help_flag();   // so does --help
    const char* module = t.module;
    commands.push_back({cmd, [cmd, module] { return runPython(module, cmd->remaining()); }});
  }
  return commands;
}

}  // namespace zt::cli
