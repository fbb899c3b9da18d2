#pragma once
// Teaching the Pixy's colour signatures from rendered frames, as a user teaches a real Pixy: put
// the object in front of the camera, draw a rectangle round it, let the firmware fit a chroma box
// (vision::teachSignature). The rectangle is the central half (in width and height) of the
// object's bounding rect in the label image: a careful user draws it inside the object, because
// background pixels in the rectangle (the white screen, chroma (0, 0)) would stretch the taught
// box, and `range` (x3) would then stretch it over the grey screen itself.
#include <vector>

#include "core/lens.hpp"
#include "description/world_description.hpp"
#include "render/renderer.hpp"
#include "vision/signature.hpp"

namespace zt::tools {

inline constexpr int kPuckSignature = 1;   // signature id taught from a puck
inline constexpr int kRobotSignature = 2;  // signature id taught from another robot's marker

struct TeachOptions {
  // m, puck centre ahead of the teaching robot's body origin: 20 cm, where the issue's
  // ahead-left / ahead-right tests put pucks, well inside the 110 deg lens's view.
  double puck_distance = 0.20;
  // m, the other robot's origin ahead of the teaching robot (facing it): 30 cm, its marker
  // fully in view and large (~40 px wide).
  double robot_distance = 0.30;
  LensDef lens;  // the teaching robot's lens
  // Levels (of 255), standard deviation of the per-channel pixel noise of the teaching frames.
  // A real Pixy frame is never noise-free; a noiseless render of a flat-coloured face gives every
  // pixel the same chroma, so the taught box would have zero width and nothing could lie
  // strictly inside it, however wide `range` makes it. 2 levels: EST for the Pixy's OV9715
  // sensor in a lit room. Seeded by deriveSeed(trial.seed, trial.index, 0, "pixy_teach").
  double noise = 2.0;
  vision::TeachParams params;  // the firmware's teaching defaults
  render::RenderOptions render;
};

struct TeachSample {
  int signature = 0;
  vision::Rect region;  // the rectangle "drawn" on the object (block-space px)
  ImageRgba8 frame;     // what the camera saw, with its pixel noise
  render::LabelImage labels;
};

struct TeachResult {
  std::vector<vision::Signature> signatures;  // puck (1), then robot marker (2)
  std::vector<TeachSample> samples;           // same order
};

// Builds two small scenes from the world's descriptions (its arena, field image, robot and puck
// bodies; nothing from its poses or counts): robot 0 in the middle of the screen facing +x with
// one puck puck_distance ahead, then with a second robot robot_distance ahead instead, adds the
// sensor's pixel noise and teaches one signature from each. Throws std::runtime_error when an
// object is not in view or less than 90 % of the rectangle shows it.
TeachResult teachSignatures(const desc::WorldDescription& world, const TeachOptions& options = {});

// The bounding rect of every pixel labelled `id` (width 0 when none is).
vision::Rect boundingRect(const render::LabelImage& labels, std::uint32_t id);

}  // namespace zt::tools
