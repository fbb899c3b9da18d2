// `zumotwin render WORLD.yaml`: frames for people. Steps a trial to each requested time and writes
// the overhead view and, per robot, the Pixy's raw view and the same with its blocks drawn;
// `--video` adds an MP4 of the overhead view over the whole trial (ffmpeg).
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/world_options.hpp"
#include "core/error.hpp"
#include "core/lens.hpp"
#include "core/paths.hpp"
#include "core/steps.hpp"
#include "description/image_file.hpp"
#include "description/signature_file.hpp"
#include "render/annotate.hpp"
#include "render/renderer.hpp"
#include "sensors_rendered/render_scene.hpp"
#include "sim/world.hpp"
#include "vision/ccc.hpp"

namespace zt::cli {
namespace {

namespace fs = std::filesystem;

constexpr double kVideoFps = 10.0;  // frames per simulated second in trial.mp4

struct RenderArgs {
  WorldOptions world;
  std::optional<int> robot;
  std::vector<double> times;
  std::string out;
  bool video = false;
  std::string signatures;  // "" = the world's camera.signatures
  int width = 800;         // px, overhead view
};

std::string timeTag(double t) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", t);
  return buf;
}

// Pipes raw RGBA frames into ffmpeg, which writes an H.264 MP4 under a .part name; close()
// renames it when ffmpeg succeeded.
class VideoWriter {
 public:
  VideoWriter(fs::path file, int width, int height) : file_(std::move(file)) {
    part_ = file_;
    part_ += ".part";
    const std::string cmd =
        "ffmpeg -loglevel error -y -f rawvideo -pix_fmt rgba -s " + std::to_string(width) + "x" +
        std::to_string(height) + " -r " + timeTag(kVideoFps) +
        " -i - -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' -c:v libx264 -pix_fmt yuv420p -f mp4 '" +
        part_.string() + "'";
    // A dead ffmpeg must make fwrite fail (an error message), not kill us with SIGPIPE.
    std::signal(SIGPIPE, SIG_IGN);
    pipe_ = popen(cmd.c_str(), "w");
    if (pipe_ == nullptr) throw std::runtime_error("cannot start ffmpeg");
  }
  ~VideoWriter() {
    if (pipe_ != nullptr) pclose(pipe_);
  }
  void add(const ImageRgba8& frame) {
    if (std::fwrite(frame.rgba.data(), 1, frame.rgba.size(), pipe_) != frame.rgba.size())
      throw std::runtime_error(
          "ffmpeg stopped taking frames (is it installed? "
          "scripts/install-deps.sh)");
  }
  void close() {
    const int rc = pclose(pipe_);
    pipe_ = nullptr;
    if (rc != 0) throw std::runtime_error("ffmpeg failed writing " + file_.string());
    fs::rename(part_, file_);
  }

