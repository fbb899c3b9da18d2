// `zumotwin camera-check WORLD.yaml`: per-frame agreement of the geometric and the rendered Pixy
// over a short trial, and why they disagree (tools/camera_check.hpp).
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/world_options.hpp"
#include "tools/camera_check.hpp"

namespace zt::cli {
namespace {

struct CameraCheckArgs {
  WorldOptions world;
  double duration = 10.0;  // s simulated
  int list = 20;           // disagreements listed
};

int runCameraCheck(const CameraCheckArgs& a) {
  // camera.mode rendered reads camera.signatures.
  const desc::WorldDescription world = loadWorld(a.world, {{"camera.mode", "rendered"}});
  std::cout << "Pixy agreement, geometric vs rendered: " << a.world.world << ", " << a.duration
            << " s driven by the geometric camera, flags after range and transfer limits\n\n";
  const tools::CameraCheckResult r = tools::runCameraCheck(world, a.duration);
  tools::printCameraCheck(std::cout, r, static_cast<std::size_t>(a.list));
  return 0;
}

}  // namespace

Command addCameraCheckCommand(CLI::App& app) {
  auto args = std::make_shared<CameraCheckArgs>();
  CLI::App* cmd = app.add_subcommand(
      "camera-check", "Per-frame agreement of the geometric and the rendered Pixy camera");
  addWorldOptions(cmd, args->world);
  cmd->add_option("--duration", args->duration, "Simulated seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--list", args->list, "Disagreements to list")->capture_default_str();
  return {cmd, [args] { return runCameraCheck(*args); }};
}

}  // namespace zt::cli
