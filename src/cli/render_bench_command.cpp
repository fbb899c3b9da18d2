// `zumotwin render-bench`: what the rendered Pixy costs. Frames per second of one robot camera in a
// real scene (a world's robots and pucks after a short run), per lens and render resolution, the
// label pass, the CCC vision per frame, the overhead view and a TV texture change.
#include <chrono>
#include <cstdio>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/scene_from_world.hpp"
#include "core/paths.hpp"
#include "description/signature_file.hpp"
#include "description/world_loader.hpp"
#include "render/renderer.hpp"
#include "sim/world.hpp"
#include "vision/ccc.hpp"

namespace zt::cli {
namespace {

namespace fs = std::filesystem;

struct RenderBenchArgs {
  std::string world = "worlds/line.yaml";
  int frames = 400;  // timed frames per row
  std::string signatures = "worlds/pixy/signatures.json";
};

// Seconds per call of f, over n calls after one warm-up call.
double secondsPer(int n, const std::function<void(int)>& f) {
  f(0);
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) f(i);
  const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
  return dt.count() / n;
}

int runRenderBench(const RenderBenchArgs& a) {
  const desc::WorldDescription w = desc::loadWorld(a.world);
  const std::vector<vision::Signature> sigs =
      desc::loadSignatures(resolvePath(a.signatures, fs::current_path() / "."));
  // 50 scenes, one per 50 Hz frame, after 1 s of driving.
  sim::World world(w);
  std::vector<render::SceneState> scenes;
  const int per_frame = static_cast<int>(w.physics.rate / 50.0);
  for (int k = 0; k < 100; ++k) {
    for (int s = 0; s < per_frame; ++s) world.step();
    if (k >= 50) scenes.push_back(sceneOf(world));
  }
  const int robots = world.robotCount();
  auto camera = [&](int i) {
    const render::SceneState& s = scenes[static_cast<std::size_t>(i) % scenes.size()];
    const int r = i % robots;
    return std::pair{&s,
                     render::pixyCameraPose(w.robots.body, s.robots[static_cast<std::size_t>(r)])};
  };
  std::printf("Rendered Pixy, one thread, %s (%d robots, %d pucks), %d frames per row\n\n",
              a.world.c_str(), robots, world.puckCount(), a.frames);
  std::printf("%-44s %10s %10s\n", "camera frame (320 x 200 output)", "ms/frame", "frames/s");
  ImageRgba8 last;
  for (int ss : {1, 2}) {
    render::RenderOptions o;
    o.supersample = ss;
    render::Renderer r(w, o);
    for (const auto& [name, lens] : {std::pair{"fisheye 110 deg", LensDef{}},
                                     std::pair{"stock 75 x 47 deg", LensDef::stock()}}) {
      const double t = secondsPer(a.frames, [&](int i) {
        const auto [s, cam] = camera(i);
        last = r.renderCamera(*s, cam, lens);
      });
      const std::string row = std::string(name) + (ss == 1 ? ", rendered at 320 x 200"
                                                           : ", rendered at 640 x 400, 2x2 mean");
      std::printf("%-44s %10.3f %10.0f\n", row.c_str(), t * 1e3, 1.0 / t);
    }
    const double tl = secondsPer(a.frames, [&](int i) {
      const auto [s, cam] = camera(i);
      render::LabelImage labels;
      r.renderCamera(*s, cam, LensDef{}, &labels);
    });
    std::printf("%-44s %10.3f %10.0f\n",
                (std::string("fisheye + label image, supersample ") + std::to_string(ss)).c_str(),
                tl * 1e3, 1.0 / tl);
  }

  render::Renderer r(w);
  std::vector<ImageRgba8> frames;
  for (int i = 0; i < 50; ++i) {
    const auto [s, cam] = camera(i);
    frames.push_back(r.renderCamera(*s, cam, LensDef{}));
  }
  std::size_t blocks = 0;
  const double tv = secondsPer(a.frames, [&](int i) {
    blocks +=
        vision::detectBlocks(frames[static_cast<std::size_t>(i) % frames.size()], sigs).size();
  });
  std::printf("%-44s %10.3f %10.0f\n", "vision (CCC) per frame", tv * 1e3, 1.0 / tv);
  const double to = secondsPer(20, [&](int i) {
    r.renderOverhead(scenes[static_cast<std::size_t>(i) % scenes.size()], 800);
  });
  std::printf("%-44s %10.3f %10.0f\n", "overhead view 800 px wide", to * 1e3, 1.0 / to);
  ImageRgba8 field = ImageRgba8::filled(1920, 1080, Rgba8{128, 128, 128, 255});
  const double tf = secondsPer(20, [&](int i) {
    render::SceneState s = scenes.front();
    s.field = &field;
    s.field_version = static_cast<std::uint64_t>(i) + 1;
    const auto [unused, cam] = camera(0);
    (void)unused;
    r.renderCamera(s, cam, LensDef{});
  });
  std::printf("%-44s %10.3f %10.0f\n", "camera frame + 1920 x 1080 field upload", tf * 1e3,
              1.0 / tf);
  std::printf(
      "\n4 robots at 50 Hz need 200 camera frames per simulated second: rendering alone "
      "allows (frames/s) / 200 x real time.\n");
  return 0;
}

}  // namespace

Command addRenderBenchCommand(CLI::App& app) {
  auto args = std::make_shared<RenderBenchArgs>();
  CLI::App* cmd = app.add_subcommand("render-bench", "Rendered-camera and vision cost per frame");
  cmd->add_option("--world", args->world, "World file")->capture_default_str();
  cmd->add_option("--frames", args->frames, "Timed frames per row")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--signatures", args->signatures, "Pixy signature file")->capture_default_str();
  return {cmd, [args] { return runRenderBench(*args); }};
}

}  // namespace zt::cli
