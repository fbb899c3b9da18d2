// The command line of every subcommand: input = argv after `zumotwin`, one argument per line.
// "@ROOT@" in an argument is the source root, "@FIX@" the folder of small fixtures made at start
// (a 1-robot world, an experiment over it, a shape, a skirt, a signature file), so inputs name
// real files wherever the checkout lives.
//
// Every input is parsed by the real CLI (the add*Command functions main.cpp lists). A parse error
// is exit 2, as in main.cpp. A command that parsed is then run, from an emptied scratch folder,
// when running it is bounded and harmless:
//  - every number written in the arguments (paths aside) is at most 4 in magnitude (durations,
//    counts, frames, widths): a valid `--duration 1e6` is a long run, not a finding; `inf` and
//    `nan` are not numbers here, so they do run and must be refused;
//  - no argument holds "..", and --out/--frames values are relative (everything lands in the
//    scratch folder, nothing outside it is written);
//  - the subcommand is not bench, render-bench or skirt-bench (minutes at their defaults), nor
//    aggregate or report (they write into the folder they are given; the runner tests cover them).
// A run command must then return 0 or throw InputError; 1 (an internal error or a failed trial)
// on such an input breaks the contract as an uncaught exception does.
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/command_line_error.hpp"
#include "core/paths.hpp"
#include "fuzz_support.hpp"
#include "sensors_rendered/rendered_pixy.hpp"

namespace {

namespace fs = std::filesystem;

const char* kTinyWorld = R"(arena: {tv: urdf/lg_75uk6190.urdf}
robots: {count: 1, urdf: urdf/zumo32u4.urdf, controller: {type: wander}}
pucks: {count: 3, urdf: urdf/lego_4x4_brick.urdf}
trial: {duration: 0.5, seed: 1, record_rate: 0}
)";
const char* kTinyExperiment = R"(world: world.yaml
grid:
  pucks.count: [2, 3]
trials: 1
seed: 7
duration: 0.2
plots: []
)";

const fs::path& fixtures() {
  static const fs::path dir = [] {
    const fs::path d = zt::fuzz::scratchDir() / "fixtures";
    fs::create_directories(d);
    const auto write = [&](const char* name, const std::string& text) {
      std::ofstream(d / name, std::ios::binary) << text;
    };
    write("world.yaml", kTinyWorld);
    write("experiment.yaml", kTinyExperiment);
    fs::copy_file(zt::sourceRoot() / "worlds/fields/line/shape.yaml", d / "shape.yaml",
                  fs::copy_options::overwrite_existing);
    fs::copy_file(zt::sourceRoot() / "worlds/pixy/signatures.json", d / "signatures.json",
                  fs::copy_options::overwrite_existing);
    return d;
  }();
  return dir;
}

std::string expand(std::string s) {
  for (const auto& [key, value] : {std::pair<std::string, std::string>{"@ROOT@", zt::sourceRoot()},
                                   {"@FIX@", fixtures().string()}}) {
    for (std::size_t at; (at = s.find(key)) != std::string::npos;) s.replace(at, key.size(), value);
  }
  return s;
}

bool boundedNumbers(const std::vector<std::string>& args) {
  static const std::regex number(R"([-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?)");
  for (const std::string& a : args) {
    if (a.find('/') != std::string::npos) continue;  // a path (the scratch folder holds a pid)
    for (std::sregex_iterator it(a.begin(), a.end(), number), end; it != end; ++it) {
      const double v = std::strtod(it->str().c_str(), nullptr);
      if (!(std::fabs(v) <= 4.0)) return false;
    }
  }
  return true;
}

bool harmlessPaths(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.find("..") != std::string::npos) return false;
    for (const std::string flag : {"--out", "--frames"}) {
      if (a.rfind(flag, 0) != 0) continue;
      std::string value = a.size() > flag.size() && a[flag.size()] == '='
                              ? a.substr(flag.size() + 1)
                              : (i + 1 < args.size() ? args[i + 1] : "");
      if (value.empty() || value[0] == '/') return false;
    }
  }
  return true;
}

bool runnable(const std::string& sub) {
  for (const char* slow : {"bench", "render-bench", "skirt-bench", "aggregate", "report"})
    if (sub == slow) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 4096) return -1;  // 4 kB of arguments is plenty; longer inputs only slow it down
  std::vector<std::string> args;
  std::string current;
  for (std::size_t i = 0; i < size; ++i) {
    const char c = static_cast<char>(data[i]);
    if (c == '\n') {
      args.push_back(expand(current)), current.clear();
    } else if (c != '\0') {
      current += c;
    }
  }
  if (!current.empty()) args.push_back(expand(current));
  if (args.empty() || args.size() > 40) return -1;

  zt::sensors::installRenderedCamera();  // as main.cpp does
  CLI::App app{"zumotwin"};
  app.require_subcommand(1);
  const std::vector<zt::cli::Command> commands{
      zt::cli::addRunCommand(app),        zt::cli::addListCommand(app),
      zt::cli::addBenchCommand(app),      zt::cli::addRenderCommand(app),
      zt::cli::addRenderBenchCommand(app), zt::cli::addTeachCommand(app),
      zt::cli::addFieldCommand(app),      zt::cli::addExperimentCommand(app),
      zt::cli::addAggregateCommand(app),  zt::cli::addReportCommand(app),
      zt::cli::addCameraCheckCommand(app), zt::cli::addSkirtCommand(app),
      zt::cli::addSkirtBenchCommand(app), zt::cli::addKinematicCommand(app),
  };
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes argv reversed
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    // main.cpp: "zumotwin: command line: ...", exit 2 (help: exit 0); one line like any InputError.
    zt::fuzz::checkInputError(zt::cli::commandLineError(e));
    return 0;
  }
  const zt::cli::Command* given = nullptr;
  for (const zt::cli::Command& c : commands)
    if (*c.app) given = &c;
  if (!given || !runnable(given->app->get_name()) || !boundedNumbers(args) || !harmlessPaths(args))
    return 0;

  const fs::path cwd = zt::fuzz::scratchDir() / "cwd";
  fs::remove_all(cwd);
  fs::create_directories(cwd);
  const fs::path back = fs::current_path();
  fs::current_path(cwd);
  int rc = 0;
  zt::fuzz::expectContract([&] { rc = zt::cli::runCommand(*given); });
  fs::current_path(back);
  if (rc != 0 && rc != 2)
    zt::fuzz::contractBroken("exit code", given->app->get_name() + " returned " + std::to_string(rc));
  return 0;
}
