// `zumotwin field SHAPE.yaml --out DIR [--width PX]`: the scalar field the TV shows and the goal
// mask for scoring, from a shape file (worlds/fields/README.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "cli/command.hpp"
#include "cli/world_options.hpp"
#include "core/error.hpp"
#include "description/image_file.hpp"
#include "description/shape_loader.hpp"
#include "sensors/phototransistor.hpp"
#include "tools/field.hpp"

namespace zt::cli {
namespace {

namespace fs = std::filesystem;

struct FieldArgs {
  std::string shape;
  std::string out;
  int width = 0;
  std::string grey = "reading";
  WorldOptions world;  // display and sensor model; no file = the keys' defaults
};

// The calibrated reading of a phototransistor over a uniform screen of each grey, through the
// twin's own display and sensor model (sensors/phototransistor.hpp) without noise: the display's
// gamma, E = pi L sin^2(half angle), t = C dV / (responsivity E) capped at the timeout, and the
// white/black calibration. Continuous in t (not rounded to us) so the table is strictly monotone
// where the sensor can tell greys apart.
tools::GreyResponse sensorResponse(const desc::WorldDescription& world) {
  const desc::PhototransistorDef& def = world.robots.phototransistors;
  desc::ArenaDef arena = world.arena;
  const double s = std::sin(def.half_angle);
  const double cone = 3.14159265358979323846 * s * s;
  const double t_white = sensors::dischargeTime(cone * arena.peak_luminance, def);
  const double t_black = sensors::dischargeTime(cone * arena.black_luminance, def);
  tools::GreyResponse response{};
  for (int g = 0; g < 256; ++g) {
    arena.field = "uniform";
    arena.field_image =
        ImageRgba8::filled(1, 1,
                           Rgba8{static_cast<std::uint8_t>(g), static_cast<std::uint8_t>(g),
                                 static_cast<std::uint8_t>(g), 255});
    const sensors::TvScreen screen(arena);
    const double t =
        sensors::dischargeTime(cone * screen.luminance(0.5 * arena.width, 0.5 * arena.height), def);
    response[static_cast<std::size_t>(g)] =
        t_black > t_white ? std::clamp(1.0 - (t - t_white) / (t_black - t_white), 0.0, 1.0)
                          : g / 255.0;
  }
  return response;
}

int runFieldCommand(const FieldArgs& a) {
  const desc::ShapeDescription shape = desc::loadShape(a.shape, a.width);
  if (a.grey != "reading" && a.grey != "linear") {
    throw InputError("--grey", "--grey", "reading or linear, got " + a.grey);
  }
  std::optional<tools::GreyResponse> response;
  if (a.grey == "reading") {
    response =
        sensorResponse(a.world.world.empty() ? desc::WorldDescription{} : loadWorld(a.world));
  }
  const tools::FieldImages images = tools::generateField(shape, response ? &*response : nullptr);
  fs::create_directories(a.out);
  desc::writeGreyPngFile(fs::path(a.out) / "field.png", images.field);
  desc::writeGreyPngFile(fs::path(a.out) / "eval.png", images.eval);
  std::fprintf(stderr,
               "zumotwin: %s: %d x %d px over %.3f x %.3f m, %d goal pixels, d_max %.4f m -> %s\n",
               a.shape.c_str(), shape.width_px, shape.height_px, shape.arena_width,
               shape.arena_height, images.goal_pixels, images.d_max, a.out.c_str());
  return 0;
}

}  // namespace

Command addFieldCommand(CLI::App& app) {
  auto args = std::make_shared<FieldArgs>();
  CLI::App* cmd =
      app.add_subcommand("field", "Write DIR/field.png (TV image) and DIR/eval.png (goal mask)");
  cmd->add_option("shape", args->shape, "Shape file (worlds/fields/*/shape.yaml)")->required();
  cmd->add_option("--out", args->out, "Output folder")->required();
  cmd->add_option("--width", args->width, "Image width in px (overrides the shape's resolution)")
      ->check(CLI::Range(2, desc::kShapeMaxWidthPx));
  cmd->add_option("--grey", args->grey,
                  "reading (default): the grey whose calibrated phototransistor reading is "
                  "1 - d/d_max; linear: grey = 255 (1 - d/d_max)");
  addWorldOptions(cmd, args->world, WorldArg::kFlag,
                  "World file whose arena.* display and robots.phototransistors.* keys the "
                  "reading mode inverts (default: the keys' defaults)");
  return {cmd, [args] { return runFieldCommand(*args); }};
}

}  // namespace zt::cli