 private:
  fs::path file_, part_;
  FILE* pipe_ = nullptr;
};

void checkArgs(const RenderArgs& a, const desc::WorldDescription& w) {
  const int n = w.robots.count;
  if (a.robot && (*a.robot < 0 || *a.robot >= n))
    throw InputError(
        "command line", "--robot",
        "a robot index 0.." + std::to_string(n - 1) + " (got " + std::to_string(*a.robot) + ")");
  for (double t : a.times)
    if (!(t >= 0.0 && t <= w.trial.duration))
      throw InputError("command line", "--time",
                       "a time in 0.." + timeTag(w.trial.duration) + " s (got " + timeTag(t) + ")");
  if (a.width < 2 || a.width > 8192)
    throw InputError("command line", "--width", "an overhead width of 2..8192 px");
  const std::string lens = Lens::renderable(w.camera.lens);
  if (!lens.empty()) throw InputError(w.file, "camera.lens.h_fov", lens);
}

void writeFrames(const RenderArgs& a, const desc::WorldDescription& w, sim::World& world,
                 render::Renderer& renderer, const std::vector<vision::Signature>& sigs,
                 const fs::path& out, double t) {
  const render::SceneState scene = sensors::sceneOf(world.physics());
  const std::string tag = timeTag(t);
  desc::writePngFile(out / ("overhead_" + tag + ".png"), renderer.renderOverhead(scene, a.width));
  for (int i = 0; i < world.robotCount(); ++i) {
    if (a.robot && *a.robot != i) continue;
    const Iso3 camera =
        render::pixyCameraPose(w.robots.body, scene.robots[static_cast<std::size_t>(i)]);
    const ImageRgba8 raw = renderer.renderCamera(scene, camera, LensDef{});
    ImageRgba8 boxed = raw;
    render::drawBlocks(boxed, vision::detectBlocks(raw, sigs), sigs);
    const std::string robot = "robot" + std::to_string(i);
    desc::writePngFile(out / (robot + "_raw_" + tag + ".png"), raw);
    desc::writePngFile(out / (robot + "_blocks_" + tag + ".png"), boxed);
  }
}

int runRenderCommand(RenderArgs a) {
  const desc::WorldDescription w = loadWorld(a.world);
  if (a.times.empty()) a.times = {0.0, w.trial.duration};
  checkArgs(a, w);
  std::sort(a.times.begin(), a.times.end());
  a.times.erase(std::unique(a.times.begin(), a.times.end()), a.times.end());
  const std::vector<vision::Signature> sigs =
      a.signatures.empty()
          ? desc::loadSignatures(resolvePath(w.camera.signatures, fs::path(a.world.world)))
          : desc::loadSignatures(resolvePath(a.signatures, fs::current_path() / "."));
  const fs::path out =
      a.out.empty() ? fs::path("renders") / fs::path(a.world.world).stem() : fs::path(a.out);
  fs::create_directories(out);

  sim::World world(w);
  render::Renderer renderer(w, render::cameraRenderOptions(w));
  const double rate = w.physics.rate;
  auto stepOf = [&](double t) { return stepsIn(t, rate); };
  std::unique_ptr<VideoWriter> video;
  std::int64_t next_video = 0, video_frames = 0;
  const std::int64_t video_steps = stepsPerEvent(rate, kVideoFps);
  const std::int64_t last = a.video ? world.totalSteps() : stepOf(a.times.back());
  std::size_t next_time = 0;
  for (std::int64_t step = 0;; ++step) {
    while (next_time < a.times.size() && stepOf(a.times[next_time]) == step)
      writeFrames(a, w, world, renderer, sigs, out, a.times[next_time++]);
    if (a.video && step == next_video) {
      const ImageRgba8 frame = renderer.renderOverhead(sensors::sceneOf(world.physics()), a.width);
      if (!video)
        video = std::make_unique<VideoWriter>(out / "trial.mp4", frame.width, frame.height);
      video->add(frame);
      ++video_frames;
      next_video += video_steps;
    }
    if (step >= last || world.failed()) break;
    world.step();
  }
  if (video) video->close();
  std::fprintf(stderr, "zumotwin: %s: %zu time(s)%s -> %s\n", a.world.world.c_str(), a.times.size(),
               video ? (", trial.mp4 of " + std::to_string(video_frames) + " frames").c_str() : "",
               out.string().c_str());
  if (world.failed()) {
    std::fprintf(stderr, "zumotwin: %s: trial failed (non-finite body state)\n",
                 a.world.world.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

Command addRenderCommand(CLI::App& app) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Write overhead and Pixy-view PNGs (and an MP4)");
  addWorldOptions(cmd, args->world);
  cmd->add_option("--robot", args->robot, "Only this robot's camera views");
  cmd->add_option("--time", args->times, "Simulated time in s (repeatable; default 0 and the end)");
  cmd->add_option("--out", args->out, "Output folder (default renders/<world name>)");
  cmd->add_flag("--video", args->video, "Also write trial.mp4: the overhead view at 10 fps");
  cmd->add_option(
      "--signatures", args->signatures,
      "Pixy signature file for the block views (default: the world's camera.signatures)");
  cmd->add_option("--width", args->width, "Overhead view width in px")->capture_default_str();
  return {cmd, [args] { return runRenderCommand(*args); }};
}

}  // namespace zt::cli
