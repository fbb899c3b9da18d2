// `zumotwin teach WORLD.yaml --out FILE`: teach the Pixy's puck (1) and robot-marker (2)
// signatures from rendered frames (tools/teach.hpp) and write them as a signature file.
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "cli/command.hpp"
#include "cli/world_options.hpp"
#include "description/image_file.hpp"
#include "description/signature_file.hpp"
#include "render/annotate.hpp"
#include "tools/teach.hpp"

namespace zt::cli {
namespace {

namespace fs = std::filesystem;

struct TeachArgs {
  WorldOptions world;
  std::string out;
  std::string frames;  // folder for the teaching frames with their rectangles; "" = none
};

// The teaching frame with the "drawn" rectangle, for people to check what was taught from.
ImageRgba8 withRegion(const tools::TeachSample& s, const vision::Signature& sig) {
  ImageRgba8 img = s.frame;
  const vision::Block box{s.signature, s.region.x + (s.region.width - 1) / 2,
                          s.region.y + (s.region.height - 1) / 2, s.region.width - 1,
                          s.region.height - 1};
  render::drawBlocks(img, {box}, {sig});
  return img;
}

int runTeachCommand(const TeachArgs& a) {
  const desc::WorldDescription w = loadWorld(a.world);
  // Taught through the world's own lens and image formation, as its rendered camera will see.
  tools::TeachOptions o;
  o.lens = w.camera.lens;
  o.render = render::cameraRenderOptions(w);
  const tools::TeachResult r = tools::teachSignatures(w, o);
  if (!fs::path(a.out).parent_path().empty()) fs::create_directories(fs::path(a.out).parent_path());
  desc::saveSignatures(a.out, r.signatures);
  if (!a.frames.empty()) {
    fs::create_directories(a.frames);
    for (std::size_t i = 0; i < r.samples.size(); ++i)
      desc::writePngFile(fs::path(a.frames) /
                             ("teach_signature" + std::to_string(r.samples[i].signature) + ".png"),
                         withRegion(r.samples[i], r.signatures[i]));
  }
  for (const vision::Signature& s : r.signatures)
    std::fprintf(stderr, "zumotwin: signature %d: u %.4f..%.4f, v %.4f..%.4f\n", s.id, s.u_min,
                 s.u_max, s.v_min, s.v_max);
  std::fprintf(stderr, "zumotwin: %s -> %s\n", a.world.world.c_str(), a.out.c_str());
  return 0;
}

}  // namespace

Command addTeachCommand(CLI::App& app) {
  auto args = std::make_shared<TeachArgs>();
  CLI::App* cmd = app.add_subcommand(
      "teach", "Teach the Pixy signatures (puck 1, robot marker 2) from renders");
  addWorldOptions(cmd, args->world);
  cmd->add_option("--out", args->out, "Signature file to write (JSON)")->required();
  cmd->add_option("--frames", args->frames, "Folder for the teaching frames with their regions");
  return {cmd, [args] { return runTeachCommand(*args); }};
}

}  // namespace zt::cli
