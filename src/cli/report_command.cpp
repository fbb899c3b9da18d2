// `zumotwin report DIR...`: the validation report (report.md) from the folders of the paper's
// studies (each aggregated, e.g. by `zumotwin experiment` or `zumotwin aggregate`).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "experiment/report.hpp"

namespace zt::cli {
namespace {

struct ReportArgs {
  std::vector<std::string> dirs;
  std::string out;
};

int runReportCommand(const ReportArgs& a) {
  std::vector<std::filesystem::path> dirs(a.dirs.begin(), a.dirs.end());
  const std::filesystem::path out =
      a.out.empty() ? dirs.at(0) / "report.md" : std::filesystem::path(a.out);
  exp::writeReport(dirs, out);
  std::fprintf(stderr, "zumotwin: report -> %s\n", out.string().c_str());
  return 0;
}

}  // namespace

Command addReportCommand(CLI::App& app) {
  auto args = std::make_shared<ReportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "report", "Validation report (Table I and the paper's claims) from study folders");
  cmd->add_option("dirs", args->dirs,
                  "Experiment output folders (robots, lshape, perturbation, hardware, masks)")
      ->required();
  cmd->add_option("--out", args->out, "Report file (default: the first folder's report.md)");
  return {cmd, [args] { return runReportCommand(*args); }};
}

}  // namespace zt::cli
