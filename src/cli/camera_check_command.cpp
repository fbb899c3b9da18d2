// `zumotwin camera-check WORLD.yaml`: per-frame agreement of the geometric and the rendered Pixy
// over a short trial, and why they disagree (experiment/camera_check.hpp).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "description/world_loader.hpp"
#include "experiment/camera_check.hpp"

namespace zt::cli {
namespace {

struct CameraCheckArgs {
  std::string world;
  double duration = 10.0;  // s simulated
  std::vector<std::string> sets;
  int list = 20;  // disagreements listed
};

int runCameraCheck(const CameraCheckArgs& a) {
  std::vector<desc::Override> overrides;
  for (const std::string& s : a.sets) overrides.push_back(desc::parseOverride(s));
  overrides.push_back({"camera.mode", "rendered"});  // reads camera.signatures
  const desc::WorldDescription world = desc::loadWorld(a.world, overrides);
  std::cout << "Pixy agreement, geometric vs rendered: " << a.world << ", " << a.duration
            << " s driven by the geometric camera, flags after range and transfer limits\n\n";
  const exp::CameraCheckResult r = exp::runCameraCheck(world, a.duration);
  exp::printCameraCheck(std::cout, r, static_cast<std::size_t>(a.list));
  return 0;
}

}  // namespace

Command addCameraCheckCommand(CLI::App& app) {
  auto args = std::make_shared<CameraCheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "camera-check", "Per-frame agreement of the geometric and the rendered Pixy camera");
  cmd->add_option("world", args->world, "World file")->required();
  cmd->add_option("--duration", args->duration, "Simulated seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--set", args->sets, "KEY=VALUE world override (repeatable)");
  cmd->add_option("--list", args->list, "Disagreements to list")->capture_default_str();
  return {cmd, [args] { return runCameraCheck(*args); }};
}

}  // namespace zt::cli
