// `zumotwin render-bench`: what the rendered Pixy costs. Frames per second of one robot camera in a
// real scene (a world's robots and pucks after a short run), per lens and render resolution, the
// label pass, the CCC vision per frame, the overhead view and a TV texture change.
#include <chrono>
#include <cstdio>
#include <ctime>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/world_options.hpp"
#include "core/paths.hpp"
#include "core/steps.hpp"
#include "description/signature_file.hpp"
#include "render/renderer.hpp"
#include "sensors_rendered/render_scene.hpp"
#include "sim/world.hpp"
#include "vision/ccc.hpp"

namespace zt::cli {
namespace {

namespace fs = std::filesystem;

struct RenderBenchArgs {
  WorldOptions world;
  int frames = 400;  // timed frames per row
  std::string signatures = "worlds/pixy/signatures.json";
};

double cpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Wall seconds per call of f, over n calls after one warm-up call; also the process CPU seconds
// per call (all threads, llvmpipe's included), which a loaded machine inflates less.
struct Cost {
  double wall = 0.0;  // s per call
  double cpu = 0.0;   // s per call
};
Cost costPer(int n, const std::function<void(int)>& f) {
  f(0);
  const double c0 = cpuSeconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < n; ++i) f(i);
  const std::chrono::duration<double> dt = std::chrono::steady_clock::now() - t0;
  return {dt.count() / n, (cpuSeconds() - c0) / n};
}

void printRow(const std::string& name, const Cost& c) {
  std::printf("%-50s %9.3f %9.3f %9.0f\n", name.c_str(), c.wall * 1e3, c.cpu * 1e3, 1.0 / c.wall);
}

// 50 scenes, one per 50 Hz frame, after 1 s of driving.
std::vector<render::SceneState> drivenScenes(sim::World& world, double physics_rate) {
  std::vector<render::SceneState> scenes;
  const auto per_frame = stepsPerEvent(physics_rate, 50.0);
  for (int k = 0; k < 100; ++k) {
    for (std::int64_t s = 0; s < per_frame; ++s) world.step();
    if (k >= 50) scenes.push_back(sensors::sceneOf(world.physics()));
  }
  return scenes;
}

// Camera i of the timed rows: a scene and a robot's camera pose in it, cycling over both.
using CameraOf = std::function<std::pair<const render::SceneState*, Iso3>(int)>;

// The default renderer's other rows: CCC vision on its frames, the overhead view, a field upload.
void benchVisionAndViews(const desc::WorldDescription& w, int timed_frames,
                         const std::vector<vision::Signature>& sigs,
                         const std::vector<render::SceneState>& scenes, const CameraOf& camera) {
  render::Renderer r(w);
  std::vector<ImageRgba8> frames;
  for (int i = 0; i < 50; ++i) {
    const auto [s, cam] = camera(i);
    frames.push_back(r.renderCamera(*s, cam, LensDef{}));
  }
  std::size_t blocks = 0;
  const Cost cv = costPer(timed_frames, [&](int i) {
    blocks +=
        vision::detectBlocks(frames[static_cast<std::size_t>(i) % frames.size()], sigs).size();
  });
  printRow("vision (CCC, taught signatures)", cv);
  const Cost co = costPer(20, [&](int i) {
    r.renderOverhead(scenes[static_cast<std::size_t>(i) % scenes.size()], 800);
  });
  printRow("overhead view 800 px wide (default options)", co);
  ImageRgba8 field = ImageRgba8::filled(1920, 1080, Rgba8{128, 128, 128, 255});
  const Cost cf = costPer(20, [&](int i) {
    render::SceneState s = scenes.front();
    s.field = &field;
    s.field_version = static_cast<std::uint64_t>(i) + 1;
    r.renderCamera(s, camera(0).second, LensDef{});
  });
  printRow("fisheye frame + a new 1920 x 1080 field (upload)", cf);
}

int runRenderBench(const RenderBenchArgs& a) {
  const desc::WorldDescription w = loadWorld(a.world);
  const std::vector<vision::Signature> sigs =
      desc::loadSignatures(resolvePath(a.signatures, fs::current_path() / "."));
  sim::World world(w);
  const std::vector<render::SceneState> scenes = drivenScenes(world, w.physics.rate);
  const int robots = world.robotCount();
  const CameraOf camera = [&](int i) {
    const render::SceneState& s = scenes[static_cast<std::size_t>(i) % scenes.size()];
    const int r = i % robots;
    return std::pair{&s,
                     render::pixyCameraPose(w.robots.body, s.robots[static_cast<std::size_t>(r)])};
  };
  std::printf("Rendered Pixy, one thread, %s (%d robots, %d pucks), %d frames per row\n\n",
              a.world.world.c_str(), robots, world.puckCount(), a.frames);
  std::printf("%-50s %9s %9s %9s\n", "per frame (camera output 320 x 200)", "wall ms", "CPU ms",
              "frames/s");
  ImageRgba8 last;
  double fisheye_ss1_fps = 0.0, fisheye_ss2_fps = 0.0;
  for (int ss : {1, 2}) {
    render::RenderOptions o;
    o.supersample = ss;
    render::Renderer r(w, o);
    for (const auto& entry : {std::pair{"fisheye 110 deg", LensDef{}},
                              std::pair{"stock 75 x 47 deg", LensDef::stock()}}) {
      // Named, not a structured binding: clang 14 (the fuzz build) cannot capture one.
      const char* name = entry.first;
      const LensDef& lens = entry.second;
      const Cost c = costPer(a.frames, [&](int i) {
        const auto [s, cam] = camera(i);
        last = r.renderCamera(*s, cam, lens);
      });
      printRow(std::string(name) + (ss == 1 ? ", at 320 x 200" : ", at 640 x 400 + 2x2 mean"), c);
      if (lens.model == LensModel::Equidistant)
        (ss == 1 ? fisheye_ss1_fps : fisheye_ss2_fps) = 1.0 / c.wall;
    }
    const Cost cl = costPer(a.frames, [&](int i) {
      const auto [s, cam] = camera(i);
      render::LabelImage labels;
      r.renderCamera(*s, cam, LensDef{}, &labels);
    });
    printRow("fisheye + label image, supersample " + std::to_string(ss), cl);
  }

  {
    render::RenderOptions o;
    o.fisheye = render::FisheyeMethod::Warp;
    render::Renderer warp(w, o);
    const Cost c = costPer(a.frames, [&](int i) {
      const auto [s, cam] = camera(i);
      last = warp.renderCamera(*s, cam, LensDef{});
    });
    printRow("fisheye 110 deg, warped pinhole (reference)", c);
  }

  benchVisionAndViews(w, a.frames, sigs, scenes, camera);
  std::printf(
      "\n4 robots at 50 Hz need 200 camera frames per simulated second: the default camera "
      "(fisheye at 320 x 200) alone caps a rendered trial at %.2fx real time, "
      "640 x 400 + 2x2 mean at %.2fx (wall clock, this machine now).\n",
      fisheye_ss1_fps / 200.0, fisheye_ss2_fps / 200.0);
  return 0;
}

}  // namespace

Command addRenderBenchCommand(CLI::App& app) {
  auto args = std::make_shared<RenderBenchArgs>();
  CLI::App* cmd = app.add_subcommand("render-bench", "Rendered-camera and vision cost per frame");
  args->world.world = "worlds/line.yaml";
  addWorldOptions(cmd, args->world, WorldArg::kFlag);
  cmd->add_option("--frames", args->frames, "Timed frames per row")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--signatures", args->signatures, "Pixy signature file")->capture_default_str();
  return {cmd, [args] { return runRenderBench(*args); }};
}

}  // namespace zt::cli
