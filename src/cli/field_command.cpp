// `zumotwin field SHAPE.yaml --out DIR [--width PX]`: the scalar field the TV shows and the goal
// mask for scoring, from a shape file (worlds/fields/README.md).
#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>

#include "cli/command.hpp"
#include "description/image_file.hpp"
#include "description/shape_loader.hpp"
#include "field/field.hpp"

namespace zt::cli {
namespace {

namespace fs = std::filesystem;

struct FieldArgs {
  std::string shape;
  std::string out;
  int width = 0;
};

int runFieldCommand(const FieldArgs& a) {
  const desc::ShapeDescription shape = desc::loadShape(a.shape, a.width);
  const field::FieldImages images = field::generateField(shape);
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
  return {cmd, [args] { return runFieldCommand(*args); }};
}

}  // namespace zt::cli
